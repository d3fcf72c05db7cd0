# tests/app/hud: the headless demo loop (video frames, screenshot, script quit).
sp_add_test(hud_demo_loop_test SOURCES demo_loop_test.cpp LIBS sp::hud)
