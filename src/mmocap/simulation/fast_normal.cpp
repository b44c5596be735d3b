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

double FastNormal::operator()(NoiseEngine& rng) const {
  const Tables& T = tables();
  for (;;) {
    const std::uint64_t bits = rng();
    const int i = static_cast<int>(bits & 0x7F);                 // layer
    const bool negative = (bits & 0x80) != 0;                    // sign
    const double u = static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
    const double x = u * T.x[i];
    if (x < T.x[i + 1]) return negative ? -x : x;                // inside the layer's rectangle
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
    if (T.f[i + 1] + uniform01(rng) * (T.f[i] - T.f[i + 1]) < std::exp(-0.5 * x * x)) return negative ? -x : x;
  }
}

}  // namespace mmocap::sim
