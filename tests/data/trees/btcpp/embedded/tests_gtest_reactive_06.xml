<root BTCPP_format="4">
  <BehaviorTree>
    <ReactiveSequence>
      <AlwaysFailure/>
      <TestA/>
    </ReactiveSequence>
  </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_reactive.cpp:199 -->
