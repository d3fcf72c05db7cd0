<root BTCPP_format="4" main_tree_to_execute="MainTree">
      <BehaviorTree ID="MainTree">
         <Sequence name="root">
             <AlwaysSuccess/>
             <SubTree ID="TreeA" />
         </Sequence>
      </BehaviorTree>

      <BehaviorTree ID="TreeA">
         <Sequence name="root">
             <AlwaysSuccess/>
             <SubTree ID="TreeB" />
         </Sequence>
      </BehaviorTree>

      <BehaviorTree ID="TreeB">
         <Sequence name="root">
             <AlwaysSuccess/>
             <SubTree ID="MainTree" />
         </Sequence>
      </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_subtree.cpp:760 -->
