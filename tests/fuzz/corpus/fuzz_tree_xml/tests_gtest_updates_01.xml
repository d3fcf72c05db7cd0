<root BTCPP_format="4" >
    <BehaviorTree ID="Check">
      <Sequence>

        <Fallback>
          <WasEntryUpdated entry="A"/>
          <TestA/>
        </Fallback>

        <SkipUnlessUpdated entry="A">
          <TestB/>
        </SkipUnlessUpdated>

      </Sequence>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_updates.cpp:12 -->
