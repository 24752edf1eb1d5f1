# The ground station (host): the link client now; video, HTTP/WebSocket and bridges later.
add_library(swiftlet_ground STATIC src/ground_link.cpp)
target_include_directories(swiftlet_ground PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swiftlet_ground PUBLIC swiftlet_core)
swiftlet_host_warnings(swiftlet_ground)

if(SWIFTLET_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_executable(ground_tests tests/ground_link_test.cpp)
  target_link_libraries(ground_tests PRIVATE swiftlet_ground swiftlet_core_testing GTest::gtest_main)
  swiftlet_host_warnings(ground_tests)
  include(GoogleTest)
  gtest_discover_tests(ground_tests DISCOVERY_TIMEOUT 60)
endif()
