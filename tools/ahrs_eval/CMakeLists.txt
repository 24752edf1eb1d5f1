# Estimator scoring on BROAD recordings (host only): CSV reader, BROAD error metrics, runner.
add_library(swiftlet_ahrs_eval STATIC broad_trial.cpp orientation_error.cpp)
target_include_directories(swiftlet_ahrs_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swiftlet_ahrs_eval PUBLIC swiftlet_core)
swiftlet_warnings(swiftlet_ahrs_eval)

if(SWIFTLET_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_executable(ahrs_eval_tests tests/broad_trial_test.cpp tests/broad_score_test.cpp)
  target_link_libraries(ahrs_eval_tests PRIVATE swiftlet_ahrs_eval swiftlet_core_testing GTest::gtest_main)
  # The shared data sits beside the checkout; tests skip with a message when it is absent.
  target_compile_definitions(ahrs_eval_tests PRIVATE
    SWIFTLET_BROAD_DIR="${CMAKE_SOURCE_DIR}/../shared/data/broad")
  swiftlet_warnings(ahrs_eval_tests)
  swiftlet_unit_tests(ahrs_eval_tests tools)
endif()
