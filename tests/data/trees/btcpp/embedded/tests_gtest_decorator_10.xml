<root BTCPP_format="4">
       <BehaviorTree>
          <KeepRunningUntilFailure>
            <SuccessThenFail/>
          </KeepRunningUntilFailure>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_decorator.cpp:452 -->
