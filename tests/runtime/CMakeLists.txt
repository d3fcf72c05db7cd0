# tests/runtime: the one control loop, its control core, map inputs, the CAN vehicle port and
# the simulator's side of the port (closed loop direct and over CAN, operator, shipped models).
foreach(unit control_core map_inputs can_vehicle demo_tree)
  sp_add_test(runtime_${unit}_test SOURCES ${unit}_test.cpp LIBS sp::runtime)
endforeach()
foreach(unit closed_loop operator can_lap faulty_bus)
  sp_add_test(runtime_${unit}_test SOURCES ${unit}_test.cpp LIBS sp::runtime_sim)
endforeach()
# The shipped models' CI drive goes through the endurance runner, so it checks what endurance reports.
sp_add_test(runtime_shipped_models_test SOURCES shipped_models_test.cpp LIBS sp::endurance)
# The network policies' episode handling at rest, on tiny nets saved by the trainer's model I/O.
if(TARGET sp::runtime_nets)
  sp_add_test(runtime_net_policy_test SOURCES net_policy_test.cpp LIBS sp::runtime_nets sp::nets)
endif()
