<root BTCPP_format="4">
  <include path="diamond_shared.xml"/>
  <BehaviorTree ID="Right"><SubTree ID="Shared"/></BehaviorTree>
</root>
