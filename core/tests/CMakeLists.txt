find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

add_executable(core_tests
  attitude_controller_test.cpp
  camera_rate_test.cpp
  drone_link_test.cpp
  estimation_test.cpp
  madgwick_step_test.cpp
  betaflight_style_pid_test.cpp
  feedforward_brake_test.cpp
  fixed_point_test.cpp
  firmware_support_test.cpp
  flight_controller_test.cpp
  icm42688_test.cpp
  flight_loop_test.cpp
  flight_state_test.cpp
  loop_stats_test.cpp
  math_test.cpp
  mixer_test.cpp
  motor_protocol_test.cpp
  mpu6050_test.cpp
  parameter_blob_test.cpp
  parameters_test.cpp
  parameter_service_test.cpp
  pid_test.cpp
  protocol_test.cpp
  rate_scheduler_test.cpp
  reciprocal_test.cpp
  runtime_test.cpp
  selective_derivative_test.cpp
  triple_buffer_test.cpp
)
target_link_libraries(core_tests PRIVATE swiftlet_core swiftlet_core_testing GTest::gtest_main
                                         Threads::Threads)
swiftlet_warnings(core_tests)
# GoogleTest's header, parsed once for the 29 files rather than in each: measured 2.8 -> 2.2 s
# per file.
target_precompile_headers(core_tests PRIVATE <gtest/gtest.h>)
swiftlet_unit_tests(core_tests core)

# The wait-free exchange under ThreadSanitizer: header-only, so it builds alone with -fsanitize.
if(SWIFTLET_TSAN_TEST)
add_executable(core_tsan_tests triple_buffer_test.cpp)
target_link_libraries(core_tsan_tests PRIVATE GTest::gtest_main Threads::Threads)
target_include_directories(core_tsan_tests PRIVATE ${CMAKE_SOURCE_DIR}/core/include)
target_compile_options(core_tsan_tests PRIVATE -fsanitize=thread -O1 -g)
target_link_options(core_tsan_tests PRIVATE -fsanitize=thread)
add_test(NAME tsan.triple_buffer COMMAND core_tsan_tests)
set_tests_properties(tsan.triple_buffer PROPERTIES ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1" LABELS tsan)
endif()

# The self-test built for the host, to compare its output hashes with the Cortex-M4F run.
add_executable(core_selftest_host ${CMAKE_SOURCE_DIR}/core/selftest/selftest.cpp
                                  ${CMAKE_SOURCE_DIR}/core/selftest/selftest_main.cpp)
target_link_libraries(core_selftest_host PRIVATE swiftlet_core swiftlet_core_testing)
target_compile_options(core_selftest_host PRIVATE -fno-exceptions -fno-rtti)
swiftlet_warnings(core_selftest_host)
add_test(NAME core.selftest_host COMMAND core_selftest_host)
set_tests_properties(core.selftest_host PROPERTIES LABELS core)
swiftlet_unit_test_dependencies(core core_selftest_host)
