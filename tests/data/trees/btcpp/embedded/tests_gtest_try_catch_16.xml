<root BTCPP_format="4">
       <BehaviorTree>
          <TryCatch>
            <TestA/>
            <TestB/>
            <AlwaysFailure/>
            <TestC/>  <!-- catch -->
          </TryCatch>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_try_catch.cpp:447 -->
