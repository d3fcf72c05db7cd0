<root BTCPP_format="4">
      <BehaviorTree>
        <Sequence>
          <NodeWithIntPorts input="10" output="{value}"/>
          <NodeWithGenericPorts input="{value}" output="{generic}"/>
          <NodeWithIntPorts input="{value}" output="{result}"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:895 -->
