# The demo operator script and the run log.
sp_add_fuzzer(fuzz_operator_script SOURCES fuzz_operator_script.cpp LIBS sp::runtime_sim)
sp_add_fuzzer(fuzz_run_log SOURCES fuzz_run_log.cpp LIBS sp::runlog)
