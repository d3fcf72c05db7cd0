# speedpilot_can (sp::can): DBC parser and codec, counters/checksums, CAN buses, candump logs.
find_library(SOCKETCAN_LIB NAMES socketcan REQUIRED)

set(SP_CAN_SOURCES
  can_frame.cpp
  candump_log.cpp
  checksum.cpp
  dbc_lexer.cpp
  dbc_load.cpp
  dbc_parser.cpp
  dbc_text.cpp
  dbc_validate.cpp
  message_checker.cpp
  signal_codec.cpp
  signal_layout.cpp
  speedpilot_messages.cpp
  vehicle_can_nodes.cpp
  virtual_bus.cpp)

add_library(speedpilot_can ${SP_CAN_SOURCES} socketcan_bus.cpp)
add_library(sp::can ALIAS speedpilot_can)
target_link_libraries(speedpilot_can PUBLIC sp::common PRIVATE ${SOCKETCAN_LIB} speedpilot_warnings)

# libFuzzer targets (sources in tests/fuzz/). They compile the library sources themselves with
# -fsanitize=fuzzer,address so the whole parser and codec is coverage-instrumented.
if(SPEEDPILOT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SPEEDPILOT_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  list(TRANSFORM SP_CAN_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  foreach(target fuzz_dbc_parser fuzz_frame_decoder)
    add_executable(${target} ${PROJECT_SOURCE_DIR}/tests/fuzz/${target}.cpp ${SP_CAN_SOURCES})
    target_link_libraries(${target} PRIVATE sp::common speedpilot_warnings)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_compile_definitions(${target} PRIVATE SPEEDPILOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
