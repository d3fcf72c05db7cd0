<root BTCPP_format="4"></root>
<!-- from BehaviorTree.CPP tests/gtest_factory.cpp:758 -->
