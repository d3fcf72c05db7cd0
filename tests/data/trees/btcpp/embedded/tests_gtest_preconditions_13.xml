<root BTCPP_format="4" >
        <BehaviorTree ID="MainTree">
            <Sequence>
                <AlwaysSuccess _skipIf="skip"/>
            </Sequence>
        </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_preconditions.cpp:483 -->
