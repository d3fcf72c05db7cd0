<root BTCPP_format="4">
      <BehaviorTree>
        <Sequence>
          <NodeWithIntPorts input="21" output="{value}"/>
          <NodeWithIntPorts input="{value}" output="{result}"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:271 -->
