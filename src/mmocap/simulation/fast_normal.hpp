#pragma once
// Standard normal numbers by Marsaglia and Tsang's ziggurat (J. Stat. Softw. 5(8), 2000), 128 layers, driven by
// a NoiseEngine. About five times faster than std::normal_distribution, which matters because every sample of a
// recording draws 126 of them (noise and bias walk on 21 channels). Deterministic for a given engine state on
// every platform (unlike std::normal_distribution, whose algorithm is implementation-defined).

#include <cstdint>

namespace mmocap::sim {

// The engine of the per-sample noise streams: SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom
// number generators", OOPSLA 2014), the same mix that stream_seed() uses: a 64-bit state advanced by the golden
// ratio's increment and scrambled. Period 2^64, passes BigCrush; one add, two multiplies and three shifts a
// number, where std::mt19937_64 (2.5 KiB of state, a twist every 312 numbers) was a quarter of the noise cost.
// A UniformRandomBitGenerator.
class NoiseEngine {
 public:
  using result_type = std::uint64_t;
  explicit NoiseEngine(std::uint64_t seed) : state_(seed) {}
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

class FastNormal {
 public:
  FastNormal();
  // The common case (a point inside a layer's rectangle, 98.8 % of draws) inline; the rest out of line.
  double operator()(NoiseEngine& rng) const {
    const std::uint64_t bits = rng();
    const auto i = static_cast<unsigned>(bits & 0x7F);  // layer
    const double x = static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0) * x_[i];
    if (x < x_[i + 1]) return (bits & 0x80) != 0 ? -x : x;  // bit 7: the sign
    return slow(rng, i, x, (bits & 0x80) != 0);
  }

 private:
  double slow(NoiseEngine& rng, unsigned layer, double x, bool negative) const;
  const double* x_;  // layer edges (immutable tables shared by every FastNormal)
  const double* f_;  // exp(-x^2 / 2) at the edges
};

}  // namespace mmocap::sim
