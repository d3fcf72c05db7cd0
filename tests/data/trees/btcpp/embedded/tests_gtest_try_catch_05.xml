<root BTCPP_format="4">
       <BehaviorTree>
          <TryCatch>
            <AlwaysFailure/>  <!-- try fails -->
            <AlwaysSuccess/>  <!-- catch succeeds -->
          </TryCatch>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_try_catch.cpp:117 -->
