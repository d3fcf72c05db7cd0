<root BTCPP_format="4" >
    <BehaviorTree ID="Main">
      <ActionIssue1046/>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_factory.cpp:537 -->
