<root BTCPP_format="4">
      <BehaviorTree>
        <Sequence>
          <NodeWithStringPorts input="hello" output="{value}"/>
          <NodeWithGenericPorts input="{value}"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:367 -->
