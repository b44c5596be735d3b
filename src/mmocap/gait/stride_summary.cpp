#include "mmocap/gait/stride_summary.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "mmocap/core/statistics.hpp"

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
    std::vector<double> all;
    std::array<std::vector<double>, 2> by_side;
    for (const Stride& s : strides) {
      const double v = stride_value(s, column);
      if (!std::isfinite(v)) continue;
      all.push_back(v);
      by_side[index(s.foot)].push_back(v);
    }
    const MeanSd m = mean_sd(all);
    p.count = m.count;
    if (m.count > 0) p.mean = m.mean;
    if (m.count > 1) {
      p.sd = m.sd;
      p.cv = std::abs(p.mean) > 0 ? p.sd / std::abs(p.mean) : kNaN;
    }
    if (!by_side[0].empty()) p.mean_left = mean_sd(by_side[0]).mean;
    if (!by_side[1].empty()) p.mean_right = mean_sd(by_side[1]).mean;
    const double mid = 0.5 * (p.mean_left + p.mean_right);
    if (std::isfinite(mid) && std::abs(mid) > 0) p.asymmetry = std::abs(p.mean_left - p.mean_right) / std::abs(mid);
    out.push_back(p);
  }
  return out;
}

}  // namespace mmocap::gait
