<root BTCPP_format="4">
      <BehaviorTree>
        <NodeWithIntPorts input="42" output="{result}"/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:959 -->
