# Tests for app/faults (sp::faults): `ctest -R "^test_faults_"` selects them.
sp_add_test(test_faults_fault_matrix SOURCES test_fault_matrix.cpp LIBS sp::faults)
