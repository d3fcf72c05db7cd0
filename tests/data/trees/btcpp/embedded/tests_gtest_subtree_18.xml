<root BTCPP_format="4">
    <BehaviorTree ID="PrintToConsole">\n"
      <Sequence>
        <PrintToConsole message="world"/>
      </Sequence>
    </BehaviorTree>

    <BehaviorTree ID="MainTree">
      <Sequence>
        <PrintToConsole message="hello"/>
        <SubTree ID="PrintToConsole"/>
      </Sequence>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_subtree.cpp:709 -->
