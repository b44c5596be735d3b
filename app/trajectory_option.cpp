#include "trajectory_option.hpp"

#include "mmocap/core/error.hpp"
#include "mmocap/io/trajectory_input.hpp"

namespace mmocap::cli {

Trajectory read_trajectory_option(const std::string& path, const std::string& format, const std::string& option) {
  const auto f = find_trajectory_format(format);
  if (!f) throw InputError(option + ": expected csv, vicon-csv or bvh, got '" + format + "'");
  return read_trajectory_input({path, *f, {}});
}

}  // namespace mmocap::cli
