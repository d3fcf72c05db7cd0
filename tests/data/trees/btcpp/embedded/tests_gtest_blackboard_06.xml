<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
      <SetBlackboard value="{first_point}" output_key="other_point" />
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_blackboard.cpp:444 -->
