<root BTCPP_format="4" >
      <BehaviorTree>
        <NodeWithDefaultNullptr/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_ports.cpp:571 -->
