<root BTCPP_format="4" >
    <BehaviorTree ID="Main">
      <Script code="A:=5;&#10;B:=6"/>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/script_parser_test.cpp:516 -->
