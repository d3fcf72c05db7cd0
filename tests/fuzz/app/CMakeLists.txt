# The demo operator script, the run log and the endurance summary.
sp_add_fuzzer(fuzz_operator_script SOURCES fuzz_operator_script.cpp LIBS sp::runtime_sim)
sp_add_fuzzer(fuzz_run_log SOURCES fuzz_run_log.cpp LIBS sp::runlog)
sp_add_fuzzer(fuzz_endurance_summary SOURCES fuzz_endurance_summary.cpp LIBS sp::endurance sp::dataset)
