<root BTCPP_format="4">
  <BehaviorTree>
    <ReactiveSequence>
      <TestA/>
      <TestB/>
      <TestC/>
    </ReactiveSequence>
  </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_reactive.cpp:370 -->
