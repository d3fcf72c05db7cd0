<root BTCPP_format="4">
       <BehaviorTree>
          <TryCatch>
            <AlwaysFailure/>
            <TestA/>
            <TestB/>  <!-- catch -->
          </TryCatch>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_try_catch.cpp:57 -->
