<root BTCPP_format="4" >
      <BehaviorTree ID="Main">
        <Sequence>
          <ActionWithNodeType name="test_action" type="Action"/>
          <ActionWithNodeType name="test_control" type="Control"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_enums.cpp:283 -->
