# tests/app/runlog: run logs round-trip exactly; replay matches a closed-loop run and catches a change.
sp_add_test(runlog_replay_test SOURCES replay_test.cpp LIBS sp::runlog sp::runtime_sim)
