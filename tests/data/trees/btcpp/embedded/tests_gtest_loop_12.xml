<root BTCPP_format="4">
       <BehaviorTree>
          <LoopInt queue="{my_vector}" value="{val}">
            <CountTicks/>
          </LoopInt>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_loop.cpp:423 -->
