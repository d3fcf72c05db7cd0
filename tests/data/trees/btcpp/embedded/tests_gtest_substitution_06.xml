<root BTCPP_format="4">
    <BehaviorTree ID="Parent">
      <SubTree ID="Child" name="child" />
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_substitution.cpp:259 -->
