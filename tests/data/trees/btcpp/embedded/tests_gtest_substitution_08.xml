<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
      <Sequence>
        <Delay delay_msec="100">
          <AlwaysSuccess/>
        </Delay>
        <SaySomething name="action_to_replace" message="hello"/>
      </Sequence>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_substitution.cpp:297 -->
