<root BTCPP_format="4" >
    <BehaviorTree ID="Main">
      <Sequence>
        <CreateCat out_cat="{pet}" />
        <UpdateAnimal animal="{pet}" />
      </Sequence>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_polymorphic_ports.cpp:415 -->
