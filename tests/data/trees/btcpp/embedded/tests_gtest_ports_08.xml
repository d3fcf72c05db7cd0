<root BTCPP_format="4" >
      <BehaviorTree>
        <DefaultTestAction/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_ports.cpp:362 -->
