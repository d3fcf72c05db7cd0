<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
      <AlwaysSuccess name="target_node"/>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_substitution.cpp:529 -->
