<root BTCPP_format="4">
    <BehaviorTree ID="Child">
      <AlwaysSuccess />
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_substitution.cpp:267 -->
