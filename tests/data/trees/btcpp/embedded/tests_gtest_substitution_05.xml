<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
      <AlwaysSuccess name="action_A"/>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_substitution.cpp:237 -->
