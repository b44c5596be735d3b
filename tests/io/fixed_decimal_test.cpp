#include "mmocap/io/fixed_decimal.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

namespace mmocap {
namespace {

std::string fixed(double value, int decimals) {
  fmt::memory_buffer out;
  append_fixed(out, value, decimals);
  return {out.data(), out.size()};
}

// The formatter it replaces in the writers, the oracle: fmt's exact fixed-precision formatting.
std::string fmt_fixed(double value, int decimals) { return fmt::format("{:.{}f}", value, decimals); }

TEST(FixedDecimal, KnownValues) {
  EXPECT_EQ(fixed(0.0, 6), "0.000000");
  EXPECT_EQ(fixed(-0.0, 6), "-0.000000");
  EXPECT_EQ(fixed(-1e-12, 9), "-0.000000000");  // rounds to zero, keeps its sign as printf does
  EXPECT_EQ(fixed(1.5, 0), "2");
  EXPECT_EQ(fixed(2.5, 0), "2");                      // an exact tie goes to the even digit
  EXPECT_EQ(fixed(0.0009765625, 9), "0.000976562");   // 2^-10, a tie at the tenth decimal
  EXPECT_EQ(fixed(0.0029296875, 9), "0.002929688");   // 3 * 2^-10: the tie goes up to the even 8
  EXPECT_EQ(fixed(123.456789012, 9), "123.456789012");
  EXPECT_EQ(fixed(-7.25, 3), "-7.250");
  EXPECT_EQ(fixed(1e10, 2), "10000000000.00");        // beyond 2^29: fmt's path
  EXPECT_EQ(fixed(std::numeric_limits<double>::infinity(), 6), "inf");
}

// Every case the writers meet, byte for byte against fmt: random bit patterns (all exponents, subnormals, inf,
// NaN), exact binary fractions (ties at every decimal), values around the 2^29 switch to fmt, and the ranges of
// times, positions and quaternion components; each with both signs and every precision from 0 to 9.
TEST(FixedDecimal, SameTextAsFmtOnRandomValues) {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 200000; ++i) {
    double x = 0.0;
    switch (i % 5) {
      case 0: x = std::bit_cast<double>(rng()); break;
      case 1: x = std::ldexp(static_cast<double>(rng() >> 11), static_cast<int>(rng() % 90) - 100); break;
      case 2: x = static_cast<double>(rng() % 2000001) / std::ldexp(1.0, static_cast<int>(rng() % 40)); break;
      case 3: x = std::ldexp(1.0, 29) * (1.0 + 1e-6 * unit(rng)); break;
      default: x = unit(rng) * (i % 2 == 0 ? 1.0 : 1e4); break;
    }
    if ((rng() & 1) != 0) x = -x;
    const int decimals = i % 10;
    ASSERT_EQ(fixed(x, decimals), fmt_fixed(x, decimals)) << std::hexfloat << x << " with " << decimals;
  }
  for (double x : {0.0, 5e-324, 2.2250738585072014e-308, 0.5, 536870912.0, std::nextafter(536870912.0, 0.0),
                   std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    for (int decimals = 0; decimals <= 9; ++decimals) {
      EXPECT_EQ(fixed(x, decimals), fmt_fixed(x, decimals)) << x;
      EXPECT_EQ(fixed(-x, decimals), fmt_fixed(-x, decimals)) << -x;
    }
  }
}

}  // namespace
}  // namespace mmocap
