# The ground hub's ROS 1 front-end (docs/ros.md), on Debian's roscpp and standard messages.
# Built by default: scripts/install-deps.sh installs the ROS packages, and CI tests it against a
# roscore of its own.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ROS REQUIRED IMPORTED_TARGET roscpp tf2_ros)

# roscpp's side, C++17: ROS 1's generated messages use std::allocator<void>::rebind, which C++20
# removed. It includes none of the project's headers (ros_node.h's plain structs cross over).
add_library(swiftlet_ros_node src/ros_node.cpp src/ros_conversions.cpp)
target_include_directories(swiftlet_ros_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swiftlet_ros_node PUBLIC PkgConfig::ROS)
set_target_properties(swiftlet_ros_node PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
swiftlet_host_warnings(swiftlet_ros_node)

# The hub's side, C++20: a HubListener and a pilot source.
add_library(swiftlet_ros src/joy_input.cpp src/ros_frontend.cpp)
target_include_directories(swiftlet_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swiftlet_ros PUBLIC swiftlet_ground PRIVATE swiftlet_ros_node)
swiftlet_host_warnings(swiftlet_ros)

if(SWIFTLET_BUILD_TESTS)
  find_package(GTest REQUIRED)
  # Without a master: the Joy map (C++20, the hub's side) and the message conversions (C++17).
  add_executable(ros_joy_tests tests/joy_input_test.cpp)
  target_link_libraries(ros_joy_tests PRIVATE swiftlet_ros GTest::gtest_main)
  swiftlet_host_warnings(ros_joy_tests)
  add_executable(ros_conversion_tests tests/ros_conversions_test.cpp)
  target_link_libraries(ros_conversion_tests PRIVATE swiftlet_ros_node GTest::gtest_main)
  set_target_properties(ros_conversion_tests PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  swiftlet_host_warnings(ros_conversion_tests)
  swiftlet_unit_tests(ros_joy_tests ros)
  swiftlet_unit_tests(ros_conversion_tests ros)
  # With a master of its own, `swiftlet sim` and `swiftlet gcs --ros`: a roscpp node that
  # watches and flies (tests/ros_check.cpp), then rosbag (tests/ros_e2e.sh).
  add_executable(ros_check tests/ros_check.cpp)
  find_package(JPEG REQUIRED)
  target_link_libraries(ros_check PRIVATE PkgConfig::ROS JPEG::JPEG)
  set_target_properties(ros_check PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  swiftlet_host_warnings(ros_check)
  add_test(NAME ros.end_to_end
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/ros_e2e.sh $<TARGET_FILE:swiftlet> $<TARGET_FILE:ros_check>)
  set_tests_properties(ros.end_to_end PROPERTIES TIMEOUT 300 RUN_SERIAL ON LABELS e2e)
endif()
