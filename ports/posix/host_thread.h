// The calling thread's CPU and priority on the host: the simulated drone runs its control
// thread on one CPU and its comms on another, as the S3 pins its tasks to cores 1 and 0.
// Both are best effort: false where the host does not allow it.
#pragma once

#include <cstddef>

namespace swiftlet::ports {

bool pin_to_cpu(std::size_t cpu);

// SCHED_FIFO at `priority` (needs root or CAP_SYS_NICE): without it the kernel's wake-up
// latency, not the flight code, dominates a real-time loop's jitter.
bool make_realtime(int priority);

}  // namespace swiftlet::ports
