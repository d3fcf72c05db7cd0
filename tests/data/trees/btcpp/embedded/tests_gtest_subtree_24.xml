<root BTCPP_format="4" main_tree_to_execute="MainTree">
    <BehaviorTree ID="MainTree">
        <ParallelAll>
            <SubTree ID="Worker" name="worker_1"/>
            <SubTree ID="Worker" name="worker_2"/>
        </ParallelAll>
    </BehaviorTree>

    <BehaviorTree ID="Worker">
        <AlwaysSuccess name="do_work"/>
    </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_subtree.cpp:886 -->
