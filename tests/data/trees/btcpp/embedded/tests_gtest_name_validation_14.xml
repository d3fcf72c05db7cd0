<root BTCPP_format="4">
      <BehaviorTree ID="Türöffner">
        <AlwaysSuccess/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_name_validation.cpp:286 -->
