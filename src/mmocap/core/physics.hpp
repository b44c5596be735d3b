#pragma once
// Physical constants, defined once for the library (docs/CONVENTIONS.md): every stage and the simulator use these.

#include <Eigen/Core>

namespace mmocap {

// Standard gravity's magnitude, m/s^2: the value the paper's gait thresholds and the simulator assume.
inline constexpr double kGravity_mps2 = 9.81;

// Gravity in the world frame W (z up): g_W = [0, 0, -9.81] m/s^2. A sensor at rest measures f_S = -R_SW g_W.
inline const Eigen::Vector3d kGravity_W{0.0, 0.0, -kGravity_mps2};

}  // namespace mmocap
