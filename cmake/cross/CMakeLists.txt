# Builds the flight core for one embedded target (toolchain file given by the caller), checks it
# never allocates, reports its size and, where the target can link, builds the self-test.
cmake_minimum_required(VERSION 3.25)
project(swiftlet_cross LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE MinSizeRel)  # -Os: the size the firmware would ship
endif()

set(SWIFTLET_ROOT ${CMAKE_CURRENT_LIST_DIR}/../..)
list(APPEND CMAKE_MODULE_PATH ${SWIFTLET_ROOT}/cmake)
include(SwiftletWarnings)
add_subdirectory(${SWIFTLET_ROOT}/core core)

find_program(SWIFTLET_SIZE NAMES ${SWIFTLET_CROSS_PREFIX}size REQUIRED)
find_program(SWIFTLET_NM NAMES ${SWIFTLET_CROSS_PREFIX}nm REQUIRED)
set(_check ${SWIFTLET_ROOT}/cmake/cross/check-no-heap.sh)

# Runs on every build (cheap): the heap check gates the build, the size goes to core-size.txt.
add_custom_target(core_checks ALL
  COMMAND sh ${_check} ${SWIFTLET_NM} $<TARGET_FILE:swiftlet_core>
  COMMAND ${SWIFTLET_SIZE} -t $<TARGET_FILE:swiftlet_core> > ${CMAKE_BINARY_DIR}/core-size.txt
  COMMAND tail -n 1 ${CMAKE_BINARY_DIR}/core-size.txt
  COMMENT "core for ${CMAKE_SYSTEM_PROCESSOR}: no heap; size (text data bss dec):"
  VERBATIM)
add_dependencies(core_checks swiftlet_core)

if(SWIFTLET_CROSS_CAN_LINK)
  add_executable(core_selftest ${SWIFTLET_ROOT}/core/selftest/selftest.cpp
                               ${SWIFTLET_ROOT}/core/selftest/selftest_main.cpp)
  target_link_libraries(core_selftest PRIVATE swiftlet_core)
  target_include_directories(core_selftest PRIVATE ${SWIFTLET_ROOT}/core/testing)
  set_target_properties(core_selftest PROPERTIES SUFFIX .elf)
  swiftlet_warnings(core_selftest)
  add_custom_command(TARGET core_selftest POST_BUILD
    COMMAND sh ${_check} ${SWIFTLET_NM} $<TARGET_FILE:core_selftest>
    COMMAND ${SWIFTLET_SIZE} $<TARGET_FILE:core_selftest>
    VERBATIM)
endif()
