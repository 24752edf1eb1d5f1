// The camera part of the HAL: complete JPEG frames in, handed back after sending. esp_camera on
// the ESP32-S3 (frame buffers in PSRAM), the simulator's renderer on the host.
#pragma once

#include <cstddef>
#include <cstdint>

namespace swiftlet::hal {

struct CameraFrame {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::uint32_t capture_us = 0;  // when the sensor finished the frame
  std::uintptr_t handle = 0;     // the port's buffer handle, returned by release()
};

class Camera {
 public:
  // Takes the next finished frame if there is one (never waits).
  virtual bool grab(CameraFrame& out) = 0;
  // Returns a frame's buffer to the camera.
  virtual void release(const CameraFrame& frame) = 0;
  // The frame rate it is set up to deliver (the drone warns when it delivers fewer); 0: unknown.
  virtual float expected_fps() const = 0;

 protected:
  ~Camera() = default;
};

}  // namespace swiftlet::hal
