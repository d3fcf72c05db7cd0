<root BTCPP_format="4">
      <BehaviorTree>
        <Sequence>
          <NodeWithStringPorts input="42" output="{value}"/>
          <NodeWithIntPorts input="{value}" output="{test_int}"/>
          <NodeWithDoublePorts input="{value}" output="{test_double}"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:1014 -->
