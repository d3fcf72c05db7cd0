# speedpilot_hud: the demo window's picture (camera + VisualBackProp, minimap, speed chart, status).
add_library(speedpilot_hud hud.cpp demo_loop.cpp)
target_link_libraries(speedpilot_hud PUBLIC sp::runtime_sim sp::runlog ${OpenCV_LIBS} PRIVATE speedpilot_warnings)
add_library(sp::hud ALIAS speedpilot_hud)
