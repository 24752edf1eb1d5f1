// A chip fake's own clock (its `now_ms`, advanced by the driver's delays) as the driver's
// hal::Clock: for FakeMpu6050 and FakeIcm42688.
#pragma once

#include <cstdint>

#include "swiftlet/hal/hal.h"

namespace swiftlet::testing {

template <typename Chip>
struct FakeChipClock final : hal::Clock {
  const Chip* chip = nullptr;
  std::uint64_t now_us() const override { return chip->now_ms * 1000; }
};

}  // namespace swiftlet::testing
