<root BTCPP_format="4">
       <BehaviorTree>
          <TryCatch>
            <TestA/>
            <AlwaysFailure/>
            <TestB/>  <!-- catch -->
          </TryCatch>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_try_catch.cpp:78 -->
