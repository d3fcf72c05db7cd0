<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
        <Sequence name="root_sequence">
            <PathFollow/>
        </Sequence>
    </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_interface.cpp:31 -->
