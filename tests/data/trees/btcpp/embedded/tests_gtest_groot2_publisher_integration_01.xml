<root BTCPP_format="4">
  <BehaviorTree ID="MainTree">
    <CountAction/>
  </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_groot2_publisher_integration.cpp:15 -->
