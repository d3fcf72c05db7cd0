<root BTCPP_format="4" >
      <BehaviorTree ID="Main">
        <ActionWithLockedPort/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_blackboard.cpp:818 -->
