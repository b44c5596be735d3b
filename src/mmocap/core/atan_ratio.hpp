#pragma once
// atan(y / x) for x > 0, in (-pi/2, pi/2) rad: atan2(y, x) there, within 4e-16 rad of it (tested), at a fraction of
// its cost (the CKF's dip test calls it at every magnetometer sample). The ratio t = min/max of |y| and x lies in
// [0, 1]; atan(t) = atan(t_k) + atan(u) with t_k = k/16 the nearest of 17 anchors (their atan computed once) and
// u = tan(atan t - atan t_k) = (t - t_k) / (1 + t t_k), |u| <= 1/32, by the series of atan to its fifth term (the
// next is below 1e-17). No allocation.

#include <array>
#include <cmath>
#include <cstddef>

namespace mmocap::rotation {

namespace detail {
inline const std::array<double, 17> kAtanAnchors = [] {
  std::array<double, 17> a{};
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = std::atan(static_cast<double>(k) / 16.0);
  return a;
}();
}  // namespace detail

inline double atan_ratio(double y, double x) {
  const double ay = std::abs(y);
  const bool steep = ay > x;
  const double num = steep ? x : ay;
  const double den = steep ? ay : x;
  const int k = static_cast<int>(num / den * 16.0 + 0.5);  // the anchor nearest to t = num / den
  const double t_k = static_cast<double>(k) * (1.0 / 16.0);
  const double u = (num - t_k * den) / (den + t_k * num);  // (t - t_k) / (1 + t t_k)
  const double u2 = u * u;
  double a = detail::kAtanAnchors[static_cast<std::size_t>(k)] +
             u * (1.0 - u2 * (1.0 / 3.0 - u2 * (1.0 / 5.0 - u2 * (1.0 / 7.0 - u2 / 9.0))));
  if (steep) a = 1.5707963267948966 - a;  // atan(1 / t) = pi/2 - atan(t)
  return y < 0 ? -a : a;
}

}  // namespace mmocap::rotation
