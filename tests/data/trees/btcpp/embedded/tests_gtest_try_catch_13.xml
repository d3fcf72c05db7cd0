<root BTCPP_format="4">
       <BehaviorTree>
          <TryCatch catch_on_halt="true">
            <AlwaysFailure/>  <!-- try fails immediately -->
            <RunningCatch/>   <!-- catch returns RUNNING -->
          </TryCatch>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_try_catch.cpp:352 -->
