<root BTCPP_format="4" >
      <BehaviorTree ID="Main">
        <Sequence>
          <SubTree ID="Check" _autoremap="true"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_updates.cpp:37 -->
