<root BTCPP_format="4">
      <BehaviorTree ID="MainTree">
        <AlwaysSuccess name="成功ノード"/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_name_validation.cpp:275 -->
