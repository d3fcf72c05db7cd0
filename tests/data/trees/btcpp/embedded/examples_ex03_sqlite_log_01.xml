<root BTCPP_format="4">

  <BehaviorTree ID="MainTree">
    <Sequence>

      <Script code="type:='A'" />
      <SetTask type="{type}" task="{task}" />
      <SubTree ID="ExecuteTaskA" task="{task}" _skipIf=" type!='A' " />

      <Script code="type:='B'" />
      <SetTask type="{type}" task="{task}" />
      <SubTree ID="ExecuteTaskB" task="{task}" _skipIf=" type!='B' " />

    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="ExecuteTaskA">
    <Sequence>
      <Sleep msec="1000"/>
      <SaySomething message="executed command A" />
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="ExecuteTaskB">
    <Sequence>
      <Sleep msec="1000"/>
      <SaySomething message="executed command B" />
    </Sequence>
  </BehaviorTree>

</root>
<!-- from BehaviorTree.CPP examples/ex03_sqlite_log.cpp:53 -->
