// The last N latencies (a ring) and their percentiles: the video's receive-to-shown and
// camera-to-shown figures.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace swiftlet::ground {

class LatencyWindow {
 public:
  explicit LatencyWindow(std::size_t capacity) : capacity_(capacity) { values_.reserve(capacity); }

  void add(std::uint64_t us) {
    if (values_.size() < capacity_) {
      values_.push_back(us);
    } else {
      values_[next_] = us;
      next_ = (next_ + 1) % capacity_;
    }
  }
  bool empty() const { return values_.empty(); }
  // The p-quantile (0..1) of what the window holds, 0 when empty (nearest rank below).
  std::uint64_t percentile(double p) const {
    if (values_.empty()) return 0;
    std::vector<std::uint64_t> v = values_;
    const auto i =
        static_cast<std::size_t>(std::clamp(p, 0.0, 1.0) * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
    return v[i];
  }

 private:
  std::size_t capacity_;
  std::vector<std::uint64_t> values_;
  std::size_t next_ = 0;
};

}  // namespace swiftlet::ground
