<root BTCPP_format="4">
      <BehaviorTree ID="MainTree">
        <Issue953Action input="42;hello_world;3.14159"/>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_plugin_issue953.cpp:49 -->
