# One lap of the default track over the virtual CAN bus (issue 8): `ctest -R "^test_can_lap"`.
sp_add_test(test_can_lap SOURCES test_can_lap.cpp LIBS sp::faults)
