#include "swiftlet/timing/wake_supervisor.h"

namespace swiftlet {

void WakeSupervisor::start(WakeSource wanted, float rate_hz) {
  source_ = wanted;
  period_us_ = rate_hz > 0.0f ? static_cast<std::uint64_t>(1.0e6f / rate_hz + 0.5f) : 2500;
  consecutive_ = 0;
  misses_ = 0;
  fell_back_ = false;
}

bool WakeSupervisor::on_wait(bool woken) {
  if (woken) {
    consecutive_ = 0;
    return false;
  }
  ++misses_;
  if (source_ != WakeSource::kDataReady || ++consecutive_ < kMissesToFallBack) return false;
  source_ = WakeSource::kTimer;
  fell_back_ = true;
  return true;
}

}  // namespace swiftlet
