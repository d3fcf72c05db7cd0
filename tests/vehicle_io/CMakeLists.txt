# Tests for vehicle_io/: one subfolder per library.
add_subdirectory(can)
add_subdirectory(camera)
