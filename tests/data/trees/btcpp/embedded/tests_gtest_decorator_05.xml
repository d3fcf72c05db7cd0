<root BTCPP_format="4">
       <BehaviorTree>
          <ForceSuccess>
            <AlwaysFailure/>
          </ForceSuccess>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_decorator.cpp:336 -->
