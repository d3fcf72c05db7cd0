<root BTCPP_format="4">
    <BehaviorTree ID="ReceiveGuest">
    </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_factory.cpp:183 -->
