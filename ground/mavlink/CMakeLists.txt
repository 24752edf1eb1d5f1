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
  swiftlet_unit_tests(mavlink_tests mavlink)
endif()

if(SWIFTLET_BUILD_TESTS)
  # Golden frames both ways with node-mavlink (npm, ground/mavlink/peer: scripts/install-deps.sh).
  add_executable(mavlink_golden_tool tests/golden_tool.cpp)
  find_package(nlohmann_json 3 REQUIRED)
  target_link_libraries(mavlink_golden_tool PRIVATE swiftlet_mavlink swiftlet_ports_mbedtls nlohmann_json::nlohmann_json)
  swiftlet_host_warnings(mavlink_golden_tool)
  add_test(NAME mavlink.golden COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/peer/golden.mjs $<TARGET_FILE:mavlink_golden_tool>
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/peer)
  set_tests_properties(mavlink.golden PROPERTIES TIMEOUT 60 LABELS mavlink)
  swiftlet_unit_test_dependencies(mavlink mavlink_golden_tool)
endif()

if(SWIFTLET_BUILD_TESTS)
  add_test(NAME mavlink.end_to_end
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/mavlink_e2e.sh $<TARGET_FILE:swiftlet> ${CMAKE_CURRENT_SOURCE_DIR}/peer)
  set_tests_properties(mavlink.end_to_end PROPERTIES TIMEOUT 300 RUN_SERIAL ON LABELS e2e)
endif()
