#pragma once
// A foot's zero-velocity filter through the whole recording, and its smoother: one error-state Kalman filter per
// foot sensor (the OpenShoe / PyShoe kind, Nilsson et al. 2012, Wagstaff et al. 2017), its own strapdown
// propagated on every sample, and updated on EVERY stance sample with zero velocity (and, where set, zero angular
// rate and the gravity's direction), so that what the stance's velocity shows (gravity leaking into it through a
// tilt error) corrects the landing's tilt and the gyroscope's bias; then, offline, a Rauch-Tung-Striebel backward
// pass over the whole series. The forward filter alone uses no later sample of its own (but the feet-alone
// pipeline feeds it the offline stance plan, so it is not the streaming answer yet); the smoothed one is offline. Not in the paper; docs/GAIT.md, "The stance-long zero-velocity filter".
//
// Frames and units: W (docs/CONVENTIONS.md), Z up; S the sensor. The nominal state is q_WS (from the start's
// orientation, then the gyroscope alone minus the estimated bias), v_W (m/s), p_W (m), the gyroscope's bias
// b_S (rad/s) and the accelerometer's a_S (m/s^2). The error state, 15 values, is
// x = [dtheta_W, dv_W, dp_W, beta_S, alpha_S]: q_nom = Exp(dtheta) q_true (rad), v_nom - v_true, p_nom - p_true,
// beta the bias left in the nominal's rate (b_true - b_nom, rad/s) and alpha the one left in its specific force
// (a_true - a_nom, m/s^2). Between two samples, R the step's mean nominal rotation and f_W = R (f_S - a_nom)
// (strapdown_error.hpp, shared with swing_smoother.hpp, plus the accelerometer's bias):
//   dtheta' = dtheta + R beta dt,   dv' = dv - [f_W]x dtheta dt + R alpha dt,   dp' = dp + dv' dt,
//   beta' = beta,   alpha' = alpha,
// plus white noise on dtheta (gyro_noise), dv (acc_noise), beta (gyro_bias_walk) and alpha (acc_bias_walk).
// Measurements at a stance sample: z = v_nom - v_rest (H = [0 I 0 0 0], zero_velocity_mps; v_rest zero but at a
// rolling foot's instant); at a still sample also
// z = omega_S - b_nom (H = [0 0 0 I 0], zero_rate_rad_s) and the tilt of the nominal's f_W (tilt_of,
// swing_smoother.hpp; H = the first two rows of [I 0 0 0 0], stance_tilt_rad). The filter is closed-loop: each
// update's estimate is taken off the nominal and the error state starts again from zero. The backward pass
// works on those resets: with u_k the correction applied at sample k (zero where none), the smoothed error of
// the corrected nominal at k is
//   e_k = P_k Phi_k^T (Phi_k P_k Phi_k^T + Q_k)^-1 (e_{k+1} + u_{k+1}),   e_N = 0,
// P_k the covariance after sample k's update, Phi_k and Q_k the step to k + 1 (first order: the resets' own
// Jacobians are taken as identity). The forward pass stores P_k, Phi_k and the nominal in buffers reserved for
// `capacity` samples: no heap allocation per sample.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

namespace mmocap::displacement {

struct ZuptSmootherParams {
  // Off (the default): the feet's strapdowns take each swing's end velocity off linearly (foot_ins.hpp) or by
  // the per-stride smoother (swing_smoother.hpp). docs/GAIT.md has the numbers that keep it opt-in.
  bool enabled = false;
  // The backward pass (offline); false: the forward filter alone (causal).
  bool smooth = true;
  // The values: docs/GAIT.md, "The stance-long zero-velocity filter" (what they were set on, and the others tried).
  double tilt_prior_rad = 0.02;           // std of the start orientation's tilt (the orientation filter's), rad
  // std of the gyroscope's bias at the start, rad/s: larger lets the stances' rolling (a foot "standing" at up to
  // 0.5 rad/s moves its sensor) into the bias, and so into the swings' heading.
  double gyro_bias_prior_rad_s = 0.001;
  double gyro_noise_rad_sqrt_s = 0.001;   // angle random walk (with the gyroscope's scale errors), rad/sqrt(s)
  double acc_noise_mps_sqrt_s = 0.05;     // velocity random walk (accelerometer noise and scale), m/s/sqrt(s)
  double gyro_bias_walk_rad_s_sqrt_s = 1e-4;  // the bias' random walk, rad/s/sqrt(s)
  // std of the accelerometer's bias at the start, m/s^2: as good as off by default.
  double acc_bias_prior_mps2 = 1e-4;
  double acc_bias_walk_mps2_sqrt_s = 1e-4;    // its random walk, m/s^2/sqrt(s)
  // std of a stance sample's zero velocity, m/s: a "standing" foot still rolls a little.
  double zero_velocity_mps = 0.05;
  double zero_rate_rad_s = 0.0;           // std of a still sample's zero angular rate, rad/s; <= 0: not used
  double stance_tilt_rad = 0.0;           // std of a still sample's tilt from its specific force, rad; <= 0: not used
};

class ZuptSmoother {
 public:
  using State = Eigen::Matrix<double, 15, 1>;
  using Cov = Eigen::Matrix<double, 15, 15>;

  // capacity: the most samples of one series (the buffers are reserved once; a longer series throws).
  ZuptSmoother(const ZuptSmootherParams& params, std::size_t capacity);

  // The series' first sample: the nominal at rest at p = 0 with orientation q_WS; g the foot's |f| at rest, m/s^2.
  void begin(const Eigen::Quaterniond& q_WS, const Eigen::Vector3d& f_S, const Eigen::Vector3d& omega_S, double g_mps2);
  // The next sample, dt s after the one before: propagate, then the stance's measurements where `at_rest`
  // (the velocity zero, or with rolling_height_m > 0 a rolling foot's omega x that lever arm, rolling_rest.hpp,
  // turned with this filter's own orientation and bias) and `still` (a still sample: zero rate, gravity's
  // direction).
  void step(double dt, const Eigen::Vector3d& f_S, const Eigen::Vector3d& omega_S, bool at_rest, bool still,
            double rolling_height_m = 0.0);
  // The backward pass over the samples so far (ZuptSmootherParams::smooth; without it the filtered states stay).
  void smooth();

  // What the buffers hold per sample: the nominal, and with `smooth` also P_k and Phi_k for the backward pass
  // (~2.5 kB a sample; without it ~0.1 kB).
  static constexpr std::size_t bytes_per_sample(bool smooth) {
    return sizeof(Eigen::Quaterniond) + 3 * sizeof(Eigen::Vector3d) +
           (smooth ? 2 * sizeof(Cov) + sizeof(double) + sizeof(State) : 0);
  }

  std::size_t size() const { return q_.size(); }
  // Sample k's state: filtered, or smoothed after smooth().
  const Eigen::Quaterniond& orientation(std::size_t k) const { return q_[k]; }
  const Eigen::Vector3d& velocity(std::size_t k) const { return v_[k]; }
  const Eigen::Vector3d& position(std::size_t k) const { return p_[k]; }
  const Eigen::Vector3d& gyro_bias(std::size_t k) const { return b_[k]; }
  const Eigen::Vector3d& acc_bias(std::size_t k) const { return a_[k]; }

 private:
  void scalar_update(const State& h, double z, double r);
  void add_process_noise(Cov& P, double dt) const;  // Q of a step of dt s

  ZuptSmootherParams params_;
  std::size_t capacity_;
  double g_ = 0.0;
  Eigen::Vector3d f_prev_, omega_prev_;
  State x_ = State::Zero();  // the update's error estimate at the current sample
  Cov P_ = Cov::Identity();
  // Per sample: the corrected nominal, and for the backward pass P_k (after the update), Phi_k (to k + 1, stored
  // with sample k + 1), the step's dt and the correction u_k.
  std::vector<Eigen::Quaterniond> q_;
  std::vector<Eigen::Vector3d> v_, p_, b_, a_;
  std::vector<Cov> P_post_, Phi_;
  std::vector<double> dt_;
  std::vector<State> u_;
};

}  // namespace mmocap::displacement
