# Tests for app/camera (sp::camera). Suites are named Camera*.
foreach(unit frame_drop_detector video_file_source device_source)
  sp_add_test(test_camera_${unit} SOURCES test_${unit}.cpp LIBS sp::camera)
endforeach()
