<root BTCPP_format="4" main_tree_to_execute="MainTree">
    <BehaviorTree ID="MainTree">
        <ParallelAll>
            <SubTree ID="Worker" name="my_worker"/>
            <SubTree ID="Worker" name="my_worker"/>
        </ParallelAll>
    </BehaviorTree>

    <BehaviorTree ID="Worker">
        <AlwaysSuccess name="do_work"/>
    </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_subtree.cpp:823 -->
