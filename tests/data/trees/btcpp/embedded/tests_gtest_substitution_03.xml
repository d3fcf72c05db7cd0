<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
      <Sequence>
        <Script code="mock_should_fail := true"/>
        <AlwaysSuccess name="action_A"/>
      </Sequence>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_substitution.cpp:177 -->
