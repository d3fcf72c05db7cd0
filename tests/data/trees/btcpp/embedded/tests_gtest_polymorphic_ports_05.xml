<root BTCPP_format="4" >
    <BehaviorTree ID="Main">
      <Sequence>
        <CreateCatAsAnimal out_animal="{pet}" />
        <PrintCatName in_cat="{pet}" />
      </Sequence>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_polymorphic_ports.cpp:454 -->
