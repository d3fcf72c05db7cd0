# speedpilot_bt: behavior-tree core with BehaviorTree.CPP v4 semantics and XML (see behavior_tree.h).
add_library(speedpilot_bt
  errors.cpp
  node_status.cpp
  string_conversion.cpp
  ports.cpp
  blackboard.cpp
  tree_node.cpp
  action_node.cpp
  controls/sequence_node.cpp
  controls/sequence_with_memory_node.cpp
  controls/reactive_sequence.cpp
  controls/fallback_node.cpp
  controls/reactive_fallback.cpp
  controls/parallel_node.cpp
  controls/if_then_else_node.cpp
  controls/while_do_else_node.cpp
  decorators/retry_node.cpp
  decorators/repeat_node.cpp
  decorators/timeout_node.cpp
  decorators/delay_node.cpp
  actions/sleep_node.cpp
  actions/set_blackboard_node.cpp
  tree.cpp
  xml_loader.cpp
  tree_builder.cpp
  factory.cpp
  tree_nodes_model.cpp
  introspection.cpp
)
add_library(sp::bt ALIAS speedpilot_bt)
target_link_libraries(speedpilot_bt PUBLIC sp::common PRIVATE tinyxml2::tinyxml2 speedpilot_warnings)
