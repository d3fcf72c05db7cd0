# The speed controller's YAML and the fuzzy rule base (.fll).
sp_add_fuzzer(fuzz_controller_config SOURCES fuzz_controller_config.cpp LIBS sp::controllers)
