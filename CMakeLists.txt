cmake_minimum_required(VERSION 3.25)
project(speedpilot VERSION 0.1.0 LANGUAGES CXX)

# ---- toolchain ---------------------------------------------------------------
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(SPEEDPILOT_WERROR   "Treat warnings as errors (on in CI)" OFF)
option(SPEEDPILOT_COVERAGE "Instrument for gcov/gcovr line coverage" OFF)
option(SPEEDPILOT_SANITIZE "Build with address + undefined sanitizers" OFF)
option(SPEEDPILOT_BUILD_NETS "Build the LibTorch networks (needs libtorch-dev)" ON)
option(SPEEDPILOT_FUZZ     "Build libFuzzer targets (needs clang)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

# Warnings for our own targets only (third-party headers are SYSTEM includes).
add_library(speedpilot_warnings INTERFACE)
target_compile_options(speedpilot_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
                       $<$<BOOL:${SPEEDPILOT_WERROR}>:-Werror>)
if(SPEEDPILOT_COVERAGE)
  target_compile_options(speedpilot_warnings INTERFACE --coverage -O0 -g)
  target_link_options(speedpilot_warnings INTERFACE --coverage)
endif()
if(SPEEDPILOT_SANITIZE)
  target_compile_options(speedpilot_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(speedpilot_warnings INTERFACE -fsanitize=address,undefined)
endif()
# Fuzz build: every project target is coverage-instrumented for libFuzzer (fuzzer-no-link) and
# runs under ASan + UBSan; the fuzz executables in tests/fuzz/ add the libFuzzer driver.
if(SPEEDPILOT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SPEEDPILOT_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(speedpilot_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  target_link_options(speedpilot_warnings INTERFACE -fsanitize=address,undefined)
endif()

# ---- dependencies (Debian 12 packages, see scripts/install-deps.sh) ----------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio highgui)
find_package(yaml-cpp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
find_library(FUZZYLITE_LIB NAMES fuzzylite REQUIRED)
find_path(FUZZYLITE_INCLUDE fl/Headers.h REQUIRED)

# ---- project ------------------------------------------------------------------
# Shared vocabulary (units, clock, vehicle state); header-only, depends on nothing.
add_library(speedpilot_common INTERFACE)
target_include_directories(speedpilot_common INTERFACE ${PROJECT_SOURCE_DIR})
add_library(sp::common ALIAS speedpilot_common)

add_subdirectory(supervisor)
add_subdirectory(controllers)
add_subdirectory(track_sim)
add_subdirectory(bt)
add_subdirectory(vehicle_io)
add_subdirectory(plot)
# nets/ always: its torch-free part (sp::dataset, sp::model_card) builds without LibTorch.
add_subdirectory(nets)
add_subdirectory(runtime)
add_subdirectory(app)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(SPEEDPILOT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(bench)
