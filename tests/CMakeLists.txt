include(GoogleTest)

# sp_add_test(NAME SOURCES... LIBS ...): one GoogleTest executable, registered with CTest.
# Tests run from the repository root so they can read assets/ and ../shared/.
function(sp_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main speedpilot_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "SPEEDPILOT_ROOT=${PROJECT_SOURCE_DIR}")
endfunction()

set(SPEEDPILOT_TEST_AREAS "common;supervisor;controllers;track_sim;bt;vehicle_io;plot;nets;runtime;app" CACHE STRING
    "Test folders to build (a subset speeds up work on one area)")
foreach(sub ${SPEEDPILOT_TEST_AREAS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
