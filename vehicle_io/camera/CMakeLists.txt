# speedpilot_camera (sp::camera, namespace sp::io): camera frame sources behind FrameSource.
add_library(speedpilot_camera frame_drop_detector.cpp video_file_source.cpp device_source.cpp frame_pipe.cpp)
add_library(sp::camera ALIAS speedpilot_camera)
target_link_libraries(speedpilot_camera PUBLIC sp::common ${OpenCV_LIBS} PRIVATE speedpilot_warnings)
target_include_directories(speedpilot_camera SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
