# DBC text and CAN frames (vehicle_io/can).
sp_add_fuzzer(fuzz_dbc_parser SOURCES fuzz_dbc_parser.cpp LIBS sp::can)
sp_add_fuzzer(fuzz_frame_decoder SOURCES fuzz_frame_decoder.cpp LIBS sp::can)
sp_add_fuzzer(fuzz_candump_log SOURCES fuzz_candump_log.cpp LIBS sp::can)
