<root BTCPP_format="4">
  <BehaviorTree>
    <ReactiveSequence>
      <CountingCondition/>
      <Sleep msec="50"/>
    </ReactiveSequence>
  </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_reactive.cpp:403 -->
