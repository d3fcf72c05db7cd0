<root BTCPP_format="4" >
      <BehaviorTree ID="Main">
        <Sequence>
          <Script code="A:=1"/>
          <Repeat num_cycles="2" >
            <SubTree ID="Check" _autoremap="true"/>
          </Repeat>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_updates.cpp:86 -->
