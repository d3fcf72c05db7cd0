<root BTCPP_format="4" >
        <BehaviorTree ID="MainTree">
             <BB_TestNode inpuuuut_port="{value}" />
        </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_blackboard.cpp:166 -->
