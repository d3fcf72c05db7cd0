<root BTCPP_format="4" >
        <BehaviorTree ID="MainTree">
            <Sequence>
                <Script code = "A:=0" />
                <Script code = "B:=0" />
                <Precondition if=" A==0 " else="FAILURE">
                    <KeepRunning _while="B==0" />
                </Precondition>
            </Sequence>
        </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_preconditions.cpp:146 -->
