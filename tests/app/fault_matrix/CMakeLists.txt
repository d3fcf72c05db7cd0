# Tests for app/faults (sp::faults): `ctest -R "^test_faults_"` selects them.
foreach(unit expert_perception faulty_bus fault_matrix)
  sp_add_test(test_faults_${unit} SOURCES test_${unit}.cpp LIBS sp::faults)
endforeach()
