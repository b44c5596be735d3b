#pragma once
// The paper's per-sensor orientation filter: a complementary, error-state (multiplicative) Kalman filter.
//
// Nominal state: q_NS (sensor S to earth N = NWU, Hamilton) and the gyroscope bias b_S (rad/s). Error state
// x = [dtheta_N, db_S] (6), with q_true = Exp(dtheta_N) * q_NS and b_true = b_S + db_S. Per sample:
//   1. strapdown:     q_NS <- q_NS * Exp((omega_S - b_S) dt);  P <- F P F' + Q,  F = [I, -R_NS dt; 0, I]
//   2. inclination:   the specific force, rotated into N and low-passed there (the filter's own frame, so that
//                     linear acceleration averages out, as in VQF), gives the tilt error [dtheta_x, dtheta_y]
//                     plus the lag the low-pass adds to a bias-driven error (H carries it); its noise grows when
//                     |low-passed f| differs from g and when the innovation fails a gate.
//   3. heading:       the horizontal part of the magnetic field in N gives dtheta_z + tan(dip) dtheta_x, unless
//                     the field's norm or dip differs from a learnt reference (magnetic disturbance); a new field
//                     is accepted after it has been steady for a while during motion.
//   The updates of one sample are sequential on one error state, which is reset into q_NS, b_S once.
//   4. rest:          when gyroscope and accelerometer have been steady for rest_min_time, the low-passed rate
//                     is a direct measurement of b_S.
// Each correction's gain comes from the covariance P and the measurement noise. Equations and references:
// docs/ORIENTATION.md. Noise figures are densities, so that the gains mean the same at any sampling rate.
//
// update() never allocates, accepts any positive time step, and skips a sample whose gyroscope is NaN (its time
// is carried to the next sample); a NaN accelerometer or magnetometer only skips that correction.

#include <array>
#include <cstddef>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mmocap/core/physics.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/orientation/earth_frame.hpp"

namespace mmocap {

struct CkfParams {
  // --- process model (gyroscope) ---
  double gyr_noise = 0.005;         // white rate noise density, rad/s/sqrt(Hz): angle random walk of the attitude
  double gyr_scale_noise = 0.006;   // relative rate error (scale factor, misalignment), 1: adds (k |omega|)^2 to the
                                    // rate noise density, so the attitude is trusted less while it turns fast
  double bias_noise = 2e-5;         // bias random walk density, rad/s/sqrt(s): how fast the bias may drift
  double bias_sigma_init = 0.0087;  // initial bias standard deviation, rad/s (0.5 deg/s)
  double bias_clip = 0.035;         // largest bias magnitude per axis, rad/s (2 deg/s)
  double max_step = 0.2;            // longest step integrated from one gyroscope sample, s; a longer gap only
                                    // widens the covariance and restarts the tilt reference at the sample
                                    // after it; pipeline::GapTracker's restart time

  // --- inclination (accelerometer) ---
  double tau_acc = 3.0;          // low-pass time constant of the specific force in N, s (0: no low-pass)
  double acc_noise = 0.02;       // noise density of the low-passed tilt measurement, rad*sqrt(s)
  double acc_dev_scale = 0.5;    // m/s^2: noise variance times (1 + ((|f_lp| - g) / acc_dev_scale)^2): a sustained
                                 // acceleration that the low-pass does not average out (runs, turns)
  double acc_gate = 3.0;         // innovation test: beyond acc_gate standard deviations the noise is raised so
                                 // that the innovation sits at the gate (outlier down-weighting), 1
  double gravity = kGravity_mps2; // magnitude of gravity, m/s^2

  // --- heading (magnetometer) ---
  double mag_noise = 0.6;               // noise density of the heading measurement, rad*sqrt(s)
  bool mag_tilt_coupling = true;        // model how a tilt error about north shifts the measured heading
  double mag_current_tau = 0.05;        // low-pass of the field norm and dip used for disturbance detection, s
  double mag_ref_tau = 20.0;            // low-pass that learns the reference norm and dip, s
  double mag_norm_th = 0.05;            // disturbed when the norm differs from the reference by this fraction, 1
  double mag_dip_th = 0.17;             // disturbed when the dip differs from the reference by this much, rad (10 deg)
  double mag_new_time = 20.0;           // a new steady field replaces the reference after this much motion, s
  double mag_new_first_time = 5.0;      // the same before any reference was accepted, s
  double mag_new_min_gyr = 0.35;        // motion that counts for a new field: |omega| above this, rad/s (20 deg/s)
  double mag_min_undisturbed_time = 2.0;  // the field must be undisturbed this long before it is used again, s

  // --- rest (bias at rest) ---
  double rest_min_time = 1.5;      // steady this long counts as rest, s
  double rest_filter_tau = 0.5;    // low-pass of gyroscope and accelerometer for rest detection, s
  double rest_th_gyr = 0.035;      // largest deviation of the rate from its low-pass at rest, rad/s (2 deg/s)
  double rest_th_acc = 0.5;        // largest deviation of the specific force from its low-pass at rest, m/s^2
  double bias_sigma_rest = 0.0005; // noise of the rest bias measurement, rad/s (0.03 deg/s)

  // --- initialisation ---
  double init_still_time = 1.0;      // at most this long at the start, while still, the orientation is taken from
                                     // the mean specific force (and field), s
  double init_tilt_sigma = 0.05;     // initial inclination standard deviation, rad
  double init_heading_sigma = 0.2;   // initial heading standard deviation with a magnetometer, rad
};

// The parameters for sensors strapped to the legs and pelvis in gait: the pipeline's default (`orient` keeps
// CkfParams{}, tuned on BROAD's hand-held IMU). One change: mag_noise 5 instead of 0.6, so that the heading leans on
// the gyroscope for minutes and on the magnetometer only beyond that. A swinging leg's accelerometer reference
// carries a periodic tilt error of a few degrees (the low-passed specific force still holds the leg's velocity
// change), and at a 60 deg dip the field turns 1.7 times that into heading; a 0.5 uT hard iron alone is 1 deg.
// Measured (docs/ORIENTATION.md, "Body-worn sensors"): simulated walking circle, Est+ZUPT 0.150 / 0.076 ->
// 0.035 / 0.025 m; neura-s02 unchanged (0.057 m); BROAD's mean 2.16 -> 3.27 deg, which is why orient keeps 0.6.
CkfParams body_worn_ckf_params();

struct CkfState {
  Eigen::Quaterniond q_NS = Eigen::Quaterniond::Identity();
  Eigen::Vector3d b_S = Eigen::Vector3d::Zero();    // gyroscope bias, rad/s
  Eigen::Matrix<double, 6, 6> P = Eigen::Matrix<double, 6, 6>::Zero();
  bool initialised = false;
  double pending_dt = 0.0;                          // time of skipped samples, s

  // Low-pass gains 1 - exp(-h/tau) for the step h (rest, acc, mag current, mag reference), kept for the last
  // kGainSteps distinct steps: steps differenced from time stamps take a few values (their rounding), so at a
  // steady rate the four exponentials are computed a few times per recording, not per sample.
  struct Gains {
    double h = -1.0;  // s; -1: none yet
    double k_rest = 0.0, k_acc = 0.0, k_mag_cur = 0.0, k_mag_ref = 0.0;
  };
  static constexpr std::size_t kGainSteps = 4;
  std::array<Gains, kGainSteps> gains_seen{};
  std::size_t gains_next = 0;    // the entry of gains_seen to replace next
  std::size_t gains_in_use = 0;  // the entry of this sample's step
  const Gains& gains() const { return gains_seen[gains_in_use]; }

  Eigen::Vector3d f_lp_N = Eigen::Vector3d::Zero(); // low-passed specific force in N, m/s^2
  Eigen::Matrix3d lag_D = Eigen::Matrix3d::Zero();  // how a bias error shows in the low-passed tilt, s

  // rest detection
  Eigen::Vector3d rest_gyr_lp_S = Eigen::Vector3d::Zero();
  Eigen::Vector3d rest_acc_lp_S = Eigen::Vector3d::Zero();
  double rest_time = 0.0;
  bool rest = false;

  // magnetic disturbance
  double mag_norm = 0.0, mag_dip = 0.0;           // current (low-passed) field norm and dip (rad)
  double mag_last_h = 0.0, mag_last_v = 0.0;      // the last sample's field in N: horizontal, down; 0: none
  double mag_last_dip = 0.0;                      // its dip, rad
  double mag_ref_norm = 0.0, mag_ref_dip = 0.0;   // learnt reference; norm 0 = none yet
  double mag_cand_norm = 0.0, mag_cand_dip = 0.0; // candidate for a new reference
  double mag_cand_time = 0.0;
  double mag_undisturbed_time = 0.0;
  bool mag_disturbed = false;

  // initialisation from the first still period
  bool init_still = true;
  double init_time = 0.0;
  Eigen::Vector3d init_acc_sum_S = Eigen::Vector3d::Zero();
  Eigen::Vector3d init_mag_sum_S = Eigen::Vector3d::Zero();
  double init_count = 0.0, init_mag_count = 0.0;
};

class CkfFilter {
 public:
  explicit CkfFilter(const CkfParams& params = {}, EarthFrame frame = EarthFrame::nwu, bool use_mag = true);

  // One sample; dt (s) is the time since the previous call (ignored on the first call, and where not > 0).
  void update(const ImuSample& sample, double dt);

  // Sensor orientation in the chosen earth frame; identity until the first usable sample.
  Eigen::Quaterniond q_ES() const { return q_EN_ * state_.q_NS; }
  // Attitude error covariance (rad^2) in the chosen earth frame.
  Eigen::Matrix3d attitude_covariance_E() const;
  const CkfState& state() const { return state_; }
  const CkfParams& params() const { return params_; }
  bool initialised() const { return state_.initialised; }

  // Starts from a known state; q_ES in the chosen frame, P_att_E its covariance (rad^2), bias_sigma (rad/s); the
  // tilt reference starts at gravity as q_ES sees it, as after restart_attitude.
  void set_state(const Eigen::Quaterniond& q_ES, const Eigen::Vector3d& b_S, const Eigen::Matrix3d& P_att_E,
                 double bias_sigma);
  // Restarts the attitude at q_ES (chosen frame) with standard deviation sigma_rad per axis, keeping the bias, the
  // learnt magnetic reference and the rest detection's low-passes: after a gap, from what the neighbouring
  // segments say (pipeline/gap_bridge.hpp). The time of the skipped samples is dropped. Only once initialised.
  void restart_attitude(const Eigen::Quaterniond& q_ES, double sigma_rad);
  // Starts a pass backwards in time (negated rates) from where a forward pass ended: orientation, covariance,
  // the bias (negated) and the learnt magnetic reference carry over.
  void start_reversed(const CkfFilter& forward);

 private:
  void initialise(const ImuSample& s);
  void restart_lowpass();  // the tilt reference at gravity as the attitude sees it, the rest detection from zero
  void update_gains(double dt);
  Eigen::Matrix3d propagate(const Eigen::Vector3d& gyr_S, double dt);  // returns R_NS after the step
  void correct(const Eigen::Matrix<double, 6, 1>& dx);
  void apply_downdate();  // P -= U V' of this sample's inclination and heading
  bool is_steady(const ImuSample& s) const;  // rate and specific force near their low-passes, rate near the bias
  void update_rest(const ImuSample& s, double dt);
  void update_inclination(const Eigen::Matrix3d& R_NS, const Eigen::Vector3d& acc_S, double dt);
  void update_heading(const Eigen::Matrix3d& R_NS, const Eigen::Vector3d& mag_S, const Eigen::Vector3d& gyr_S,
                      double dt);

  CkfParams params_;
  Eigen::Matrix<double, 6, 1> dx_ = Eigen::Matrix<double, 6, 1>::Zero();  // this sample's error correction
  // This sample's covariance downdate P -= U V' (U = K, V = P H' of each scalar measurement), in rank_ columns.
  Eigen::Matrix<double, 6, 3> down_U_ = Eigen::Matrix<double, 6, 3>::Zero();
  Eigen::Matrix<double, 6, 3> down_V_ = Eigen::Matrix<double, 6, 3>::Zero();
  int rank_ = 0;
  Eigen::Quaterniond q_EN_;
  bool use_mag_;
  CkfState state_;
};

}  // namespace mmocap
