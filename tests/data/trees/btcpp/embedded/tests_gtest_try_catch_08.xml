<root BTCPP_format="4">
       <BehaviorTree>
          <TryCatch>
            <AlwaysSuccess/>
          </TryCatch>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_try_catch.cpp:202 -->
