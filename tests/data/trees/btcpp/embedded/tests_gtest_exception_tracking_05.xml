<root BTCPP_format="4">
      <BehaviorTree ID="MainTree">
        <ThrowingAction name="my_action"/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_exception_tracking.cpp:200 -->
