<root BTCPP_format="4">
      <BehaviorTree ID="root">
        <AlwaysSuccess/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_name_validation.cpp:166 -->
