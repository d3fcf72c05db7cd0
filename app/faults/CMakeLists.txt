# speedpilot_faults (sp::faults, namespace sp::app): the closed loop over CAN without the
# networks (expert perception, operator model, drive-by-wire gateway) and the fault-injection
# harness that runs the closed-loop fault matrix (docs/fault_matrix.md).
add_library(speedpilot_faults
  app_side.cpp
  can_loop.cpp
  car_side.cpp
  expert_perception.cpp
  fault_case.cpp
  fault_injector.cpp
  fault_matrix.cpp
  fault_run.cpp
  faulty_bus.cpp
  sim_operator.cpp)
add_library(sp::faults ALIAS speedpilot_faults)
target_link_libraries(speedpilot_faults
  PUBLIC sp::common sp::can sp::supervisor sp::controllers sp::track_sim
  PRIVATE speedpilot_warnings)

# Writes docs/fault_matrix.md: run from the repository root.
add_executable(speedpilot_fault_matrix fault_matrix_main.cpp)
target_link_libraries(speedpilot_fault_matrix PRIVATE sp::faults CLI11::CLI11 speedpilot_warnings)
