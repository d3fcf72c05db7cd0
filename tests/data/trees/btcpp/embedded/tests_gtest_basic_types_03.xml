<root BTCPP_format="4">
       <BehaviorTree>
          <Sequence name="MySequence">
            <AlwaysSuccess name="Success1"/>
          </Sequence>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_basic_types.cpp:319 -->
