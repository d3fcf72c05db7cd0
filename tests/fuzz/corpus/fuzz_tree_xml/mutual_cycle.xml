<root BTCPP_format="4" main_tree_to_execute="A">
  <include path="inc.xml"/>
  <BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
</root>
--include--
<root BTCPP_format="4">
  <include path="main.xml"/>
  <BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree>
</root>
