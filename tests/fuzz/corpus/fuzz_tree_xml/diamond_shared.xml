<root BTCPP_format="4">
  <BehaviorTree ID="Shared"><AlwaysSuccess/></BehaviorTree>
</root>
