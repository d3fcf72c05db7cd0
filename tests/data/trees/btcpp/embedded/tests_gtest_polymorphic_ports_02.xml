<root BTCPP_format="4" >
    <BehaviorTree ID="Main">
      <Sequence>
        <CreateSphynx out_sphynx="{pet}" />
        <PrintAnimalName in_animal="{pet}" />
      </Sequence>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_polymorphic_ports.cpp:375 -->
