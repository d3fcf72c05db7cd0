<root BTCPP_format="4">
       <BehaviorTree>
          <LoopBool queue="true;false;true" value="{val}">
            <RecordBoolValue value="{val}"/>
          </LoopBool>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_loop.cpp:358 -->
