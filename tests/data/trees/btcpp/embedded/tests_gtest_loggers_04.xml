<root BTCPP_format="4">
       <BehaviorTree>
          <AlwaysSuccess/>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_loggers.cpp:463 -->
