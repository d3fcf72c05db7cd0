<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
        <Sequence>
            <AlwaysSuccess/>
            <ThrowRuntimeError/>
        </Sequence>
    </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_groot2_publisher.cpp:21 -->
