<root BTCPP_format="4" >
      <BehaviorTree ID="MainTree">
        <Sequence>
          <Script code = "x:=0; y:=0" />
          <RetryUntilSuccessful num_attempts="5">
            <AlwaysFailure _onFailure="x  += 1"  _post="y  += 1" />
          </RetryUntilSuccessful>
        </Sequence>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_postconditions.cpp:45 -->
