#pragma once
// Mean and sample standard deviation of a list of values: the one implementation behind the stride summary
// (gait/stride_summary.hpp) and the reproduce tables (report/reproduce.hpp). Unit: the values'.

#include <cstddef>
#include <vector>

namespace mmocap {

struct MeanSd {
  std::size_t count = 0;
  double mean = 0.0;  // 0 for no value
  double sd = 0.0;    // sample standard deviation (n - 1); 0 for fewer than two values
};

// Non-finite values count like any other (the caller leaves out what it does not want).
MeanSd mean_sd(const std::vector<double>& values);

}  // namespace mmocap
