// UsHistogram<Bins, WidthUs>: microsecond values in Bins bins of WidthUs each (the last one is
// the overflow bin, bounded by the exact maximum), read as nearest-rank percentiles without
// sorting or heap. The loop statistics keep one for the period jitter and one for the IMU
// sample's age.
#pragma once

#include <cstddef>
#include <cstdint>

namespace swiftlet {

template <std::size_t Bins, std::uint32_t WidthUs = 1>
class UsHistogram {
  static_assert(Bins >= 2 && WidthUs >= 1);

 public:
  void add(std::uint32_t us) {
    if (count_ == 0 || us < min_) min_ = us;
    if (us > max_) max_ = us;
    const std::uint32_t bin = us / WidthUs;
    ++bins_[bin < Bins - 1 ? bin : Bins - 1];
    ++count_;
  }
  void clear() {
    for (std::uint16_t& b : bins_) b = 0;
    count_ = 0;
    min_ = max_ = 0;
  }
  // The smallest bin upper bound with at least `percent` % of the values at or below it (the
  // maximum when that falls in the overflow bin); 0 when empty.
  std::uint32_t percentile(std::uint32_t percent) const {
    if (count_ == 0) return 0;
    const std::uint32_t rank = (count_ * percent + 99) / 100;
    std::uint32_t seen = 0;
    for (std::size_t bin = 0; bin < Bins - 1; ++bin) {
      seen += bins_[bin];
      if (seen >= rank) {
        const std::uint32_t bound = static_cast<std::uint32_t>(bin) * WidthUs + (WidthUs - 1);
        return bound < max_ ? bound : max_;
      }
    }
    return max_;
  }
  std::uint32_t count() const { return count_; }
  std::uint32_t min() const { return min_; }
  std::uint32_t max() const { return max_; }

 private:
  std::uint16_t bins_[Bins] = {};  // the owner closes a window before 65535 values
  std::uint32_t count_ = 0;
  std::uint32_t min_ = 0, max_ = 0;
};

}  // namespace swiftlet
