<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
      <Sequence>
        <AlwaysSuccess name="action_A"/>
        <AlwaysSuccess name="action_B"/>
      </Sequence>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_substitution.cpp:342 -->
