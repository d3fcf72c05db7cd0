<root BTCPP_format="4" >
       <BehaviorTree>
          <Sequence>
            <RunOnce> <TestA/> </RunOnce>
            <TestB/>
          </Sequence>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_decorator.cpp:224 -->
