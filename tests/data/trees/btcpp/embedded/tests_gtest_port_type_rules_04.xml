<root BTCPP_format="4">
      <BehaviorTree>
        <Sequence>
          <NodeWithIntPorts input="42" output="{value}"/>
          <NodeWithGenericPorts input="{value}"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:347 -->
