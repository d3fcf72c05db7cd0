<root BTCPP_format="4" main_tree_to_execute="A">
  <include path="include_cycle_b.xml"/>
  <BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
</root>
