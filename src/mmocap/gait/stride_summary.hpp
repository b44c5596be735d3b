#pragma once
// The summary of a stride table (gait/strides.hpp) that a gait report prints: per parameter the mean, standard
// deviation and coefficient of variation over all strides, each foot's mean, and the left/right asymmetry
// |L - R| / ((L + R) / 2). NaN where there is nothing to compute (no stride, or one foot only).

#include <string_view>
#include <vector>

#include "mmocap/gait/strides.hpp"

namespace mmocap::gait {

struct ParameterSummary {
  std::string_view name;  // the stride table's column, e.g. "stride_length_m"
  std::size_t count = 0;  // strides with a finite value
  double mean = kNaN, sd = kNaN, cv = kNaN;  // cv = sd / |mean|
  double mean_left = kNaN, mean_right = kNaN;
  double asymmetry = kNaN;  // |L - R| / ((L + R) / 2), a fraction
};

// The parameters in the stride table's column order, from stride_length_m to turning_deg (degrees there).
std::vector<ParameterSummary> summarize_strides(const std::vector<Stride>& strides);

// A stride's value of a summarized column (the unit of its name).
double stride_value(const Stride& s, std::string_view column);

// The parameter columns, in order.
const std::vector<std::string_view>& stride_parameter_columns();

}  // namespace mmocap::gait
