// Frames waiting to be sent. When the sender falls behind, the oldest waiting frame is dropped
// (and counted): the newest picture is the one worth the airtime.
#pragma once

#include <cstddef>
#include <cstdint>

#include "swiftlet/hal/camera.h"

namespace swiftlet::video {

template <std::size_t Capacity>
class FrameFifo {
  static_assert(Capacity >= 1);

 public:
  // Queues `frame`. When full, the oldest waiting frame is moved to `evicted` (the caller gives
  // it back to the camera) and true is returned.
  bool push(const hal::CameraFrame& frame, hal::CameraFrame& evicted) {
    bool dropped = false;
    if (count_ == Capacity) {
      evicted = frames_[head_];
      head_ = (head_ + 1) % Capacity;
      --count_;
      ++dropped_;
      dropped = true;
    }
    frames_[(head_ + count_) % Capacity] = frame;
    ++count_;
    return dropped;
  }
  bool pop(hal::CameraFrame& out) {
    if (count_ == 0) return false;
    out = frames_[head_];
    head_ = (head_ + 1) % Capacity;
    --count_;
    return true;
  }
  std::size_t size() const { return count_; }
  std::uint32_t dropped() const { return dropped_; }

 private:
  hal::CameraFrame frames_[Capacity];
  std::size_t head_ = 0, count_ = 0;
  std::uint32_t dropped_ = 0;
};

}  // namespace swiftlet::video
