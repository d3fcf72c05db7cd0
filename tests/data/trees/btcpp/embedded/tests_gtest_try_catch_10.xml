<root BTCPP_format="4">
       <BehaviorTree>
          <TryCatch>
            <FailThenSucceed/>
            <TestA/>  <!-- catch -->
          </TryCatch>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_try_catch.cpp:252 -->
