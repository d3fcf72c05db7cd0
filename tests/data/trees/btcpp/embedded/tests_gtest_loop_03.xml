<root BTCPP_format="4">
       <BehaviorTree>
          <LoopString queue="hello;world;test" value="{val}">
            <RecordStringValue value="{val}"/>
          </LoopString>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_loop.cpp:116 -->
