# speedpilot_faults (sp::faults, namespace sp::app): the closed-loop fault matrix — each fault
# injected into the one runtime driving the simulated car over the CAN link (docs/fault_matrix.md).
add_library(speedpilot_faults fault_case.cpp fault_injector.cpp fault_matrix.cpp fault_run.cpp lateral_fault.cpp run_trace.cpp)
add_library(sp::faults ALIAS speedpilot_faults)
target_link_libraries(speedpilot_faults PUBLIC sp::runtime_sim PRIVATE speedpilot_warnings)

# Writes docs/fault_matrix.md: run from the repository root.
add_executable(speedpilot_fault_matrix fault_matrix_main.cpp)
target_link_libraries(speedpilot_fault_matrix PRIVATE sp::faults CLI11::CLI11 speedpilot_warnings)
