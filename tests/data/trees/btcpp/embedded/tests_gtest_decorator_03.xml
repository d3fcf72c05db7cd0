<root BTCPP_format="4">
       <BehaviorTree>
          <ForceFailure>
            <AlwaysSuccess/>
          </ForceFailure>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_decorator.cpp:295 -->
