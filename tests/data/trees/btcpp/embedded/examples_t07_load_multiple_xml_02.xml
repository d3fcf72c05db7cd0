<root BTCPP_format="4">
    <BehaviorTree ID="SubA">
        <SaySomething message="Executing SubA" />
    </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP examples/t07_load_multiple_xml.cpp:26 -->
