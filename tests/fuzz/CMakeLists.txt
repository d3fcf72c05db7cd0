# libFuzzer targets, one per loader of a file a user (or a bus) hands us. Configure with clang:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DSPEEDPILOT_FUZZ=ON \
#         -DSPEEDPILOT_BUILD_NETS=OFF -DBUILD_TESTING=OFF
# and run them with scripts/fuzz.sh (bounded time per target, over tests/fuzz/corpus/<target>/).
#
# sp_add_fuzzer(NAME SOURCES file... LIBS lib...): the target's corpus is
# tests/fuzz/corpus/NAME/ (committed seeds); SPEEDPILOT_SOURCE_DIR is defined for assets.
function(sp_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS} speedpilot_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE SPEEDPILOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_property(GLOBAL APPEND PROPERTY SPEEDPILOT_FUZZERS ${name})
endfunction()

# One subfolder per area (vehicle_io/, bt/, track_sim/, ...), each adding its targets.
file(GLOB _fuzz_subdirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_d ${_fuzz_subdirs})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()

get_property(_all GLOBAL PROPERTY SPEEDPILOT_FUZZERS)
add_custom_target(fuzzers DEPENDS ${_all})
