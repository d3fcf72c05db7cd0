# Tests for supervisor/ (one file per unit). ctest names carry the executable, so
#   ctest --test-dir <build> -R '^supervisor_'
# runs exactly these (gtest suites are named Sup*).
sp_add_test(supervisor_unit_tests
  SOURCES
    bus_watchdog_test.cpp
    camera_watchdog_test.cpp
    command_gate_test.cpp
    faults_test.cpp
    limits_test.cpp
    minimal_risk_profile_test.cpp
    network_watchdog_test.cpp
    path_guard_test.cpp
    speed_agreement_test.cpp
    speed_caps_test.cpp
    stop_distance_test.cpp
    supervisor_test.cpp
    takeover_state_machine_test.cpp
  LIBS sp::supervisor)

sp_add_test(supervisor_property_tests
  SOURCES supervisor_properties_test.cpp
  LIBS sp::supervisor rapidcheck rapidcheck_gtest)

sp_add_test(supervisor_fault_injection_tests
  SOURCES fault_injection_test.cpp
  LIBS sp::supervisor)
