<root BTCPP_format="4">
       <BehaviorTree>
          <ForceSuccess>
            <AlwaysSuccess/>
          </ForceSuccess>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_decorator.cpp:356 -->
