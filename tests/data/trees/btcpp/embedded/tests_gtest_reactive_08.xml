<root BTCPP_format="4">
  <BehaviorTree>
    <ReactiveFallback>
      <AlwaysSuccess/>
      <TestA/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_reactive.cpp:300 -->
