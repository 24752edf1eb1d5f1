// The ground station's clock: monotonic microseconds (std::chrono::steady_clock), for the link,
// the pilot gate's freshness rules and the video receiver alike.
#pragma once

#include <chrono>
#include <cstdint>

namespace swiftlet::ground {

inline std::uint64_t steady_now_us() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                        std::chrono::steady_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace swiftlet::ground
