<root BTCPP_format="4">
      <BehaviorTree>
        <Sequence>
          <NodeWithTestPointPorts input="1.5;2.5" output="{point}"/>
          <NodeWithTestPointPorts input="{point}" output="{result}"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_port_type_rules.cpp:317 -->
