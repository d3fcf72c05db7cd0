<root BTCPP_format="4">
       <BehaviorTree>
          <Sequence>
            <AlwaysSuccess/>
          </Sequence>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_basic_types.cpp:284 -->
