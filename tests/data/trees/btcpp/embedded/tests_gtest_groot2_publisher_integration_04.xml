<root BTCPP_format="4" main_tree_to_execute="MainTree">
       <BehaviorTree ID="MainTree">
          <Sequence>
            <AlwaysSuccess name="MainAction"/>
            <SubTree ID="ChildA" name="ChildA"/>
            <SubTree ID="ChildB" name="ChildB"/>
          </Sequence>
       </BehaviorTree>

       <BehaviorTree ID="ChildA">
          <AlwaysSuccess name="ChildActionA"/>
       </BehaviorTree>

       <BehaviorTree ID="ChildB">
          <AlwaysSuccess name="ChildActionB"/>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_groot2_publisher_integration.cpp:84 -->
