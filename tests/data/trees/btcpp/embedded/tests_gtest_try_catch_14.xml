<root BTCPP_format="4">
       <BehaviorTree>
          <Sequence>
            <TryCatch>
              <AlwaysFailure/>    <!-- try: fails immediately -->
              <AsyncCleanup/>     <!-- catch: RUNNING for 5 ticks, then SUCCESS -->
            </TryCatch>
            <TestA/>              <!-- should NOT execute: TryCatch returns FAILURE -->
          </Sequence>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_try_catch.cpp:391 -->
