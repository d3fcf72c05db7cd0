<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
        <FastAction/>
    </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_wakeup.cpp:29 -->
