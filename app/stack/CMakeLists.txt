# speedpilot_stack: the closed-loop driving stack (camera -> policies -> supervisor ->
# controllers -> actuation), orchestrated by the behavior tree. Torch-free: the network
# policies talk to nets/ through its torch-free predictor headers.
add_library(speedpilot_stack
  control_core.cpp
  comfort.cpp
  driving_stack.cpp
  endurance.cpp
  forward_camera.cpp
  lap_events.cpp
  operator.cpp
  operator_script.cpp
  stack_builder.cpp
  oracle_policy.cpp
  sim_camera.cpp
  stack_config.cpp
  stack_nodes.cpp
)
target_link_libraries(speedpilot_stack
  PUBLIC sp::common sp::bt sp::supervisor sp::controllers sp::track_sim ${OpenCV_LIBS}
  PRIVATE nlohmann_json::nlohmann_json speedpilot_warnings)
target_include_directories(speedpilot_stack SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
add_library(sp::stack ALIAS speedpilot_stack)
# The network policies, when nets/ is built (torch stays behind nets/predictor.h).
if(TARGET speedpilot_nets)
  target_sources(speedpilot_stack PRIVATE net_policy.cpp)
  target_link_libraries(speedpilot_stack PRIVATE sp::nets)
  target_compile_definitions(speedpilot_stack PUBLIC SPEEDPILOT_STACK_HAS_NETS=1)
endif()
