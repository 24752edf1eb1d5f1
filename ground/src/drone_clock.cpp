#include "swiftlet/ground/drone_clock.h"

namespace swiftlet::ground {

std::int64_t DroneClock::unwrap(std::uint32_t drone_us) const {
  // The signed 32-bit difference from the newest: right across a wrap, either side of it.
  return newest_unwrapped_ + static_cast<std::int32_t>(drone_us - newest_drone_us_);
}

void DroneClock::observe(std::uint32_t drone_us, std::uint64_t ground_us) {
  const std::int64_t unwrapped = observed_ ? unwrap(drone_us) : drone_us;
  if (!observed_ || unwrapped > newest_unwrapped_) {  // a late, reordered datagram moves nothing
    newest_drone_us_ = drone_us;
    newest_unwrapped_ = unwrapped;
  }
  observed_ = true;
  newest_ground_us_ = ground_us > newest_ground_us_ ? ground_us : newest_ground_us_;
  const std::int64_t offset = static_cast<std::int64_t>(ground_us) - unwrapped;
  const std::uint64_t second = ground_us / 1'000'000;
  Bucket& b = buckets_[second % kWindowS];
  if (!b.used || b.second != second) {
    b = {second, offset, true};
  } else if (offset < b.min_offset) {
    b.min_offset = offset;
  }
}

std::int64_t DroneClock::offset_us() const {
  const std::uint64_t now_s = newest_ground_us_ / 1'000'000;
  bool any = false;
  std::int64_t best = 0;
  for (const Bucket& b : buckets_) {
    if (!b.used || b.second + kWindowS <= now_s) continue;  // older than the window
    if (!any || b.min_offset < best) best = b.min_offset;
    any = true;
  }
  return best;
}

std::uint64_t DroneClock::to_ground_us(std::uint32_t drone_us) const {
  const std::int64_t t = unwrap(drone_us) + offset_us();
  return t < 0 ? 0 : static_cast<std::uint64_t>(t);
}

}  // namespace swiftlet::ground
