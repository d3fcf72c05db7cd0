# tests/app/cli: the front end runs the file tools itself and hands the stack's commands to
# speedpilot-core; the two executables agree on the command list.
sp_add_test(cli_test SOURCES cli_test.cpp LIBS CLI11::CLI11)
target_include_directories(cli_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_test PRIVATE SPEEDPILOT_BIN="$<TARGET_FILE:speedpilot>"
                                            SPEEDPILOT_CORE_BIN="$<TARGET_FILE:speedpilot-core>")
add_dependencies(cli_test speedpilot speedpilot-core)
