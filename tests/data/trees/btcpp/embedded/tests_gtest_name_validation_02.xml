<root BTCPP_format="4">
      <BehaviorTree ID="My_Main_Tree">
        <AlwaysSuccess/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_name_validation.cpp:144 -->
