<root BTCPP_format="4">
  <BehaviorTree ID="MainTree">
    <AlwaysSuccess/>
  </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_groot2_publisher_thread_safety.cpp:15 -->
