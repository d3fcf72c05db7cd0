<root BTCPP_format="4">
  <BehaviorTree ID="TestTree">
    <Parallel success_count="2" failure_count="1">
      <ReactiveSequence>
        <TestCondition name="cond1"/>
        <Sleep msec="200"/>
      </ReactiveSequence>
      <ReactiveSequence>
        <TestCondition name="cond2"/>
        <Sleep msec="200"/>
      </ReactiveSequence>
    </Parallel>
  </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_parallel.cpp:660 -->
