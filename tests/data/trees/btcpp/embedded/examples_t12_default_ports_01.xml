<root BTCPP_format="4" >
      <BehaviorTree>
        <NodeWithDefaultPoints input="-1,-2"/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP examples/t12_default_ports.cpp:110 -->
