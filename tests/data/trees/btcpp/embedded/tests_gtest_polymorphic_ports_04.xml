<root BTCPP_format="4" >
    <BehaviorTree ID="Main">
      <Sequence>
        <CreateCat out_cat="{pet}" />
        <PrintDogName in_dog="{pet}" />
      </Sequence>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_polymorphic_ports.cpp:435 -->
