<root BTCPP_format="4" >
      <BehaviorTree ID="Main">
        <ActionWithDefaultPort message="hello"/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_ports.cpp:618 -->
