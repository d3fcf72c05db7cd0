<root BTCPP_format="4">
    <BehaviorTree ID="SubB">
        <SaySomething message="Executing SubB" />
    </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP examples/t07_load_multiple_xml.cpp:33 -->
