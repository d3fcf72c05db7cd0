# tests/app/drive: drive + car-sim over a virtual bus, drive against a recorded car, Ctrl-C.
sp_add_test(drive_test SOURCES drive_test.cpp LIBS sp::drive)
target_compile_definitions(drive_test PRIVATE SPEEDPILOT_BIN="$<TARGET_FILE:speedpilot>")
add_dependencies(drive_test speedpilot)
if(TARGET speedpilot_nets)
  target_compile_definitions(drive_test PRIVATE SPEEDPILOT_TEST_HAS_NETS=1)
endif()
