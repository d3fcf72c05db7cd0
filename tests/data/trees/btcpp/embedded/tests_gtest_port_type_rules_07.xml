<root BTCPP_format="4">
      <BehaviorTree>
        <Sequence>
          <SetBlackboard value="42" output_key="value"/>
          <NodeWithIntPorts input="{value}" output="{result}"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:413 -->
