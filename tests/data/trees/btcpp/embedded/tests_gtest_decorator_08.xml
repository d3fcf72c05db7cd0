<root BTCPP_format="4">
       <BehaviorTree>
          <Inverter>
            <AlwaysFailure/>
          </Inverter>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_decorator.cpp:397 -->
