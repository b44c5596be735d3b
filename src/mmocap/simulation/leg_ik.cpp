#include "mmocap/simulation/leg_ik.hpp"

#include <algorithm>
#include <cmath>

namespace mmocap::sim {

double leg_span(double L1, double L2, double knee_flexion_rad) {
  return std::sqrt(L1 * L1 + L2 * L2 + 2.0 * L1 * L2 * std::cos(knee_flexion_rad));
}

LegSolution solve_leg(const Eigen::Vector3d& p_W_hip, const Eigen::Vector3d& p_W_ankle,
                      const Eigen::Vector3d& knee_forward_W, double L1, double L2) {
  // Three times a sample for every leg: divisions are turned into multiplications by one reciprocal each, and the
  // bones' directions come from the law of cosines (exact lengths) instead of normalising them again.
  LegSolution out;
  const Eigen::Vector3d hip_to_ankle = p_W_ankle - p_W_hip;
  double d = hip_to_ankle.norm();
  const Eigen::Vector3d u = hip_to_ankle * (1.0 / d);
  Eigen::Vector3d y = knee_forward_W.cross(u);  // leg-plane normal, left
  y *= 1.0 / y.norm();
  const Eigen::Vector3d v = u.cross(y);  // in the plane, towards the knee
  const double d_max = L1 + L2;
  if (d > d_max) {
    out.overstretched = d > d_max * (1.0 + 1e-9);
    d = d_max;
  }
  // Knee along u at a, off the line by b (law of cosines): a^2 + b^2 = L1^2 and (d - a)^2 + b^2 = L2^2.
  const double a = (L1 * L1 - L2 * L2 + d * d) / (2.0 * d);
  const double b = std::sqrt(std::max(0.0, L1 * L1 - a * a));
  out.p_W_knee = p_W_hip + a * u + b * v;
  // z of each bone runs from its distal to its proximal joint: hip - knee = -(a u + b v), knee - ankle =
  // (a - d) u + b v, of lengths L1 and L2.
  const Eigen::Vector3d z_thigh = (-a * u - b * v) * (1.0 / L1);
  const Eigen::Vector3d z_shank = ((a - d) * u + b * v) * (1.0 / L2);
  auto frame = [&y](const Eigen::Vector3d& z) {
    Eigen::Matrix3d R;
    R.col(0) = y.cross(z);
    R.col(1) = y;
    R.col(2) = z;
    // R is orthonormal to rounding (y is a unit normal of the leg plane, z a unit vector in it), so its
    // quaternion is unit to ~1e-16 without normalising it again.
    return Eigen::Quaterniond(R);
  };
  out.q_W_thigh = frame(z_thigh);
  out.q_W_shank = frame(z_shank);
  const double cos_k = std::clamp((d * d - L1 * L1 - L2 * L2) / (2.0 * L1 * L2), -1.0, 1.0);
  out.knee_flexion_rad = std::acos(cos_k);
  return out;
}

}  // namespace mmocap::sim
