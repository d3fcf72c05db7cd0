<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
        <ThrowRuntimeError/>
    </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_groot2_publisher.cpp:13 -->
