<root BTCPP_format="4" main_tree_to_execute="MainTree">
    <BehaviorTree ID="MainTree">
        <Sequence>
            <SubTree ID="Task" name="my_task"/>
            <SubTree ID="Task" name="my_task"/>
        </Sequence>
    </BehaviorTree>

    <BehaviorTree ID="Task">
        <AlwaysSuccess/>
    </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_subtree.cpp:849 -->
