<root BTCPP_format="4">
  <BehaviorTree>
    <ReactiveFallback>
      <AlwaysFailure/>
      <AlwaysFailure/>
      <AlwaysFailure/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_reactive.cpp:322 -->
