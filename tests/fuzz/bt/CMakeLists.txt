# Behavior-tree XML with includes (bt/).
sp_add_fuzzer(fuzz_tree_xml SOURCES fuzz_tree_xml.cpp LIBS sp::bt)
