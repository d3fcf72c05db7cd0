# tests/app/stack: the closed-loop driving stack (oracle policies), its tree, operator and demo loop.
sp_add_test(stack_closed_loop_test SOURCES closed_loop_test.cpp LIBS sp::stack)
sp_add_test(stack_demo_tree_test SOURCES demo_tree_test.cpp LIBS sp::stack)
sp_add_test(stack_operator_test SOURCES operator_test.cpp LIBS sp::stack)
sp_add_test(stack_demo_loop_test SOURCES demo_loop_test.cpp LIBS sp::hud)
sp_add_test(stack_shipped_models_test SOURCES shipped_models_test.cpp LIBS sp::stack)
