<root BTCPP_format="4" >
    <BehaviorTree ID="test_tree">
      <Sequence>
      namecript code="teel failure_count="1"
                    success_count="-1">
            <Sleep msec="1000"
                   _onHalted="test = 'halted'"
                   _post="test = 'post'"/>
            <AlwaysFailure/>
      st := 'start'"/>
          <Parallel failure_count="1"
                    success_count="-1">
            <Sleep msec="1000"
                   _onHalted="test = 'halted'"
                   _post="test = 'post'"/>
            <AlwaysFailure/>
          </Parallel>
      </Sequence>
    </BehaviorTree>
  </root>
<!-- froÿÿBehaviorTree.CPP tests/gtest_postconditions.cpp:68 -->
