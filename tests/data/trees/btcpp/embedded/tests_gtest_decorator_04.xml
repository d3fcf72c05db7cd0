<root BTCPP_format="4">
       <BehaviorTree>
          <ForceFailure>
            <AlwaysFailure/>
          </ForceFailure>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_decorator.cpp:315 -->
