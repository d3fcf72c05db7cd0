# tests/app/endurance: laps are episodes, so shards merge into exactly the unsharded summary;
# the summary JSON round-trips; bad summaries and shards are refused; an episodic run log replays.
sp_add_test(endurance_tests SOURCES endurance_test.cpp LIBS sp::endurance sp::runlog sp::dataset)
