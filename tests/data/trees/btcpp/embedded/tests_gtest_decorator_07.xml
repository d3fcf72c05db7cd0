<root BTCPP_format="4">
       <BehaviorTree>
          <Inverter>
            <AlwaysSuccess/>
          </Inverter>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_decorator.cpp:377 -->
