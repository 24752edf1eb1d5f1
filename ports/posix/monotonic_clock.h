// The host's monotonic clock (CLOCK_MONOTONIC, which std::chrono::steady_clock also reads on
// Linux). The simulator's real-time loop, the ground station and the command line all stamp
// with it, so their times compare within one host.
#pragma once

#include <cstdint>

namespace swiftlet::ports {

std::uint64_t monotonic_ns();
inline std::uint64_t monotonic_us() { return monotonic_ns() / 1000; }

// Sleeps until monotonic_ns() reaches t (an absolute time, so no drift; EINTR is retried).
void sleep_until_ns(std::uint64_t t);

}  // namespace swiftlet::ports
