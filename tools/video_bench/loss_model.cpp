#include "loss_model.h"

#include <algorithm>
#include <cstdio>

#include "swiftlet/sim/random.h"

namespace swiftlet::videobench {

std::string LossModel::label() const {
  char b[96];
  if (kind == Kind::kBurst) {
    std::snprintf(b, sizeof b, "%.0f%% burst (mean %.0f)", loss * 100.0, mean_burst);
  } else {
    std::snprintf(b, sizeof b, "%.0f%%", loss * 100.0);
  }
  std::string s = b;
  if (reorder > 0.0) {
    std::snprintf(b, sizeof b, " +%.0f%% reorder", reorder * 100.0);
    s += b;
  }
  return s;
}

std::vector<std::size_t> relay_order(const LossModel& model, std::size_t packets) {
  sim::Random loss_rng(model.seed, 11), reorder_rng(model.seed, 23);
  std::vector<std::size_t> kept;
  kept.reserve(packets);
  bool bad = false;
  // Gilbert-Elliott transition probabilities for the requested mean burst and stationary loss:
  // leave bad with r = 1 / B; enter bad with q = p r / (1 - p).
  const double r = model.mean_burst > 1.0 ? 1.0 / model.mean_burst : 1.0;
  const double q = model.loss < 1.0 ? model.loss * r / (1.0 - model.loss) : 1.0;
  for (std::size_t i = 0; i < packets; ++i) {
    const double u = static_cast<double>(loss_rng.uniform());
    bool lost;
    if (model.kind == LossModel::Kind::kBurst) {
      bad = bad ? u >= r : u < q;
      lost = bad;
    } else {
      lost = u <= model.loss;
    }
    if (!lost) kept.push_back(i);
  }
  if (model.reorder > 0.0) {
    for (std::size_t i = 0; i + 1 < kept.size(); ++i) {
      if (static_cast<double>(reorder_rng.uniform()) > model.reorder) continue;
      const std::size_t to = std::min(kept.size() - 1, i + model.reorder_depth);
      std::rotate(kept.begin() + static_cast<std::ptrdiff_t>(i),
                  kept.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                  kept.begin() + static_cast<std::ptrdiff_t>(to) + 1);
      i = to;  // each packet moves at most once
    }
  }
  return kept;
}

}  // namespace swiftlet::videobench
