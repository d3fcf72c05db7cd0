<root BTCPP_format="4">
       <BehaviorTree>
          <LoopInt queue="" if_empty="SKIPPED" value="{val}">
            <CountTicks/>
          </LoopInt>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_loop.cpp:199 -->
