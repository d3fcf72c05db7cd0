<root BTCPP_format="4">
       <BehaviorTree>
          <WhileDoElse>
            <AlwaysFailure/>  <!-- condition -->
            <TestA/>          <!-- do -->
          </WhileDoElse>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_while_do_else.cpp:80 -->
