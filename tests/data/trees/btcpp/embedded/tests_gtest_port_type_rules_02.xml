<root BTCPP_format="4">
      <BehaviorTree>
        <Sequence>
          <NodeWithStringPorts input="hello" output="{value}"/>
          <NodeWithStringPorts input="{value}" output="{result}"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:294 -->
