<root BTCPP_format="4">
  <BehaviorTree>
    <KeepRunningUntilFailure _skipIf="check == true">
      <AlwaysSuccess/>
    </KeepRunningUntilFailure>
  </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_preconditions.cpp:336 -->
