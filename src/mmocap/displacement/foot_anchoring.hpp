#pragma once
// The chain's root re-anchored on the feet's own paths: a Kalman filter that reads, while a foot stands, how far
// its zero-velocity strapdown (foot_ins.hpp) and the support-leg chain (displacement.hpp) disagree about where
// that foot is, and moves the chain's root by the part of it that is the chain's accumulated error. Not in the
// paper: mmocap's --method zupt (docs/METHOD.md, "Feet as anchors"). Streaming, no allocation.
//
// Why: the chain's steps come out short where thigh sensors on soft tissue swing less than the femur (on
// neura-s02 the thighs' flexion is 84-94 % of Vicon's, the shanks' 100-103 %; the sensors' onboard filter sees
// the same), and that error adds up step by step. A foot sensor sits on the shoe, rigidly, and its ZUPT
// strapdown drifts only within a swing. But the chain's root -> foot vector has a constant bias of its own in the
// body frame (the thighs' and shanks' stance lean that calibration takes as zero, and where the foot sensor sits
// on the foot), which a heading change turns: after a 180 degree turn it is twice as large in W. So it is
// estimated, not ignored.
//
// Horizontal only (W's x, y; m); the height stays the chain's. State x = [d, b_left, b_right, s, delta_left,
// delta_right] (2+2+2+1+2):
//  - d: the chain root's horizontal error, p_root = p_root_chain + d. It grows by s times the chain's own
//    horizontal motion each frame (steps short or long by a constant fraction: the thighs' soft tissue, a
//    length error), plus a random walk (drift_m_per_sqrt_s);
//  - b_k: leg k's constant bias of the chain's root -> foot-sensor vector, in the pelvis' heading frame
//    (prior bias_prior_m);
//  - s: the chain's step scale error (prior scale_prior, a slow random walk scale_per_sqrt_s);
//  - delta_k: foot k's strapdown heading error (prior foot_heading_prior_rad, default 0: off). It turns the
//    strapdown's path since the start, Delta_k, so it adds delta_k * (e_z x Delta_k) to z_k.
// The foot strapdown starts where the chain puts the foot sensor at the first frame, so while foot k stands,
//     z_k = p_foot_ins - (p_root_chain + r_root_foot_chain) = d + (R(psi_0) - R(psi)) b_k [+ delta_k e_z x Delta_k] + noise,
// psi the pelvis' heading (psi_0 at the first frame), noise observation_m per sample. An observation whose
// normalised innovation squared exceeds gate_chi2 is not used; if it is the first of a stance, the swing before
// it went wrong (a hard landing that saturated the sensor, a slip), and that foot's strapdown is re-based so
// that it has no innovation there, as it is after a restart (FootIns::epoch) and at a stance whose swing the
// pipeline does not trust (FootObservation::rebase: a false flight, a clipped swing). A flight's landing is an
// ordinary stance: re-basing after every flight (the rule until issue 12) threw away what the strapdowns saw
// through hops, rope jumps and runs, and the gate catches a landing that went wrong (docs/METHOD.md).
// The step scale s learns only from a stance that has lasted min_stance_s: a foot that stands for a few samples
// and moves on was rolling or sliding, not at rest, so the swing that ended there did not end (or start) at zero
// velocity and its stride is off by centimetres. Early in a walk one such stride, a third of a metre from the
// start, reads as steps 10 % long, and s carries that over every metre after it (cmu_16_15: its feet stand by
// the strapdown's test once, for 40 ms, in 4.3 m; zupt X 0.105 m against the paper's method's 0.072 m before,
// 0.076 m after). d and b_k still read those samples (131_01 needs them: skipping them costs it 1 cm). A stance
// whose strapdown was re-based at its start carries no stride and is exempt. The gain's s row is zeroed there, so P is updated in Joseph form.

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace mmocap::displacement {

struct FootAnchoringParams {
  double drift_m_per_sqrt_s = 0.02;  // random walk of the chain's horizontal error beyond s, m / sqrt(s)
  // The same while the chain is degraded (update's chain_degraded: a thigh, shank or the pelvis bridged over a
  // gap, pipeline/gap_bridge.hpp, or the 2 s after the joints' check turned a segment), added in quadrature: the root then follows the feet's strapdowns rather than a
  // chain whose middle is guessed, and the gate does not refuse the feet for the chain's error (docs/RELIABILITY.md:
  // chosen on the gap sweep's seeds 3, 8, 9, 0.2 / 0.5 / 1 / 2 / 5 tried, the error flat from 1 on), m / sqrt(s).
  double degraded_drift_m_per_sqrt_s = 2.0;
  double bias_prior_m = 0.10;        // prior std of each leg's root -> foot bias, per axis, m
  double scale_prior = 0.10;         // prior std of the chain's step scale error (0.1: steps 10 % off)
  double scale_per_sqrt_s = 0.002;   // its random walk, 1 / sqrt(s)
  // Prior std of each foot strapdown's constant heading error, rad; 0: none (the default: with calibrated
  // mountings each foot faces forward at the start by construction). 0.1 helps where the start is not a
  // calibration pose (docs/METHOD.md).
  double foot_heading_prior_rad = 0.0;
  double observation_m = 0.10;       // std of one standing sample's disagreement, m (a stance gives dozens)
  double gate_chi2 = 13.8;           // normalised innovation squared above this (2 dof, 99.9 %) is not believed
  // A stance younger than this (s, from the strapdown's first standing sample) moves d and b_k but not s.
  double min_stance_s = 0.05;
};

// What one foot says at this frame.
struct FootObservation {
  bool standing = false;                              // the foot strapdown's zero-velocity test
  Eigen::Vector3d p_W_ins = Eigen::Vector3d::Zero();  // the foot sensor by its strapdown, m
  Eigen::Vector3d p_W_chain = Eigen::Vector3d::Zero();  // the same point by the chain: root + root -> sensor, m
  std::uint32_t epoch = 0;                             // FootIns::epoch
  // The swing that ends at this stance is not trusted (the root in free fall with the feet down, a false
  // flight; or the foot's accelerometer clipped): the strapdown is re-based at the stance's first sample.
  bool rebase = false;
};

class FootAnchoring {
 public:
  explicit FootAnchoring(const FootAnchoringParams& params = {});

  // One frame: the chain's root, the pelvis' heading (rad, about W's z), and both feet (left, right).
  // chain_degraded: the chain's error may grow by degraded_drift_m_per_sqrt_s in this frame. Returns the re-anchored
  // root.
  const Eigen::Vector3d& update(double time_s, const Eigen::Vector3d& p_W_root_chain, double heading_rad,
                                const std::array<FootObservation, 2>& feet, bool chain_degraded = false);
  const Eigen::Vector3d& position() const { return pos_; }
  Eigen::Vector2d chain_error() const { return x_.head<2>(); }  // d, m
  Eigen::Vector2d bias(std::size_t side) const { return x_.segment<2>(2 + 2 * side); }  // b_k, m
  double scale_error() const { return x_(6); }  // s

 private:
  FootAnchoringParams params_;
  bool started_ = false;
  double t_prev_ = 0.0;
  Eigen::Matrix2d R_heading0_ = Eigen::Matrix2d::Identity();  // the rotation by the first frame's heading
  static constexpr int kN = 9;
  std::array<Eigen::Vector2d, 2> p_ins0_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  Eigen::Matrix<double, kN, 1> x_ = Eigen::Matrix<double, kN, 1>::Zero();
  Eigen::Matrix<double, kN, kN> P_ = Eigen::Matrix<double, kN, kN>::Zero();
  Eigen::Vector2d p_chain_prev_ = Eigen::Vector2d::Zero();
  std::array<std::uint32_t, 2> epoch_{};
  std::array<bool, 2> was_standing_{};
  std::array<double, 2> stance_t0_{};  // when each foot's current stance began, s
  std::array<bool, 2> landed_rebased_{};  // ... and whether its strapdown was re-based at its start
  std::array<Eigen::Vector2d, 2> rebase_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  Eigen::Vector3d pos_ = Eigen::Vector3d::Zero();
};

}  // namespace mmocap::displacement
