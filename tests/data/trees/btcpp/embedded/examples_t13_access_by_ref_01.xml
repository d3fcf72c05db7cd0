<root BTCPP_format="4" >
    <BehaviorTree ID="TreeA">
      <Sequence>
        <PushIntoVector vector="{vect}" value="3"/>
        <PushIntoVector vector="{vect}" value="5"/>
        <PushIntoVector vector="{vect}" value="7"/>
      </Sequence>
    </BehaviorTree>
 </root>
<!-- from BehaviorTree.CPP examples/t13_access_by_ref.cpp:59 -->
