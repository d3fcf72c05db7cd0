<root BTCPP_format="4">
      <BehaviorTree>
        <NodeWithTestPointPorts input="1.5" output="{result}"/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:995 -->
