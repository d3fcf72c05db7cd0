# Benchmarks: each subfolder is one area; run them as documented in bench/README.md.
file(GLOB _bench_subdirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_d ${_bench_subdirs})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()
