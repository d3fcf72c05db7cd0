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
  virtual_bus.cpp
  log_replay_bus.cpp)

add_library(speedpilot_can ${SP_CAN_SOURCES} socketcan_bus.cpp)
add_library(sp::can ALIAS speedpilot_can)
target_link_libraries(speedpilot_can PUBLIC sp::common PRIVATE ${SOCKETCAN_LIB} speedpilot_warnings)
