#include "swiftlet/sim/sim_camera.h"

#include <chrono>

#include "monotonic_clock.h"
#include "swiftlet/sim/realtime_drone.h"

namespace swiftlet::sim {

SimCamera::SimCamera(SimCameraSettings settings)
    : settings_(settings),
      renderer_(settings.mount),
      buffers_(static_cast<std::size_t>(std::max(1, settings.buffers))) {}

SimCamera::~SimCamera() { stop(); }

void SimCamera::start(std::function<std::uint32_t()> clock_us) {
  if (running_.exchange(true)) return;
  clock_us_ = std::move(clock_us);
  thread_ = std::thread([this] { capture_loop(); });
}

void SimCamera::stop() {
  if (!running_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
}

void SimCamera::capture_loop() {
  const auto period_ns = static_cast<std::uint64_t>(1e9 / static_cast<double>(settings_.fps));
  std::uint64_t next = ports::monotonic_ns();
  CameraPose pose{{0.0f, 0.0f, -0.1f}, {}};
  jpeg::Image image;
  jpeg::EncodeOptions encode;
  encode.quality = settings_.quality;
  while (running_.load()) {
    const std::uint64_t now = ports::monotonic_ns();
    if (now < next) {
      std::this_thread::sleep_for(std::chrono::nanoseconds(next - now));
      continue;
    }
    next = now > next + period_ns ? now + period_ns : next + period_ns;  // no catch-up bursts
    pose_.read(pose);
    const std::uint64_t t0 = ports::monotonic_ns();
    renderer_.render(pose.position, pose.attitude, image, settings_.width, settings_.height);
    // A frame counter in the corner, like an FPV camera's OSD: the picture changes even when
    // the drone sits still, so a viewer (and the browser test) can tell the stream is live.
    if (settings_.frame_counter)
      draw_counter(image, static_cast<int>(sequence_ % 10000), 8, settings_.height - 44);
    const std::uint64_t t1 = ports::monotonic_ns();
    std::vector<std::uint8_t> jpeg = jpeg::encode(image, encode);
    const std::uint64_t t2 = ports::monotonic_ns();
    const std::uint32_t stamp = clock_us_ ? clock_us_() : static_cast<std::uint32_t>(t2 / 1000);

    std::lock_guard<std::mutex> lock(mutex_);
    stats_.render_ms = static_cast<double>(t1 - t0) * 1e-6;
    stats_.encode_ms = static_cast<double>(t2 - t1) * 1e-6;
    // Grab-latest: a free buffer, else the oldest frame still waiting to be grabbed.
    Buffer* target = nullptr;
    for (Buffer& b : buffers_) {
      if (b.state == State::kFree) {
        target = &b;
        break;
      }
    }
    if (!target) {
      for (Buffer& b : buffers_) {
        if (b.state == State::kReady && (!target || b.sequence < target->sequence)) target = &b;
      }
    }
    if (!target) {
      ++stats_.skipped;  // every buffer is held by the sender
      continue;
    }
    target->jpeg = std::move(jpeg);
    target->capture_us = stamp;
    target->sequence = ++sequence_;
    target->state = State::kReady;
    ++stats_.captured;
    stats_.last_bytes = target->jpeg.size();
  }
}

bool SimCamera::grab(hal::CameraFrame& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  Buffer* best = nullptr;
  for (Buffer& b : buffers_) {
    if (b.state == State::kReady && (!best || b.sequence < best->sequence)) best = &b;
  }
  if (!best) return false;
  best->state = State::kHeld;
  out.data = best->jpeg.data();
  out.size = best->jpeg.size();
  out.capture_us = best->capture_us;
  out.handle = static_cast<std::uintptr_t>(best - buffers_.data());
  return true;
}

void SimCamera::release(const hal::CameraFrame& frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (frame.handle < buffers_.size()) buffers_[frame.handle].state = State::kFree;
}

SimCameraStats SimCamera::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace swiftlet::sim
