<root BTCPP_format="4">
      <BehaviorTree ID="MainTree">
        <SubTree ID="LoopSubTree" queue="1;2;3" />
      </BehaviorTree>

      <BehaviorTree ID="LoopSubTree">
        <LoopDouble queue="{queue}" value="{number}">
          <CollectDouble value="{number}" />
        </LoopDouble>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_ports.cpp:843 -->
