<root BTCPP_format="4">
       <BehaviorTree>
          <TryCatch catch_on_halt="true">
            <AlwaysRunning/>
            <CountCatch/>  <!-- catch -->
          </TryCatch>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_try_catch.cpp:324 -->
