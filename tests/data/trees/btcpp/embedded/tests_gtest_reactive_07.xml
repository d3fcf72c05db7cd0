<root BTCPP_format="4">
  <BehaviorTree>
    <ReactiveSequence>
      <DynamicCondition/>
      <TrackingAction/>
    </ReactiveSequence>
  </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_reactive.cpp:263 -->
