<root BTCPP_format="4" main_tree_to_execute="Left">
  <include path="diamond_shared.xml"/>
  <BehaviorTree ID="Left"><SubTree ID="Shared"/></BehaviorTree>
</root>
