<root BTCPP_format="4">
  <BehaviorTree>
    <KeepRunning _skipIf="check==false"/>
  </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_preconditions.cpp:359 -->
