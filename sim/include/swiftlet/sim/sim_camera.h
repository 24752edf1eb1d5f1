// The simulated drone's camera, a hal::Camera like esp_camera on the S3: a capture thread
// renders the scene from the vehicle's latest pose (SceneRenderer), encodes it with
// libjpeg-turbo the way the OV5640 does (4:2:2, standard tables, no restart markers) at a fixed
// frame rate, and keeps the newest finished frames in a few buffers ("grab latest": when every
// buffer is taken the frame is skipped and counted, as the camera driver does).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "swiftlet/exchange/triple_buffer.h"
#include "swiftlet/hal/camera.h"
#include "swiftlet/sim/camera_scene.h"

namespace swiftlet::sim {

struct CameraPose {
  Vec3 position;
  Quaternion attitude;
};

struct SimCameraSettings {
  float fps = 25.0f;
  int quality = 50;  // libjpeg quality: 9-15 KB frames of the simulated scene at VGA
  int width = kCameraWidth, height = kCameraHeight;
  int buffers = 3;  // frame buffers (esp_camera fb_count); the sender holds up to FIFO + 1
  bool frame_counter = true;  // a small frame-count overlay (bottom left)
  CameraMount mount;
};

struct SimCameraStats {
  std::uint32_t captured = 0;
  std::uint32_t skipped = 0;                // no free buffer when a frame was due
  double render_ms = 0.0, encode_ms = 0.0;  // last frame
  std::size_t last_bytes = 0;
};

class SimCamera final : public hal::Camera {
 public:
  explicit SimCamera(SimCameraSettings settings = {});
  ~SimCamera();
  SimCamera(const SimCamera&) = delete;
  SimCamera& operator=(const SimCamera&) = delete;

  // The pose source: the control thread writes the vehicle's pose here after each tick.
  TripleBuffer<CameraPose>& pose_input() { return pose_; }
  // Starts capturing; `clock_us` stamps the frames (the flight core's clock).
  void start(std::function<std::uint32_t()> clock_us);
  void stop();

  bool grab(hal::CameraFrame& out) override;
  void release(const hal::CameraFrame& frame) override;
  float expected_fps() const override { return settings_.fps; }

  SimCameraStats stats() const;

 private:
  enum class State : std::uint8_t { kFree, kReady, kHeld };
  struct Buffer {
    std::vector<std::uint8_t> jpeg;
    std::uint32_t capture_us = 0;
    std::uint64_t sequence = 0;
    State state = State::kFree;
  };
  void capture_loop();

  SimCameraSettings settings_;
  SceneRenderer renderer_;
  TripleBuffer<CameraPose> pose_;
  std::function<std::uint32_t()> clock_us_;
  mutable std::mutex mutex_;  // buffers and stats: the camera thread and the comms thread only
  std::vector<Buffer> buffers_;
  SimCameraStats stats_;
  std::uint64_t sequence_ = 0;
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace swiftlet::sim
