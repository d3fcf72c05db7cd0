<root BTCPP_format="4">

    <BehaviorTree ID="Main">
      <Sequence>
        <KeepRunning _while="A==1" _onHalted="B=69" />
      </Sequence>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_preconditions.cpp:449 -->
