<root BTCPP_format="4">
      <BehaviorTree ID="MainTree">
        <ThrowingAction name="thrower"/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_exception_tracking.cpp:66 -->
