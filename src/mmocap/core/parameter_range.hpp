#pragma once
// A tunable number's allowed range, and the one check that every place setting a parameter runs (the library's
// parameter structs when a stage is built, `--param NAME=VALUE`, option values): NaN, an infinity or a value
// outside the range gives an InputError that names the parameter and the range.

#include <limits>
#include <string>
#include <string_view>

namespace mmocap {

struct ParameterRange {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = -kInf;
  double hi = kInf;
  bool lo_closed = false;  // lo itself is allowed
  bool hi_closed = false;  // hi itself is allowed

  bool contains(double value) const;
  std::string text() const;  // "(0, inf)", "[0, 1]", ...
};

inline constexpr ParameterRange kPositive{0.0, ParameterRange::kInf, false, false};     // (0, inf)
inline constexpr ParameterRange kNonNegative{0.0, ParameterRange::kInf, true, false};   // [0, inf)
inline constexpr ParameterRange kNegative{-ParameterRange::kInf, 0.0, false, false};    // (-inf, 0)
inline constexpr ParameterRange kUnitInterval{0.0, 1.0, true, true};                    // [0, 1]
inline constexpr ParameterRange kFinite{};                                              // (-inf, inf)

// Throws InputError "WHERE: NAME = VALUE is not allowed: expected a finite number in RANGE" unless
// range.contains(value) (which a NaN never does).
void check_parameter(const std::string& where, std::string_view name, double value, const ParameterRange& range);

}  // namespace mmocap
