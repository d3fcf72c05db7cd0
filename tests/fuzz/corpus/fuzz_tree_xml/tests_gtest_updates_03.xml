<root BTCPP_format="4" >
      <BehaviorTree ID="Main">
        <Sequence>
          <Script code="A:=1;B:=1"/>
          <SubTree ID="Check" _autoremap="true"/>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_updates.cpp:61 -->
