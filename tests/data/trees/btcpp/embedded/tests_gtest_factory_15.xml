<root BTCPP_format="4">
    <BehaviorTree>
      <AlwaysSuccess/>
    </BehaviorTree>
    <BehaviorTree>
      <AlwaysFailure/>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_factory.cpp:676 -->
