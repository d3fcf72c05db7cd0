<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
      <AlwaysSuccess />
    </BehaviorTree>
    <TreeNodesModel>
      <SubTree>
        <input_port name="some_port"/>
      </SubTree>
    </TreeNodesModel>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_xml_null_subtree_id.cpp:19 -->
