<root BTCPP_format="4">
       <BehaviorTree>
          <LoopInt queue="" if_empty="FAILURE" value="{val}">
            <CountTicks/>
          </LoopInt>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_loop.cpp:173 -->
