// Whole-run loop jitter for `swiftlet sim`: 1 us bins up to kBins - 1 us, one overflow bin and
// the exact maximum, so an hour at 400 Hz costs the same 16 KB as a second (a vector of every
// sample grew by ~5.6 MB an hour). Percentiles by nearest rank, like nearest_rank() on the
// samples, exact below the overflow bin. (The flight core's LoopStats keeps the same kind of
// histogram per one-second window, for the telemetry.)
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

namespace swiftlet::sim {

class JitterHistogram {
 public:
  static constexpr std::uint32_t kBins = 4096;

  void add(std::uint32_t us) {
    ++bins_[us < kBins ? us : kBins - 1];
    ++count_;
    if (us > max_) max_ = us;
  }
  std::uint64_t count() const { return count_; }
  std::uint32_t max() const { return max_; }
  // The smallest value with at least p of the samples at or below it (p in [0, 1]); 0 when
  // empty. In the overflow bin: the maximum.
  std::uint32_t percentile(double p) const {
    if (count_ == 0) return 0;
    double rank = std::ceil(p * static_cast<double>(count_));
    if (rank < 1.0) rank = 1.0;
    std::uint64_t seen = 0;
    for (std::uint32_t i = 0; i < kBins - 1; ++i) {
      seen += bins_[i];
      if (static_cast<double>(seen) >= rank) return i;
    }
    return max_;
  }

 private:
  std::array<std::uint64_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  std::uint32_t max_ = 0;
};

}  // namespace swiftlet::sim
