#pragma once
// An offline error-state smoother of one foot swing: between the two zero-velocity updates that close it (the
// foot stands at the swing's start and again at its end), a forward error-state Kalman filter over the foot's
// strapdown (foot_ins.hpp) and a backward pass, so that every sample of the swing is corrected with what both
// stances say. Not in the paper; docs/GAIT.md, "The per-stride smoother".
//
// Frames and units: W (docs/CONVENTIONS.md), Z up; S the sensor. The error state, nominal minus true, is
// x = [dtheta_W (3), dv_W (3), dp_W (3), b_g (3)]: the nominal orientation's error as a rotation in W
// (q_nom = Exp(dtheta) q_true), rad; velocity and position errors, m/s and m; the gyroscope's bias in S
// (omega_measured = omega_true + b_g), rad/s. Between two samples, with R the nominal q_WS and f_W = R f_S:
//   dtheta' = dtheta + R b_g dt,   dv' = dv - [f_W]x dtheta dt,   dp' = dp + dv' dt,   b_g' = b_g,
// plus white noise on dtheta (gyro_noise) and dv (acc_noise). At the swing's start (a standing sample: the
// orientation filter's q_WS, zero velocity) x has the prior covariance of the parameters, with dp = 0 (the
// path is corrected relative to where the foot stood). At its end two measurements: the nominal end velocity
// is its error (the foot stands: z_v = v_nom, H = [0 I 0 0]), and the tilt that the foot's still samples before
// the landing give (their specific force rotated to W by the nominal orientation is g e_z tilted by dtheta:
// z_tilt = (-u_y, u_x) with u that direction; H = the first two rows of [I 0 0 0]).
//
// With the measurements all at the end, the smoother is the Bryson-Frazier (adjoint) form of the
// Rauch-Tung-Striebel smoother, which gives the same smoothed states without inverting the predicted
// covariance at every sample: lambda_N = H^T S^-1 nu, lambda_k = Phi_k^T lambda_{k+1}, x_k = P_k lambda_k
// (P_k the forward pass's covariance, Phi_k the transition from sample k to k + 1). The forward pass stores P_k
// and Phi_k in buffers reserved for capacity samples: no heap allocation per sample within that.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <vector>

namespace mmocap::displacement {

struct SwingSmootherParams {
  // Off (the default): the swing's end velocity is spread linearly in time (foot_ins.hpp). On, it helps
  // gaitmap's strides and hurts x-io's long loop (docs/GAIT.md, "The per-stride smoother"). The values below
  // were set on gaitmap's walk; x-io's loops and the simulations are held out.
  bool enabled = false;
  double tilt_prior_rad = 0.002;         // std of the swing's start tilt (the filter's at the stance), rad
  double heading_prior_rad = 0.001;      // std of its start heading relative to the stance's, rad
  double start_velocity_mps = 0.001;     // std of the start velocity (the stance's zero), m/s
  double gyro_bias_prior_rad_s = 0.01;   // std of the gyroscope's bias in this swing, rad/s
  double gyro_noise_rad_sqrt_s = 0.005;  // angle random walk (with the gyroscope's scale errors), rad/sqrt(s)
  double acc_noise_mps_sqrt_s = 0.05;    // velocity random walk (accelerometer noise and scale), m/s/sqrt(s)
  double end_velocity_mps = 0.001;       // std of the landing's zero velocity, m/s
  // std of the landing's tilt from its still samples' specific force, rad: loose, as |f| near g (the still test)
  // still lets 2-3 m/s^2 of horizontal deceleration through (0.2-0.3 rad), and a 50 ms mean does not remove it.
  double end_tilt_rad = 0.05;
};

// The tilt (dtheta_x, dtheta_y) of the nominal orientation that a standing foot's specific force, turned to W by
// it (or a sum of such), shows: f_W's direction is e_z tilted by dtheta, (dtheta_y, -dtheta_x, 1) to first order.
// None for a zero f_W.
std::optional<Eigen::Vector2d> tilt_of(const Eigen::Vector3d& f_W);

class SwingSmoother {
 public:
  using State = Eigen::Matrix<double, 12, 1>;
  using Cov = Eigen::Matrix<double, 12, 12>;

  // capacity: the most steps (samples after the standing start) of a swing that are smoothed (a longer one is
  // not: finish() returns false). Every swing is begin(), propagate() per step, finish().
  explicit SwingSmoother(const SwingSmootherParams& params = {}, std::size_t capacity = 0);

  // A new swing from a standing sample (the forward pass's state 0).
  void begin();
  // One step of the forward pass, from the previous sample to this one: dt in s, the nominal q_WS and f_S at the
  // step's two ends (the strapdown's trapezoid).
  void propagate(double dt, const Eigen::Quaterniond& q_WS_prev, const Eigen::Vector3d& f_S_prev,
                 const Eigen::Quaterniond& q_WS, const Eigen::Vector3d& f_S);
  // The landing: the nominal velocity at the last sample (its error) and, where the foot's still samples gave
  // one, the tilt measurement (dtheta_x, dtheta_y), rad. Runs the backward pass; false where the swing held more
  // samples than the capacity (nothing smoothed).
  bool finish(const Eigen::Vector3d& v_end_W, const std::optional<Eigen::Vector2d>& tilt_W);
  // The smoothed error at the k-th sample of the swing (0: the standing start), after finish().
  const State& error(std::size_t k) const { return x_[k]; }
  std::size_t samples() const { return x_.size(); }

 private:
  SwingSmootherParams params_;
  std::size_t capacity_;
  bool overflow_ = false;
  std::vector<Cov> P_;    // forward covariance at each sample
  std::vector<Cov> Phi_;  // transition from sample k to k + 1
  std::vector<State> x_;  // smoothed errors
};

}  // namespace mmocap::displacement
