<root BTCPP_format="4">
      <BehaviorTree>
        <Sequence>
          <SetBlackboard value="1.0;2.0" output_key="point"/>
          <NodeWithTestPointPorts input="{point}" output="{result}"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:460 -->
