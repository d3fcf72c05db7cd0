<root BTCPP_format="4">
  <include path="include_cycle_a.xml"/>
  <BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree>
</root>
