<root BTCPP_format="4" main_tree_to_execute="A">
  <include path="inc.xml"/>
  <BehaviorTree ID="A"><Sequence><Script code="x := 1; y := x + 2 * 3"/><SubTree ID="B" v="{x}"/></Sequence></BehaviorTree>
</root>
--include--
<root BTCPP_format="4">
  <BehaviorTree ID="B"><ScriptCondition code="v == 1 &amp;&amp; RED == 0" _onSuccess="z := 'ok' .. v"/></BehaviorTree>
</root>
