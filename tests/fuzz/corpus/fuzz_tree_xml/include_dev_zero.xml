<root BTCPP_format="4">
  <include path="/dev/zero"/>
  <BehaviorTree ID="Main"><AlwaysSuccess/></BehaviorTree>
</root>
