<root BTCPP_format="4">
       <BehaviorTree>
          <IfThenElse>
            <AlwaysFailure/>  <!-- condition -->
            <TestA/>          <!-- then -->
          </IfThenElse>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_if_then_else.cpp:80 -->
