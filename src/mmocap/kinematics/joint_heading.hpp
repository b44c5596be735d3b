#pragma once
// Each sensor's heading checked against its neighbours' through the joints they share (not in the paper;
// docs/METHOD.md, "Body kinematics"). Streaming, no allocation.
//
// Why: the per-sensor heading reference (HeadingReference::per_sensor) turns each sensor's earth frame so that
// its segment faces +X at the calibration pose. That needs the body file's segment frames to face forward there.
// Where they do not (frames built from a clip's joints, whose knee plane flips with a straight or hyperextended
// knee; a leg whose x was defined backwards), a thigh or shank that is turned by 180 degrees is swung the wrong
// way round the vertical, and a backward walk comes out forward. The assumption cannot be checked at the pose
// itself, but the first steps check it: a joint centre is one point of two segments, so its acceleration from
// either sensor (f_S + alpha x r + omega x (omega x r), r the sensor -> joint vector, in S) must be the same in W.
// alpha is the central difference of the rates either side of a frame, so each frame's accelerations are formed
// one frame later (a backward difference lags by half a sample, enough to flip alpha x r's sum where a segment's
// angular acceleration builds up within a few samples).
// Only the headings of the two earth frames are free, and the horizontal parts of the two accelerations fix their
// difference: with z_P, z_C the horizontal accelerations of the joint from parent and child as complex numbers,
//     delta = arg sum z_P conj(z_C) dt
// turns the child's earth frame onto the parent's (least squares), and |sum z_P conj(z_C)| / sum |z_P||z_C|
// (the coherence, 1 when the two agree up to a turn) says whether the sum means anything. The joints are the
// hips (pelvis -> thigh), knees (thigh -> shank) and ankles (shank -> foot); the pelvis keeps its heading (it
// defines W). Both accelerations are high-passed first: a filter's tilt error reads as a constant horizontal
// specific force (0.17 m/s^2 per degree) that standing would otherwise add to the sum.
//
// Each joint decides once, when its evidence (sum |z_P||z_C| dt) has reached min_evidence with the coherence at
// min_coherence or more: if the child's frame is more than max_agree_rad from the parent's, the assumption failed
// there and the child (and every segment below it) is turned by delta; otherwise the assumption stands and
// nothing changes. The sums are kept in the calibration-pose frames, so a correction higher up the leg does not
// feed back into them.
// Rates more than 0.1 s apart resolve no angular acceleration: below 10 Hz (or across a row gap) nothing counts.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <complex>

#include "mmocap/core/body.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/core/segment.hpp"

namespace mmocap::kinematics {

struct JointHeadingParams {
  double highpass_s = 0.5;         // time constant of the high-pass on each joint acceleration, s
  double min_knee_rad = 0.35;       // the hip's check reads knees bent by more than this, rad (20 deg)
  double min_bend_evidence_s = 0.05;  // sum |sin(knee angle)| dt the hip's check needs before it decides, s
  double min_product_m2ps4 = 0.25;  // a sample counts only where |z_P||z_C| reaches this, m^2/s^4
  // ... and only where each sensor's alpha x r is resolved: |r| half the difference of the two one-sided
  // differences of its rates at most this fraction of the joint's (high-passed) horizontal acceleration from it
  // (beyond 1 the sample may point anywhere; 0.25 left out so much of the hips' weak evidence that a right hip
  // decided 0.6 s late and turned legs walked 0.4 m off)
  double max_unsure = 1.0;
  double min_evidence = 0.05;      // sum |z_P||z_C| dt a joint needs before it decides, m^2/s^3
  double min_coherence = 0.6;      // ... and this coherence (0..1)
  // A child within this of its parent's frame keeps its heading, rad (90 deg); pi or more: the check is off.
  double max_agree_rad = 1.5708;
};

class JointHeadingCheck {
 public:
  // q_BS: each sensor's mounting; the sensor positions and lengths come from the body.
  JointHeadingCheck(const Body& body, const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
                    const JointHeadingParams& params = {});

  // One frame: each sensor's orientation in W by the calibration-pose headings (uncorrected), its sample, and
  // the time since the previous frame (s; ignored at the first). Returns true when a correction was decided at
  // this frame (from the accelerations of the previous one; the hips' knee-bend test reads this one).
  bool update(double dt, const std::array<Eigen::Quaterniond, kSegmentCount>& q_WS,
              const std::array<const ImuSample*, kSegmentCount>& imu);

  // The turn about W's z to apply to each sensor's earth frame, rad (0 until a joint has found a failure).
  const std::array<double, kSegmentCount>& correction_rad() const { return correction_; }
  // Per joint (left hip, knee, ankle, then right), the child's frame relative to the parent's so far, rad, and
  // the coherence; for reports and tests.
  static constexpr std::size_t kJoints = 6;
  double joint_delta_rad(std::size_t j) const { return std::arg(sum_[j]); }
  double joint_coherence(std::size_t j) const { return norm_[j] > 0 ? std::abs(sum_[j]) / norm_[j] : 0.0; }
  double joint_evidence(std::size_t j) const { return norm_[j]; }
  bool decided(std::size_t j) const { return decided_[j]; }

 private:
  struct Joint {
    Segment parent, child;
    Eigen::Vector3d r_S_parent;  // parent sensor -> joint, in the parent sensor's frame, m
    Eigen::Vector3d r_S_child;   // child sensor -> joint, in the child sensor's frame, m
  };
  bool update_hip(std::size_t j, double dt, const std::array<Eigen::Quaterniond, kSegmentCount>& q_WS,
                  const std::array<bool, kSegmentCount>& ok);

  JointHeadingParams p_;
  std::array<Joint, kJoints> joints_;
  std::array<Eigen::Vector3d, kSegmentCount> z_S_{};  // each segment's z in its sensor's frame
  Eigen::Vector3d y_S_pelvis_ = Eigen::Vector3d::UnitY();  // the pelvis' y (left) in its sensor's frame
  bool started_ = false;
  // The previous frame (whose accelerations this frame's rates complete) and the rates of the one before it.
  std::array<Eigen::Quaterniond, kSegmentCount> q_WS_prev_{};
  std::array<Eigen::Vector3d, kSegmentCount> acc_prev_S_{}, gyr_prev_S_{}, gyr_prev2_S_{};  // m/s^2, rad/s
  std::array<bool, kSegmentCount> ok_prev_{}, ok_prev2_{};  // the sensor had a sample there
  bool prev_linked_ = false;  // the previous frame followed the one before it (dt_prev_ > 0)
  double dt_prev_ = 0.0;      // time from the frame before the previous one to the previous one, s
  std::array<bool, kJoints> lp_started_{};          // the joint's low-passes have had their first input
  std::array<std::array<Eigen::Vector2d, 2>, kJoints> lp_{};  // low-passes of parent and child (high-pass state)
  std::array<double, 2> bend_sum_{}, bend_norm_{};  // the hips' knee-bend test, per side: sum b dt, sum |b| dt
  std::array<std::complex<double>, kJoints> sum_{};
  std::array<double, kJoints> norm_{};
  std::array<bool, kJoints> decided_{};
  std::array<double, kJoints> applied_{};  // each joint's decided turn of the child relative to the parent, rad
  std::array<double, kSegmentCount> correction_{};
};

}  // namespace mmocap::kinematics
