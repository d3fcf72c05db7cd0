# Tests of bt, one file per concept like BT.CPP's tests/; suites are named Bt* (ctest -R Bt).
sp_add_test(bt_tests
  SOURCES
    gtest_sequence.cpp
    gtest_fallback.cpp
    gtest_reactive.cpp
    gtest_parallel.cpp
    gtest_if_then_else.cpp
    gtest_decorators.cpp
    gtest_ports.cpp
    gtest_subtree.cpp
    gtest_factory_errors.cpp
    gtest_tree_nodes_model.cpp
    gtest_introspection.cpp
    gtest_properties.cpp
    gtest_script.cpp
    gtest_builtins_v4.cpp
    gtest_loading.cpp
    gtest_xml_writer.cpp
    gtest_corpus.cpp
  LIBS sp::bt rapidcheck rapidcheck_gtest)
