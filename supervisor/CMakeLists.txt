# Safety supervisor: depends on common/ and the standard library only (SPEC: it must stay
# trustworthy when the networks, controllers or simulator are wrong).
add_library(speedpilot_supervisor
  bus_watchdog.cpp
  camera_watchdog.cpp
  command_gate.cpp
  events.cpp
  faults.cpp
  limits.cpp
  minimal_risk_profile.cpp
  network_watchdog.cpp
  path_guard.cpp
  speed_agreement.cpp
  speed_caps.cpp
  stop_distance.cpp
  supervisor.cpp
  takeover_state_machine.cpp
)
target_link_libraries(speedpilot_supervisor PUBLIC sp::common PRIVATE speedpilot_warnings)
add_library(sp::supervisor ALIAS speedpilot_supervisor)
