<root BTCPP_format="4">
  <include path="include_self.xml"/>
  <BehaviorTree ID="Self"><AlwaysSuccess/></BehaviorTree>
</root>
