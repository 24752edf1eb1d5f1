cmake_minimum_required(VERSION 3.25)
project(swiftlet VERSION 0.1.0 DESCRIPTION "Open quadcopter flight stack for the ESP32-S3" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SWIFTLET_WERROR "Treat compiler warnings as errors (CI sets this)" OFF)
option(SWIFTLET_BUILD_TESTS "Build the unit tests" ON)
option(SWIFTLET_BUILD_BENCH "Build the benchmarks (Google Benchmark)" ON)
option(SWIFTLET_CROSS "Also build the core for Xtensa and Cortex-M4F and run the QEMU self-test" ON)
option(SWIFTLET_TSAN_TEST "Build the inter-core exchange test under ThreadSanitizer" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(SwiftletWarnings)

if(SWIFTLET_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(core)
add_subdirectory(tools/swiftlet)

if(SWIFTLET_BUILD_TESTS)
  add_subdirectory(core/tests)
endif()
if(SWIFTLET_BUILD_BENCH)
  add_subdirectory(core/bench)
endif()
if(SWIFTLET_CROSS)
  include(SwiftletCross)
endif()
