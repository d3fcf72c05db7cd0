<root BTCPP_format="4">
    <BehaviorTree>
    <SetBlackboard output_key="arg1" value="1" />
    </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_logger_zmq.cpp:32 -->
