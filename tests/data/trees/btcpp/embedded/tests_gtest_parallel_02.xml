<root BTCPP_format="4">
  <BehaviorTree ID="MainTree">
    <ParallelAll max_failures="1">
      <BadTest name="first"/>
      <GoodTest name="second"/>
      <GoodTest name="third"/>
    </ParallelAll>
  </BehaviorTree>
</root>
<!-- from BehaviorTree.CPP tests/gtest_parallel.cpp:469 -->
