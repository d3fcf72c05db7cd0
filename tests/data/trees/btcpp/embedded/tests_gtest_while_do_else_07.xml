<root BTCPP_format="4">
       <BehaviorTree>
          <WhileDoElse>
            <ToggleCondition2/>
            <TestA/>
            <TestB/>
          </WhileDoElse>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_while_do_else.cpp:176 -->
