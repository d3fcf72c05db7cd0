<root BTCPP_format="4">
         <BehaviorTree>
            <Sequence>
              <AlwaysSuccess name="ActionA"/>
              <AlwaysSuccess name="ActionB"/>
            </Sequence>
         </BehaviorTree>
      </root>
<!-- from BehaviorTree.CPP tests/gtest_loggers.cpp:48 -->
