# runtime/: the one control loop and its vehicle port (sp::runtime, namespace sp::rt), and the
# simulator's side of that port (sp::runtime_sim). Arrows: runtime -> {supervisor, controllers,
# bt, vehicle_io, nets}; only runtime_sim reaches track_sim.
add_library(speedpilot_runtime
  control_core.cpp
  control_loop.cpp
  loop_config.cpp
  loop_nodes.cpp
  map_inputs.cpp
  can/can_vehicle.cpp)
target_link_libraries(speedpilot_runtime
  PUBLIC sp::common sp::bt sp::supervisor sp::controllers sp::can sp::camera ${OpenCV_LIBS}
  PRIVATE speedpilot_warnings)
target_include_directories(speedpilot_runtime SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
add_library(sp::runtime ALIAS speedpilot_runtime)
# The network policies, when nets/ is built (torch stays behind nets/predictor.h): a library of
# their own, so that what links sp::runtime alone (the speedpilot front end's `tree` tools) does
# not load LibTorch.
if(TARGET speedpilot_nets)
  add_library(speedpilot_runtime_nets net_policy.cpp)
  target_link_libraries(speedpilot_runtime_nets PUBLIC sp::runtime PRIVATE sp::nets speedpilot_warnings)
  add_library(sp::runtime_nets ALIAS speedpilot_runtime_nets)
endif()

add_library(speedpilot_runtime_sim
  sim/can_sim_vehicle.cpp
  sim/faulty_bus.cpp
  sim/forward_camera.cpp
  sim/lap_events.cpp
  sim/operator.cpp
  sim/operator_script.cpp
  sim/oracle_policy.cpp
  sim/sim_camera.cpp
  sim/sim_car.cpp
  sim/sim_run.cpp
  sim/sim_vehicle.cpp)
target_link_libraries(speedpilot_runtime_sim PUBLIC sp::runtime sp::track_sim PRIVATE speedpilot_warnings)
add_library(sp::runtime_sim ALIAS speedpilot_runtime_sim)
if(TARGET speedpilot_nets)
  target_compile_definitions(speedpilot_runtime_sim PRIVATE SPEEDPILOT_RUNTIME_HAS_NETS=1)
  target_link_libraries(speedpilot_runtime_sim PUBLIC sp::runtime_nets)
endif()
