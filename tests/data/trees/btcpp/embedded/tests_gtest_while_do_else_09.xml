<root BTCPP_format="4">
       <BehaviorTree>
          <WhileDoElse>
            <AlwaysSuccess/>
          </WhileDoElse>
       </BehaviorTree>
    </root>
<!-- from BehaviorTree.CPP tests/gtest_while_do_else.cpp:227 -->
