<root BTCPP_format="4" >
  <BehaviorTree ID="MainTree">
    <AlwaysFailure/>
  </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_factory.cpp:388 -->
