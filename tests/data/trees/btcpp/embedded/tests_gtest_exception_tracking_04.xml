<root BTCPP_format="4">
      <BehaviorTree ID="MainTree">
        <Sequence>
          <SucceedingAction name="a"/>
          <SucceedingAction name="b"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_exception_tracking.cpp:174 -->
