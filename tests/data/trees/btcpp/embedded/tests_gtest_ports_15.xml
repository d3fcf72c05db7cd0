<root BTCPP_format="4">
      <BehaviorTree ID="MainTree">
        <ActionWithDefaultEmptyVector />
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_ports.cpp:760 -->
