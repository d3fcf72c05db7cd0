<root BTCPP_format="4">
       <BehaviorTree>
          <LoopDouble queue="1.5;2.5;3.5" value="{val}">
            <RecordDoubleValue value="{val}"/>
          </LoopDouble>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_loop.cpp:79 -->
