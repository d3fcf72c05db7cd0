<root BTCPP_format="4">
      <BehaviorTree>
        <NodeWithIntPorts input="not_a_number" output="{result}"/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:942 -->
