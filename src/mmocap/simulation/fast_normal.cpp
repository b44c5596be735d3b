#include "mmocap/simulation/fast_normal.hpp"

#include <array>
#include <cmath>

namespace mmocap::sim {

namespace {

constexpr int kLayers = 128;
constexpr double kR = 3.442619855899;  // start of the tail
constexpr double kV = 9.91256303526217e-3;  // area of each layer

struct Tables {
  std::array<double, kLayers + 1> x{};  // layer edges, x[0] = V / f(R) (the base strip's pseudo-width)
  std::array<double, kLayers + 1> f{};  // exp(-x^2 / 2) at the edges
  Tables() {
    x[0] = kV / std::exp(-0.5 * kR * kR);
    x[1] = kR;
    for (int i = 2; i < kLayers; ++i) {
      x[i] = std::sqrt(-2.0 * std::log(kV / x[i - 1] + std::exp(-0.5 * x[i - 1] * x[i - 1])));
    }
    x[kLayers] = 0.0;
    for (int i = 0; i <= kLayers; ++i) f[i] = std::exp(-0.5 * x[i] * x[i]);
  }
};

const Tables& tables() {
  static const Tables t;  // immutable once built
  return t;
}

double uniform01(NoiseEngine& rng) { return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0); }

}  // namespace

FastNormal::FastNormal() : x_(tables().x.data()), f_(tables().f.data()) {}

double FastNormal::slow(NoiseEngine& rng, unsigned i, double x, bool negative) const {
  for (;;) {
    if (i == 0) {
      // The tail beyond R (Marsaglia's method).
      double xt = 0.0, y = 0.0;
      do {
        xt = -std::log(1.0 - uniform01(rng)) / kR;
        y = -std::log(1.0 - uniform01(rng));
      } while (2.0 * y < xt * xt);
      return negative ? -(kR + xt) : kR + xt;
    }
    // The wedge between the rectangle and the curve.
    if (f_[i + 1] + uniform01(rng) * (f_[i] - f_[i + 1]) < std::exp(-0.5 * x * x)) return negative ? -x : x;
    // Rejected: a new draw, as operator() makes it.
    const std::uint64_t bits = rng();
    i = static_cast<unsigned>(bits & 0x7F);
    negative = (bits & 0x80) != 0;
    x = static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0) * x_[i];
    if (x < x_[i + 1]) return negative ? -x : x;
  }
}

}  // namespace mmocap::sim
