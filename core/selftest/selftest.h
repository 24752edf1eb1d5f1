// The core's self-test: a freestanding program (no test framework) that exercises the PID,
// mixer, state machine and a closed loop, for the Cortex-M4F under QEMU and for the host, and
// prints hashes of the control outputs so the two can be compared bit for bit.
#pragma once

#include <cstdint>

namespace swiftlet::selftest {

struct Result {
  int checks = 0;
  int failures = 0;
  std::uint32_t control_hash = 0;         // PID (float and fixed) + mixer outputs
  std::uint32_t closed_loop_hash = 0;     // FlightController closed loop, truth estimator
  std::uint32_t estimator_loop_hash = 0;  // the same flown on the FlightController's estimator
};

Result run();

}  // namespace swiftlet::selftest
