# Tests for vehicle_io/camera (sp::camera): `ctest -R "^test_camera_"` selects them.
foreach(unit frame_drop_detector video_file_source device_source)
  sp_add_test(test_camera_${unit} SOURCES test_${unit}.cpp LIBS sp::camera)
endforeach()
