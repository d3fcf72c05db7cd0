<root BTCPP_format="4">
       <BehaviorTree>
          <TryCatch>
            <AlwaysFailure/>       <!-- try fails -->
            <RunningThenFailure/>  <!-- catch: RUNNING first, then FAILURE -->
          </TryCatch>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_try_catch.cpp:179 -->
