<root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <NonExistentNodeType/>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_factory.cpp:770 -->
