# The portable flight core: no OS, no heap, no exceptions, no RTTI, float maths.
# This file is also included by the cross builds (cmake/cross/CMakeLists.txt).
add_library(swiftlet_core STATIC
  src/math/angle.cpp
  src/math/arctangent.cpp
  src/math/euler.cpp
  src/math/quaternion.cpp
  src/control/attitude_controller.cpp
  src/control/betaflight_style_pid.cpp
  src/control/low_pass.cpp
  src/control/mixer.cpp
  src/drivers/axis_remap.cpp
  src/drivers/battery_monitor.cpp
  src/drivers/icm42688.cpp
  src/drivers/inertial_sample.cpp
  src/drivers/motor_protocol.cpp
  src/drivers/mpu6050.cpp
  src/drivers/register_imu.cpp
  src/estimation/estimator_bank.cpp
  src/estimation/inertial_lowpass_ahrs.cpp
  src/estimation/initial_attitude.cpp
  src/estimation/madgwick.cpp
  src/link/authenticator.cpp
  src/link/drone_link.cpp
  src/link/pairing.cpp
  src/link/framing.cpp
  src/link/messages.cpp
  src/link/sender_table.cpp
  src/flight/controller_settings.cpp
  src/flight/flight_controller.cpp
  src/flight/flight_loop.cpp
  src/flight/flight_state.cpp
  src/flight/motor_test.cpp
  src/flight/status_pattern.cpp
  src/params/parameter_blob.cpp
  src/params/parameters.cpp
  src/params/parameter_service.cpp
  src/runtime/comms_task.cpp
  src/runtime/control_task.cpp
  src/text/text_writer.cpp
  src/timing/loop_stats.cpp
  src/timing/wake_supervisor.cpp
  src/video/camera_rate.cpp
  src/video/chunker.cpp
  src/video/erasure_code.cpp
  src/video/jpeg_header.cpp
  src/video/resync_index.cpp
  src/video/scan_decoder.cpp
  src/video/video_chunk.cpp
  src/video/video_streamer.cpp
)
target_include_directories(swiftlet_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(swiftlet_core PUBLIC cxx_std_20)
# -ffp-contract=off: no fused multiply-add contraction, so float results do not depend on
# whether the target has an FMA instruction (host, Cortex-M4F and Xtensa agree bit for bit).
target_compile_options(swiftlet_core PRIVATE -fno-exceptions -fno-rtti)
target_compile_options(swiftlet_core PUBLIC -ffp-contract=off)

# Test support shared by the unit tests and the self-test (truth estimator, toy plant).
add_library(swiftlet_core_testing INTERFACE)
target_include_directories(swiftlet_core_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/testing)
target_link_libraries(swiftlet_core_testing INTERFACE swiftlet_core)
swiftlet_warnings(swiftlet_core)
