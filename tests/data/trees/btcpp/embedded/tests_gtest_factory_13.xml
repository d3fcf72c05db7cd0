<root BTCPP_format="4">
    <BehaviorTree ID="Main">
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_factory.cpp:646 -->
