# Estimator scoring on BROAD recordings (host only): CSV reader, BROAD error metrics, runner.
add_library(swiftlet_ahrs_eval STATIC broad_trial.cpp orientation_error.cpp)
target_include_directories(swiftlet_ahrs_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swiftlet_ahrs_eval PUBLIC swiftlet_core)
swiftlet_warnings(swiftlet_ahrs_eval)
