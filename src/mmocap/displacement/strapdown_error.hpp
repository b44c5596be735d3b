#pragma once
// The foot strapdown's error state over one step, the part that the per-stride smoother (swing_smoother.hpp) and
// the stance-long zero-velocity filter (zupt_smoother.hpp) share. Not in the paper; docs/GAIT.md.
//
// Frames and units: W (docs/CONVENTIONS.md), Z up; S the sensor. The error state starts with
// x = [dtheta_W (3), dv_W (3), dp_W (3), beta_S (3), ...], nominal minus true: q_nom = Exp(dtheta) q_true (rad), the
// velocity and position errors (m/s, m) and the gyroscope's bias left in the nominal's rate (rad/s). Over a step
// of dt s, with R the step's mean nominal rotation S -> W and f_W its mean specific force in W (m/s^2):
//   dtheta' = dtheta + R beta dt,   dv' = dv - [f_W]x dtheta dt,   dp' = dp + dv' dt,   beta' = beta
// (a tilt error turns gravity and the foot's own acceleration into velocity error; a bias grows the tilt), plus
// white noise on dtheta (the angle random walk, rad/sqrt(s)) and dv (the velocity random walk, m/s/sqrt(s)).

#include <Eigen/Core>

#include "mmocap/core/rotation_math.hpp"

namespace mmocap::displacement {

// Phi (an identity of N >= 12 states on entry) with the step's blocks of the first 12 states set.
template <int N>
void set_strapdown_error_transition(Eigen::Matrix<double, N, N>& Phi, const Eigen::Matrix3d& R,
                                    const Eigen::Vector3d& f_W, double dt) {
  static_assert(N >= 12);
  Phi.template block<3, 3>(0, 9) = R * dt;
  Phi.template block<3, 3>(3, 0) = -rotation::skew(f_W) * dt;
  // dp' = dp + dv' dt: the strapdown moves the position with the step's new velocity.
  Phi.template block<3, 3>(6, 0) = Phi.template block<3, 3>(3, 0) * dt;
  Phi.template block<3, 3>(6, 3) = Eigen::Matrix3d::Identity() * dt;
}

// P plus the step's white noise on dtheta and dv.
template <int N>
void add_strapdown_error_noise(Eigen::Matrix<double, N, N>& P, double gyro_noise_rad_sqrt_s,
                               double acc_noise_mps_sqrt_s, double dt) {
  P.diagonal().template head<3>().array() += gyro_noise_rad_sqrt_s * gyro_noise_rad_sqrt_s * dt;
  P.diagonal().template segment<3>(3).array() += acc_noise_mps_sqrt_s * acc_noise_mps_sqrt_s * dt;
}

}  // namespace mmocap::displacement
