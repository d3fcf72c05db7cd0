# tests/app/stack: the closed-loop driving stack (oracle policies), its tree and its operator.
sp_add_test(stack_closed_loop_test SOURCES closed_loop_test.cpp LIBS sp::stack)
