#include "mmocap/gait/stride_summary.hpp"

#include <cmath>
#include <numbers>

namespace mmocap::gait {

const std::vector<std::string_view>& stride_parameter_columns() {
  static const std::vector<std::string_view> columns = {
      "stride_length_m", "stride_width_m", "stride_time_s", "stance_time_s", "swing_time_s",
      "cadence_spm",     "gait_speed_mps", "clearance_m",   "turning_deg"};
  return columns;
}

double stride_value(const Stride& s, std::string_view column) {
  if (column == "stride_length_m") return s.length_m;
  if (column == "stride_width_m") return s.width_m;
  if (column == "stride_time_s") return s.time_s;
  if (column == "stance_time_s") return s.stance_s;
  if (column == "swing_time_s") return s.swing_s;
  if (column == "cadence_spm") return s.cadence_spm;
  if (column == "gait_speed_mps") return s.speed_mps;
  if (column == "clearance_m") return s.clearance_m;
  if (column == "turning_deg") return s.turning_rad * 180.0 / std::numbers::pi;
  return kNaN;
}

std::vector<ParameterSummary> summarize_strides(const std::vector<Stride>& strides) {
  std::vector<ParameterSummary> out;
  for (std::string_view column : stride_parameter_columns()) {
    ParameterSummary p;
    p.name = column;
    double sum = 0.0, sum2 = 0.0;
    std::array<double, 2> side_sum{};
    std::array<std::size_t, 2> side_n{};
    for (const Stride& s : strides) {
      const double v = stride_value(s, column);
      if (!std::isfinite(v)) continue;
      ++p.count;
      sum += v;
      sum2 += v * v;
      side_sum[index(s.foot)] += v;
      ++side_n[index(s.foot)];
    }
    if (p.count > 0) p.mean = sum / static_cast<double>(p.count);
    if (p.count > 1) {
      const double c = static_cast<double>(p.count);
      p.sd = std::sqrt(std::max(0.0, (sum2 - c * p.mean * p.mean) / (c - 1.0)));
      p.cv = std::abs(p.mean) > 0 ? p.sd / std::abs(p.mean) : kNaN;
    }
    if (side_n[0] > 0) p.mean_left = side_sum[0] / static_cast<double>(side_n[0]);
    if (side_n[1] > 0) p.mean_right = side_sum[1] / static_cast<double>(side_n[1]);
    const double m = 0.5 * (p.mean_left + p.mean_right);
    if (std::isfinite(m) && std::abs(m) > 0) p.asymmetry = std::abs(p.mean_left - p.mean_right) / std::abs(m);
    out.push_back(p);
  }
  return out;
}

}  // namespace mmocap::gait
