<root BTCPP_format="4">
      <BehaviorTree ID="检查门">
        <AlwaysSuccess/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_name_validation.cpp:264 -->
