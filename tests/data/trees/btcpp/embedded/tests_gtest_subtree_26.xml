<root BTCPP_format="4" main_tree_to_execute="MainTree">
    <BehaviorTree ID="MainTree">
        <Sequence>
            <SubTree ID="Level1" name="task"/>
            <SubTree ID="Level1" name="task"/>
        </Sequence>
    </BehaviorTree>

    <BehaviorTree ID="Level1">
        <AlwaysSuccess name="work"/>
    </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_subtree.cpp:956 -->
