<root BTCPP_format="4" >
       <BehaviorTree>
          <Delay delay_msec="100">
            <AlwaysSuccess/>
          </Delay>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_decorator.cpp:252 -->
