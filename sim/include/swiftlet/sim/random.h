// Random numbers for the simulator: PCG32 (M. E. O'Neill, "PCG: A Family of Simple Fast
// Space-Efficient Statistically Good Algorithms for Random Number Generation", 2014; XSH-RR
// output, multiplier 6364136223846793005) and Box-Muller normals.
//
// Written here rather than taken from <random> because std::normal_distribution is
// implementation-defined (the same seed gives different noise with another standard library)
// and costs several times more per sample; the simulator promises the same trajectory for the
// same seed, and its speed goal needs cheap noise.
#pragma once

#include <cmath>
#include <cstdint>

namespace swiftlet::sim {

class Random {
 public:
  explicit Random(std::uint64_t seed = 1, std::uint64_t stream = 54) {
    inc_ = (stream << 1u) | 1u;
    next_u32();
    state_ += seed;
    next_u32();
  }

  std::uint32_t next_u32() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }

  // Uniform in (0, 1]: never 0, so log() below is finite.
  float uniform() { return (static_cast<float>(next_u32() >> 8) + 1.0f) * (1.0f / 16777216.0f); }

  // Standard normal. Box-Muller yields two values per pair of uniforms; the second is kept.
  float normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const float r = std::sqrt(-2.0f * std::log(uniform()));
    const float a = 6.28318530718f * uniform();
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

 private:
  std::uint64_t state_ = 0;
  std::uint64_t inc_ = 0;
  float spare_ = 0.0f;
  bool has_spare_ = false;
};

}  // namespace swiftlet::sim
