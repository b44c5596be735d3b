#include "mmocap/core/parameter_range.hpp"

#include <cmath>
#include <fmt/format.h>

#include "mmocap/core/error.hpp"

namespace mmocap {

bool ParameterRange::contains(double value) const {
  if (!std::isfinite(value)) return false;
  const bool above = lo_closed ? value >= lo : value > lo;
  const bool below = hi_closed ? value <= hi : value < hi;
  return above && below;
}

std::string ParameterRange::text() const {
  const auto bound = [](double v) { return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : fmt::format("{:g}", v); };
  return fmt::format("{}{}, {}{}", lo_closed ? '[' : '(', bound(lo), bound(hi), hi_closed ? ']' : ')');
}

void check_parameter(const std::string& where, std::string_view name, double value, const ParameterRange& range) {
  if (range.contains(value)) return;
  fail_input(where, 0, fmt::format("{} = {:g} is not allowed: expected a finite number in {}", name, value, range.text()));
}

}  // namespace mmocap
