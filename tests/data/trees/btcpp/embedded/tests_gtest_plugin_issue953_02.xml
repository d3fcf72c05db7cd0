<root BTCPP_format="4">
      <BehaviorTree ID="MainTree">
        <Sequence>
          <Script code="my_data := '99;from_script;2.718'" />
          <Issue953Action input="{my_data}"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_plugin_issue953.cpp:84 -->
