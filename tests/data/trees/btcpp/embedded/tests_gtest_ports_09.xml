<root BTCPP_format="4" >
      <BehaviorTree>
        <NodeWithDefaultPoints input="-1,-2"/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_ports.cpp:432 -->
