#pragma once
// A trajectory named on the command line with its format flag (--truth-format, --traj-format): csv, vicon-csv
// or bvh, as evaluate, plot and report take it.

#include <string>

#include "mmocap/core/trajectory.hpp"

namespace mmocap::cli {

// Throws InputError naming `option` for a format other than csv, vicon-csv or bvh; the reader's for the file.
Trajectory read_trajectory_option(const std::string& path, const std::string& format, const std::string& option);

}  // namespace mmocap::cli
