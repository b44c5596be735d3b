#include "mmocap/core/statistics.hpp"

#include <cmath>

namespace mmocap {

MeanSd mean_sd(const std::vector<double>& v) {
  MeanSd r;
  r.count = v.size();
  if (v.empty()) return r;
  for (double x : v) r.mean += x;
  r.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - r.mean) * (x - r.mean);
    r.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return r;
}

}  // namespace mmocap
