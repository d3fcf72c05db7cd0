<root BTCPP_format="4" >
      <BehaviorTree ID="MainTree">
         <Sequence name="root">
             <AlwaysSuccess/>
             <SubTree ID="MainTree" />
         </Sequence>
      </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_subtree.cpp:739 -->
