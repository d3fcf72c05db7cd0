<root BTCPP_format="4">
     <BehaviorTree>
        <MoveTo  goal="-1;3;0.5" />
     </BehaviorTree>
 </root>
<!-- from BehaviorTree.CPP examples/ex01_wrap_legacy.cpp:56 -->
