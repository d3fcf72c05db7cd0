# app/: behavior tree, wiring, I/O back-ends and the speedpilot executable.
# Each subfolder with a CMakeLists.txt is one library target (bt, can, camera, report, ...).
file(GLOB _app_subdirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_d ${_app_subdirs})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()
