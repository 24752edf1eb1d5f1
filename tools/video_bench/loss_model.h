// The benchmark's lossy relay, decided per packet index from a seed so that two streams with
// the same packet count see exactly the same losses (the way the seed anchors' relay works).
//   random  i.i.d. loss with probability p
//   burst   Gilbert-Elliott: a good and a bad state, all packets lost in the bad state, mean
//           burst length B, stationary loss p (E. N. Gilbert, Bell Syst. Tech. J. 39, 1960)
//   reorder with probability r a packet is held back behind the next `depth` packets
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace swiftlet::videobench {

struct LossModel {
  enum class Kind { kRandom, kBurst } kind = Kind::kRandom;
  double loss = 0.0;        // stationary loss probability
  double mean_burst = 4.0;  // packets, for kBurst
  double reorder = 0.0;     // probability a packet is delayed
  std::size_t reorder_depth = 3;
  std::uint64_t seed = 1;
  std::string label() const;
};

// The relay's decision for a stream of `packets` packets: the delivery order (indices of the
// surviving packets, in the order they arrive).
std::vector<std::size_t> relay_order(const LossModel& model, std::size_t packets);

}  // namespace swiftlet::videobench
