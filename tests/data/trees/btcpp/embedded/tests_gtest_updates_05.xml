<root BTCPP_format="4" >
      <BehaviorTree ID="Main">
        <Repeat num_cycles="2" >
          <Sequence>
            <Script code="A:=1"/>
            <SubTree ID="Check" _autoremap="true"/>
          </Sequence>
        </Repeat>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_updates.cpp:113 -->
