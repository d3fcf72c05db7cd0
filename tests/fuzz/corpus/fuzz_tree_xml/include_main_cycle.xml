<root BTCPP_format="4">
  <include path="main.xml"/>
  <BehaviorTree><AlwaysSuccess/></BehaviorTree>
</root>
