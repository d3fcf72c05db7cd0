<root BTCPP_format="4">
     <BehaviorTree>
        <Sequence>
            <Action_A/>
            <Action_B/>
        </Sequence>
     </BehaviorTree>
 </root>
<!-- from BehaviorTree.CPP examples/t08_additional_node_args.cpp:91 -->
