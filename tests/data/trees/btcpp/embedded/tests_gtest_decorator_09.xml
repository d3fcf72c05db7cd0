<root BTCPP_format="4">
       <BehaviorTree>
          <Sequence>
            <Inverter>
              <AlwaysFailure/>
            </Inverter>
            <AlwaysSuccess/>
          </Sequence>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_decorator.cpp:418 -->
