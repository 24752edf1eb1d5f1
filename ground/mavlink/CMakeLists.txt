# The ground hub's MAVLink 2 front-end (docs/mavlink.md): a small table-driven codec, the
# vehicle's behaviour (no sockets), and its UDP endpoint on the hub's event loop.
add_library(swiftlet_mavlink STATIC
  src/codec.cpp
  src/frame.cpp
  src/mavlink_endpoint.cpp
  src/param_names.cpp
  src/vehicle.cpp
)
target_include_directories(swiftlet_mavlink PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swiftlet_mavlink PUBLIC swiftlet_ground PRIVATE swiftlet_ports_mbedtls)
swiftlet_host_warnings(swiftlet_mavlink)

if(SWIFTLET_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_executable(mavlink_tests
    tests/codec_test.cpp
    tests/frame_test.cpp
    tests/param_names_test.cpp
    tests/vehicle_test.cpp
  )
  target_link_libraries(mavlink_tests PRIVATE swiftlet_mavlink swiftlet_ports_mbedtls swiftlet_core_testing GTest::gtest_main)
  swiftlet_host_warnings(mavlink_tests)
  include(GoogleTest)
  gtest_discover_tests(mavlink_tests DISCOVERY_TIMEOUT 60)
endif()
