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
    path_guard_supervisor_test.cpp
    speed_agreement_test.cpp
    speed_caps_test.cpp
    stop_distance_test.cpp
    supervisor_test.cpp
    takeover_state_machine_test.cpp
  LIBS sp::supervisor)

# The property suite runs with a fixed rapidcheck seed under CTest (reproducible CI); a failure
# prints the seed, RC_PARAMS="seed=N" replays it. Registered by hand (not sp_add_test) to carry
# RC_PARAMS in the test environment.
set(SPEEDPILOT_RC_SEED 1416 CACHE STRING "rapidcheck seed of the supervisor property tests under CTest")
add_executable(supervisor_property_tests supervisor_properties_test.cpp)
target_link_libraries(supervisor_property_tests PRIVATE sp::supervisor rapidcheck rapidcheck_gtest
                      GTest::gtest GTest::gtest_main speedpilot_warnings)
target_include_directories(supervisor_property_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(supervisor_property_tests TEST_PREFIX "supervisor_property_tests."
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "RC_PARAMS=seed=${SPEEDPILOT_RC_SEED}")

sp_add_test(supervisor_fault_injection_tests
  SOURCES fault_injection_test.cpp
  LIBS sp::supervisor)
