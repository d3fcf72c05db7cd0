<root BTCPP_format="4">

  <BehaviorTree ID="MainTree">
    <Sequence>
      <Script code="in_name:= 'john' "/>
      <SubTree ID="MySub" sub_in_name="{in_name}"
                          sub_out_state="{out_state}"/>
      <ScriptCondition code=" out_result==69 && out_state=='ACTIVE' " />
    </Sequence>
  </BehaviorTree>

</root>
<!-- from BehaviorTree.CPP examples/t14_subtree_model.cpp:53 -->
