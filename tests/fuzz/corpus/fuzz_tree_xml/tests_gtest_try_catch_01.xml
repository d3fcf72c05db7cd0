<root BTCPP_format="4">
       <BehaviorTree>
          <TryCatch>
            <TestA/>
            <TestB/>
            <TestC/>  <!-- catch -->
          </TryCatch>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_try_catch.cpp:35 -->
