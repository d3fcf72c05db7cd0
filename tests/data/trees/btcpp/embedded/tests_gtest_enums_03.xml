<root BTCPP_format="4" >
      <BehaviorTree ID="MainTree">
        <Sequence>
          <Script code=" fault_status := NO_FAULT " />
          <PrintEnum enum="{fault_status}"/>

          <SubTree ID="FailsafeCheck"
            health="false"
            trigger_fault_status="LOW_BATTERY"
            fault_status="{=}" />

          <PrintEnum enum="{fault_status}"/>
        </Sequence>
      </BehaviorTree>

      <BehaviorTree ID="FailsafeCheck">
        <ForceSuccess>
          <IsHealthOk
              health="{health}"
              _onFailure="fault_status = trigger_fault_status"/>
        </ForceSuccess>
      </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_enums.cpp:214 -->
