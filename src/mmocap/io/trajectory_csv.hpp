#pragma once
// Truth (*.truth.csv) and trajectory (*.traj.csv) files (docs/FORMATS.md): `time`, pelvis_p{x,y,z}, then any of
// phase, support, contact_l, contact_r, <seg>_q{w,x,y,z}, foot_l_p{x,y,z}, foot_r_p{x,y,z} (each foot sensor's
// path, written where the feet were estimated on their own). Both read into a Trajectory; absent columns stay
// empty.

#include <cstdint>
#include <string>

#include "mmocap/core/trajectory.hpp"
#include "mmocap/io/recording_csv.hpp"

namespace mmocap {

// What a reader needs: the root (every job that lays a root over a truth), or the root or at least one foot's
// path (the gait parameters, which a feet-only estimate gives).
enum class TrajectoryNeeds : std::uint8_t { root, root_or_feet };

Trajectory read_trajectory_csv(const std::string& path, TrajectoryNeeds needs = TrajectoryNeeds::root);

// Writes the columns that the trajectory has: positions with 1e-6 m resolution, quaternions with nine decimals.
void write_trajectory_csv(const Trajectory& traj, const std::string& path, const WriteOptions& options = {});

}  // namespace mmocap
