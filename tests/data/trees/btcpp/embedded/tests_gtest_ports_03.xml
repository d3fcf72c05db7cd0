<root BTCPP_format="4" >
        <BehaviorTree ID="MainTree">
            <NodeWithPorts da_port="66" />
        </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_ports.cpp:89 -->
