#include "mmocap/displacement/rolling_rest.hpp"

#include <algorithm>
#include <cmath>

namespace mmocap::displacement {

namespace {

// Means of a series over time windows, by prefix sums (samples may come at an irregular rate).
class WindowMean {
 public:
  WindowMean(const std::vector<double>& time_s, const std::vector<double>& x, double sum_before,
             std::vector<double>& sum, std::vector<std::size_t>& count)
      : t_(time_s), sum_(sum), count_(count) {
    sum_.assign(x.size() + 1, sum_before);
    count_.assign(x.size() + 1, 0);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const bool ok = std::isfinite(x[i]);
      sum_[i + 1] = sum_[i] + (ok ? x[i] : 0.0);
      count_[i + 1] = count_[i] + (ok ? 1 : 0);
    }
  }
  // First and one-past-last sample within [from_s, to_s].
  std::pair<std::size_t, std::size_t> range(double from_s, double to_s) const {
    const auto a = std::lower_bound(t_.begin(), t_.end(), from_s) - t_.begin();
    const auto b = std::upper_bound(t_.begin(), t_.end(), to_s) - t_.begin();
    return {static_cast<std::size_t>(a), static_cast<std::size_t>(b)};
  }
  double around(std::size_t i, double width_s) const {
    const auto [a, b] = range(t_[i] - width_s / 2, t_[i] + width_s / 2);
    const std::size_t c = count_[b] - count_[a];
    return c > 0 ? (sum_[b] - sum_[a]) / static_cast<double>(c) : NAN;
  }

 private:
  const std::vector<double>& t_;
  std::vector<double>& sum_;
  std::vector<std::size_t>& count_;
};

}  // namespace

double rolling_rest_statistic(const ImuSample& s, double g_mps2, const RollingRestParams& params) {
  if (!s.has_inertial()) return NAN;
  const double w = s.gyr_S.norm() / params.sigma_gyro_rad_s;
  const double a = (s.acc_S.norm() - g_mps2) / params.sigma_acc_m_s2;
  return w * w + a * a;
}

double rolling_rest_margin_s(const RollingRestParams& params) {
  return std::max({params.swing_search_s, params.min_separation_s, params.instant_search_s}) +
         std::max(params.cycle_window_s, params.instant_window_s);
}

std::vector<std::size_t> find_rolling_rest(const std::vector<double>& time_s, const std::vector<ImuSample>& imu,
                                           const std::vector<std::uint8_t>& standing, double g_mps2,
                                           const RollingRestParams& params) {
  const std::size_t n = std::min({time_s.size(), imu.size(), standing.size()});
  RollingRestWork work;
  find_rolling_rest_window(time_s, imu, standing, g_mps2, params, 0.0, 0, n, work);
  return std::move(work.out);
}

const std::vector<std::size_t>& find_rolling_rest_window(const std::vector<double>& time_s,
                                                         const std::vector<ImuSample>& imu,
                                                         const std::vector<std::uint8_t>& standing, double g_mps2,
                                                         const RollingRestParams& params, double stat_sum_before,
                                                         std::size_t from, std::size_t to, RollingRestWork& work) {
  const std::size_t n = std::min({time_s.size(), imu.size(), standing.size()});
  std::vector<double>& stat = work.stat;
  stat.resize(n);
  for (std::size_t i = 0; i < n; ++i) stat[i] = rolling_rest_statistic(imu[i], g_mps2, params);
  const WindowMean mean(time_s, stat, stat_sum_before, work.sum, work.count);
  std::vector<double>& cycle = work.cycle;
  std::vector<double>& instant = work.instant;
  cycle.assign(n, NAN);
  instant.assign(n, NAN);
  // The time to the nearest standing sample of the still test, s.
  std::vector<double>& to_stance = work.to_stance;
  to_stance.assign(n, INFINITY);
  double last = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    if (standing[i]) last = time_s[i];
    to_stance[i] = time_s[i] - last;
  }
  last = INFINITY;
  for (std::size_t i = n; i-- > 0;) {
    if (standing[i]) last = time_s[i];
    to_stance[i] = std::min(to_stance[i], last - time_s[i]);
  }
  std::vector<std::size_t>& out = work.out;
  out.clear();
  for (std::size_t a = from; a < std::min(to, n);) {
    if (standing[a]) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b < n && !standing[b]) ++b;  // the swing is [a, b)
    if (time_s[b - 1] - time_s[a] < params.min_swing_s) {
      a = b;
      continue;
    }
    auto usable = [&](std::size_t i) { return to_stance[i] >= params.edge_s && std::isfinite(stat[i]); };
    for (std::size_t i = a; i < b; ++i) {
      if (usable(i)) cycle[i] = mean.around(i, params.cycle_window_s);
    }
    for (std::size_t i = a; i < b; ++i) {
      if (!usable(i) || !std::isfinite(cycle[i])) continue;
      const double c = cycle[i];
      // The least within +- min_separation_s (the first of equal ones).
      const auto [lo, hi] = mean.range(time_s[i] - params.min_separation_s, time_s[i] + params.min_separation_s);
      bool least = true;
      for (std::size_t j = lo; j < hi && least; ++j) {
        const double cj = std::isfinite(cycle[j]) ? cycle[j] : mean.around(j, params.cycle_window_s);
        least = !(cj < c || (cj == c && j < i));
      }
      if (!least) continue;
      // A swing on either side: the cycle mean rises to rise_factor times c and to min_swing_statistic.
      const double rise = std::max(params.rise_factor * c, params.min_swing_statistic);
      auto swing_within = [&](double from_s, double to_s) {
        const auto [s0, s1] = mean.range(from_s, to_s);
        for (std::size_t j = s0; j < s1; ++j) {
          if (mean.around(j, params.cycle_window_s) >= rise) return true;
        }
        return false;
      };
      if (!swing_within(time_s[i] - params.swing_search_s, time_s[i]) ||
          !swing_within(time_s[i], time_s[i] + params.swing_search_s)) {
        continue;
      }
      // The instant: the least short-window mean near the contact's centre, inside this swing.
      const auto [i0, i1] = mean.range(time_s[i] - params.instant_search_s, time_s[i] + params.instant_search_s);
      std::size_t best = i;
      double best_value = INFINITY;
      for (std::size_t j = std::max(i0, a); j < std::min(i1, b); ++j) {
        if (!usable(j)) continue;
        if (!std::isfinite(instant[j])) instant[j] = mean.around(j, params.instant_window_s);
        if (instant[j] < best_value) {
          best_value = instant[j];
          best = j;
        }
      }
      if (!std::isfinite(best_value)) continue;
      if (!out.empty() && time_s[best] - time_s[out.back()] < params.min_separation_s) {
        if (best_value < instant[out.back()]) out.back() = best;
        continue;
      }
      out.push_back(best);
    }
    a = b;
  }
  return out;
}

}  // namespace mmocap::displacement
