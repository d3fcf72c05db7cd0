<root BTCPP_format="4">
      <BehaviorTree>
        <Sequence>
          <NodeWithIntPorts input="42" output="{matching}"/>
          <NodeWithGenericPorts input="{matching}" output="{generic_out}"/>
          <NodeWithIntPorts input="{matching}" output="{result}"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:920 -->
