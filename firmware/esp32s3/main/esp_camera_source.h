// hal::Camera on esp32-camera: JPEG VGA, two frame buffers in PSRAM, grab-latest. A capture task
// on core 0 waits for frames (esp_camera_fb_get blocks) and hands them over through a wait-free
// queue, so grab() never waits. The sensor is detected: OV5640 (the paper's), OV3660 and OV2640
// each get their own quality setting.
#pragma once

#include <atomic>

#include "board_presets.h"
#include "swiftlet/exchange/spsc_queue.h"
#include "swiftlet/hal/camera.h"

namespace swiftlet::firmware {

class EspCameraSource final : public hal::Camera {
 public:
  // False (and the reason logged) when no camera answers: the drone then flies without video.
  bool open(const CameraPins& pins);
  const char* sensor_name() const { return sensor_; }
  bool grab(hal::CameraFrame& out) override;
  void release(const hal::CameraFrame& frame) override;
  // CONFIG_SWIFTLET_CAMERA_FPS: esp32-camera has no frame-rate setting; this is what the
  // board's sensor should deliver at VGA JPEG, for the drone's "fewer frames" warning.
  float expected_fps() const override;

 private:
  static void capture_task(void* self);
  SpscQueue<hal::CameraFrame, 4> ready_;  // 3 slots; fb_count is 2, so it never fills
  const char* sensor_ = "none";
  std::atomic<std::uint32_t> dropped_{0};
};

}  // namespace swiftlet::firmware
