# controllers/: pure control laws (PID with fuzzy gain adaptation, lateral limiter).
# Depends on common/ and fuzzylite (+ yaml-cpp for the tuning file); nothing of the tree,
# CAN, OpenCV or the simulator.
add_library(speedpilot_controllers
  curvature_limiter.cpp
  fuzzy_gain_scheduler.cpp
  pid.cpp
  speed_config_io.cpp
  speed_controller.cpp
  speed_controller_config.cpp
  step_metrics.cpp)
target_link_libraries(speedpilot_controllers
  PUBLIC sp::common
  PRIVATE ${FUZZYLITE_LIB} yaml-cpp speedpilot_warnings)
target_include_directories(speedpilot_controllers SYSTEM PRIVATE ${FUZZYLITE_INCLUDE})
add_library(sp::controllers ALIAS speedpilot_controllers)
