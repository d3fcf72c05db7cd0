<root BTCPP_format="4">
    <BehaviorTree ID="MyTree">
      <AlwaysSuccess/>
    </BehaviorTree>
  </root>
<!-- from BehaviorTree.CPP tests/gtest_factory.cpp:593 -->
