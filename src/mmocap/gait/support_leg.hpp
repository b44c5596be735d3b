#pragma once
// Support-leg detection (paper II.B.2, eqs. 4-7): which foot carries the body, fused from each foot's inertial
// stillness (Sup_i) and from the body chain (Sup_b), with a kinematic gate that the paper does not have.
// Streaming, no allocation.
//
// Choices where the paper is contradictory or vague (docs/METHOD.md, "Support leg"):
//  - Encoding. The paper says Sup_b = 0/1 is left/right, and then that Sup_all > 0.5 selects the left leg;
//    both cannot hold. Here every Sup value is "how much it says left": 1 = left, 0 = right, so eq. 7's rule
//    (> 0.5 -> left) stands as written. The result is a Side, never a bare number.
//  - Eq. 4's acc is the acceleration norm |f| of the current support foot's sensor, and "^0.5" is a square
//    root: theta = sqrt(| |f| - g | / g). Eq. 5 is min(theta, 1), so alpha -> 0 while that foot is still and
//    the inertial vote counts, alpha -> 1 when it moves and the chain's vote counts.
//  - Sup_i is soft: each foot's stillness s = exp(-(dev/sigma_a)^2/2) exp(-(|omega|/sigma_w)^2/2) (the smallest
//    over still_window_s), and Sup_i = s_l / (s_l + s_r) (0.5 when neither is still).
//  - Sup_b: 1 when the left contact point (the lowest sole point, not the ankle) is lower than the right one by
//    more than height_tie_m, 0 for the reverse, 0.5 within it.
//  - The tie Sup_all = 0.5, which the paper settles "randomly", is deterministic: within tie_band of 0.5 the
//    previous support leg is kept (at the first frame: the lower foot, left on an exact tie).
//  - The kinematic gate. "The lower foot" is a few centimetres of evidence, and a tape-measure error of a
//    centimetre per segment is enough to make a swinging foot look lower near heel strike; handing the chain to
//    a swinging foot shortens every step. But the two contact points of a body in double support do not move
//    relative to each other, whatever the lengths: the chain gives that relative motion exactly (the same
//    material sole points differenced, as in the displacement). So
//      * the other foot is *planted* when its contact moved less than planted_move_m relative to the support
//        contact over the last planted_window_s, and it has *swung* once it moved more than swing_move_m there;
//      * a foot that has swung and is planted again has struck the ground: the support passes to it (the
//        foot it leaves will lift off next). This is the hand-over of walking. It has also struck once its
//        relative motion stops falling while within settle_move_m: feet whose soles do not roll as the
//        model's may never come within planted_move_m of each other in a short double support;
//      * while the feet move relative to each other, the support passes only if the other foot is inertially
//        still and the support foot is not (stepping off from standing with the support foot), or if the
//        support foot is thrown: its | |f| - g | stayed above thrown_acc_mps2 (g: eq. 5's alpha is 1, the
//        paper's own rule hands the decision to the chain) over still_window_s, while the other foot's |f| is
//        within foot_band_mps2 of g (it can carry the weight) and the chain has it lower (Sup_b). A foot
//        carrying the body does not accelerate at a g; a support foot that pivots on its ball (a dancer's
//        turn: CMU 131_01's kick) is not inertially still, so stepping off alone does not see that case;
//      * at the first frame after a flight whose contacts differ in height by more than one_foot_landing_m the
//        support passes to the lower foot: the one that has landed (a runner's other foot is far up behind; the
//        gate's swing memory does not reach across a flight). Two feet landing together keep the rule below;
//      * none of these hands the support to a foot whose contact is strike_height_m or more above the support
//        foot's: held up behind in hops on one leg and skipping, it moves with the pelvis, and at the bottom
//        of each push-off's dip it is as planted and as still as the standing foot;
//      * eqs. 4-7 choose between two planted feet at the first frame, after a flight, and after
//        calm_s of standing; they never overturn a heel-strike hand-over.
//  - Double support is reported (Support::both) while the other foot is planted and both feet are inertially
//    still (standing); in walking's brief double support the anchor is reported (the chain is right on either
//    foot, and the planted test lags toe-off by its window). The chain keeps standing on the anchor.

#include <Eigen/Core>
#include <array>

#include "mmocap/core/physics.hpp"
#include "mmocap/core/segment.hpp"
#include "mmocap/core/trajectory.hpp"

namespace mmocap::gait {

struct SupportParams {
  double gravity_mps2 = kGravity_mps2;
  double sigma_acc_mps2 = 1.0;     // stillness falls to 0.6 at this | |f| - g |
  double sigma_gyr_radps = 1.5;    // ... and at this |omega|
  double still_min = 0.1;          // s_l + s_r below this: the inertial vote is neutral (0.5)
  double still_window_s = 0.03;    // stillness is the smallest over this trailing window, s
  double height_tie_m = 0.002;     // contact heights this close are a tie for Sup_b
  double tie_band = 0.02;          // |Sup_all - 0.5| below this keeps the previous leg
  double planted_window_s = 0.05;  // window of the relative contact motion, s
  double planted_move_m = 0.01;    // the other contact moved less than this relative to the support's: planted
  double swing_move_m = 0.03;      // ... more than this: it swings
  double settle_move_m = 0.02;     // a swung foot whose relative motion stopped falling below this has landed
  double still_switch = 0.5;       // stepping off: other foot's stillness above this ...
  double moving_switch = 0.2;      // ... and the support foot's below this
  double calm_s = 0.5;             // both feet planted this long: eqs. 4-7 may choose again, s
  double double_still = 0.6;       // double support is reported when both feet are planted and this still
  double thrown_acc_mps2 = 9.81;   // support foot's | |f| - g | above this over still_window_s: it is thrown ...
  double foot_band_mps2 = 2.5;     // ... and the support passes to a lower other foot with | |f| - g | below this
  double thrown_ratio = 0.5;       // ... or below this fraction of the thrown foot's (a landing foot reads
                                   // 15-25 m/s^2 while it decelerates; 0: foot_band_mps2 alone)
  double one_foot_landing_m = 0.03;  // after a flight, contacts this far apart in height: a landing on the lower foot
  double strike_height_m = 0.05;     // an other foot whose contact is this much higher than the support's has
                                     // not struck the ground, however still it is (a foot held up), m
};

struct SupportInput {
  double time_s = 0.0;
  std::array<double, 2> foot_acc_norm_mps2{};   // |f_S| of each foot's sensor, indexed by Side
  std::array<double, 2> foot_gyr_norm_radps{};  // |omega_S|
  std::array<double, 2> contact_z_m{};          // each foot's lowest sole point relative to the root, W z
  // This frame's motion of the left contact relative to the right one (the same material sole points at both
  // ends of the frame), W, metres: d(c_left - c_right).
  Eigen::Vector3d d_contact_lr_m = Eigen::Vector3d::Zero();
  bool airborne = false;                        // the body is in the air: no foot carries
};

struct SupportOutput {
  Side anchor = Side::left;         // the leg the displacement chain stands on
  Support label = Support::both;    // what is reported: left, right or both (double support)
  double sup_all = 0.5;             // eq. 7, 1 = left
  double alpha = 0.0;               // eq. 5
  bool other_planted = false;
};

class SupportDetector {
 public:
  explicit SupportDetector(const SupportParams& params = {}) : p_(params) {}
  const SupportOutput& update(const SupportInput& in);
  const SupportOutput& output() const { return out_; }

 private:
  static constexpr std::size_t kRing = 64;
  void switch_to(Side s, double t);

  SupportParams p_;
  SupportOutput out_;
  bool started_ = false;
  bool after_flight_ = false;
  bool landed_ = true;  // since the flight, a one-footed touch-down has handed the support to the lower foot
  bool ever_swung_ = false;
  SupportInput last_{};
  std::array<bool, 2> swung_{};
  double planted_since_ = 0.0;
  double last_switch_ = -1e300;
  double last_rel_move_ = 0.0;
  // Trailing windows: stillness per foot, and the relative contact motion.
  std::array<std::array<double, kRing>, 2> still_v_{};
  std::array<std::array<double, kRing>, 2> dev_v_{};  // | |f| - g | per foot
  std::array<Eigen::Vector3d, kRing> rel_d_{};
  std::array<double, kRing> ring_t_{};
  std::size_t n_ = 0;
  std::size_t head_ = 0;
};

// The support leg of eq. 7 with the tie rule: > 0.5 + band -> left, < 0.5 - band -> right, else `previous`.
Side decide_support(double sup_all, Side previous, double tie_band);

// Eqs. 4-5: alpha = min(1, sqrt(| |f| - g | / g)).
double calc_alpha(double acc_norm_mps2, double gravity_mps2);

}  // namespace mmocap::gait
