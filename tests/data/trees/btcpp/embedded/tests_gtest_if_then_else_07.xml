<root BTCPP_format="4">
       <BehaviorTree>
          <IfThenElse>
            <AlwaysSuccess/>
            <TestA/>
            <TestB/>
          </IfThenElse>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_if_then_else.cpp:180 -->
