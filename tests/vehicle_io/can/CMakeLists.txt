# Tests for vehicle_io/can (sp::can): `ctest -R "^test_can_"` selects them.
foreach(unit dbc_parser dbc_corpus dbc_reference_files signal_codec checksum message_checker virtual_bus
        socketcan_bus candump_log dbc_text speedpilot_messages vehicle_can_nodes)
  sp_add_test(test_can_${unit} SOURCES test_${unit}.cpp LIBS sp::can)
endforeach()
target_link_libraries(test_can_signal_codec PRIVATE rapidcheck rapidcheck_gtest)
