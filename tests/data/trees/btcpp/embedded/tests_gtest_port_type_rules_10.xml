<root BTCPP_format="4">
      <BehaviorTree>
        <NodeWithVectorPorts input="1.0;2.0;3.0"/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:487 -->
