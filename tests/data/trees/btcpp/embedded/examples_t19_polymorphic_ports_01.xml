<root BTCPP_format="4" >
   <BehaviorTree ID="MainTree">
     <Sequence>
       <CreateCat    animal="{pet}" />
       <SayHi        animal="{pet}" />
       <CreateSphynx animal="{pet2}" />
       <SayHi        animal="{pet2}" />
     </Sequence>
   </BehaviorTree>
 </root>
<!-- from BehaviorTree.CPP examples/t19_polymorphic_ports.cpp:126 -->
