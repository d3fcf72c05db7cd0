<root BTCPP_format="4">
       <BehaviorTree>
          <LoopInt queue="1;2;3;4;5" value="{val}">
            <RecordIntValue value="{val}"/>
          </LoopInt>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_loop.cpp:40 -->
