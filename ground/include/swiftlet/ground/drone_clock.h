// DroneClock: the drone's clock in the ground station's, estimated from the timestamps of the
// drone's signed datagrams (Header::timestamp_us, the drone's monotonic microseconds) and their
// arrival times. Each datagram gives arrival - sent = offset + its one-way delay; the smallest
// of the last kWindowS seconds is the offset plus the *minimum* delay (the datagrams that
// queued least), tracking the crystals' drift (tens of ppm) over the window. So a drone time
// mapped here -- a frame's capture time -- is late by the minimum one-way delay at most, and a
// latency measured with it is short by that much: under a millisecond on loopback, a few ms
// over Wi-Fi (docs/video.md). Only authenticated datagrams feed it: the unsigned video
// chunks could be forged to skew it.
#pragma once

#include <array>
#include <cstdint>

namespace swiftlet::ground {

class DroneClock {
 public:
  static constexpr int kWindowS = 10;

  // A drone datagram stamped `drone_us` (its 32-bit clock) arrived at `ground_us`.
  void observe(std::uint32_t drone_us, std::uint64_t ground_us);
  // Forget everything (the drone rebooted: its clock restarted).
  void reset() { *this = DroneClock{}; }

  bool valid() const { return observed_; }
  // The ground time of a drone time within ~35 min of the newest observed (the 32-bit drone
  // clock wraps every 71.6 min). Only when valid().
  std::uint64_t to_ground_us(std::uint32_t drone_us) const;
  // ground - drone, microseconds (the drone clock unwrapped from its first observed value).
  std::int64_t offset_us() const;

 private:
  struct Bucket {
    std::uint64_t second = 0;  // ground_us / 1 s
    std::int64_t min_offset = 0;
    bool used = false;
  };
  std::int64_t unwrap(std::uint32_t drone_us) const;

  std::array<Bucket, kWindowS> buckets_{};
  std::uint32_t newest_drone_us_ = 0;
  std::int64_t newest_unwrapped_ = 0;
  std::uint64_t newest_ground_us_ = 0;
  bool observed_ = false;
};

}  // namespace swiftlet::ground
