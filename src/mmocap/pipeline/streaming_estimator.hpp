#pragma once
// The whole method as one streaming step per frame, the seven orientation filters included (Fig. 1 of the
// paper): IMU samples -> q_ES per sensor (CKF) -> q_WB -> Pipeline. No heap allocation per frame.
//
// W is fixed at the first frame at which every filter has an orientation, the calibration pose: each sensor's
// earth frame is turned so that its segment faces +X there (kinematics::calc_headings_W_from_E), and the root's
// displacement is 0 there. Frames before that have no estimate (update() returns nullptr). From then on the joints
// check those headings (kinematics::JointHeadingCheck): a segment the first steps show to be turned from its
// neighbour by more than a quarter turn has its earth frame turned by what the joints say, from that frame on.
//
// With PipelineParams::acc_compensation (off by default; docs/METHOD.md, "Acceleration compensation") each
// filter gets its accelerometer sample minus that sensor's own acceleration as the chain and the displacement
// gave it over the last three frames (rotated into S with the filter's last orientation), so that its
// inclination reference is gravity alone. The pipeline itself always sees the raw samples.
//
// The contract (tests/streaming/ checks every point):
// - Frames: update(time_s, imu) takes one frame; imu[s] is segment s's sample (kSegments order), or nullptr when
//   that sensor has none in this frame. A missing sensor, like a sample whose accelerometer or gyroscope is NaN,
//   is a dropped sample, exactly as a dropped row of a recording: its filter carries the time to its next sample,
//   the pipeline sees NaN for it, and diagnostics()[s].dropped counts it.
// - Time: time_s (s) must be finite and greater than the previous frame's; otherwise update() throws InputError
//   naming both times, and the estimator is unchanged.
// - Result: nullptr until every filter has an orientation; then a pointer to the estimator's own FrameOutput,
//   valid and unchanged until the next update() or reset() or the estimator's destruction (moving the estimator
//   keeps it valid: it lives on the heap). Copy what you keep.
// - reset() returns to the state just after construction: same body, mountings and parameters (it allocates).
// - Movable, not copyable. Construction validates every parameter (InputError naming the first bad one).
// - Cost: no heap allocation in update() (tests count operator new); bench/pipeline.cpp times it.
// - Same answer: pipeline::estimate() (pipeline/estimate.hpp) runs this class over a recording and then only
//   relabels phases over the whole recording (short flights, squats, countermovements); its positions, support
//   and orientations are this class's frames to the bit (tested).
// - Gaps (PipelineParams::bridge_gaps, on by default): a sensor without a valid sample has its segment's
//   orientation carried by its neighbours (pipeline/gap_bridge.hpp) instead of its filter's held attitude; after
//   a gap longer than the filter's max_step a thigh's, shank's or the pelvis' filter restarts from that bridged
//   orientation (a foot's goes on from its held attitude).

#include <array>
#include <cstddef>
#include <memory>
#include <optional>

#include "mmocap/core/body.hpp"
#include "mmocap/kinematics/joint_heading.hpp"
#include "mmocap/orientation/ckf.hpp"
#include "mmocap/pipeline/gap_bridge.hpp"
#include "mmocap/pipeline/pipeline.hpp"

namespace mmocap::pipeline {

// What one sensor's orientation filter knows about its sensor, for a live display or a log.
struct SensorDiagnostics {
  bool initialised = false;                          // the filter has an orientation
  Eigen::Vector3d gyro_bias_S = Eigen::Vector3d::Zero();  // its estimate of the gyroscope bias, in S, rad/s
  bool rest = false;           // the sensor is at rest (the bias is learnt from it; CkfParams rest_*)
  bool mag_disturbed = false;  // the field differs from the learnt reference: the heading runs on the gyroscope
  bool mag_reference = false;  // a reference field has been learnt
  std::size_t dropped = 0;     // frames without a usable sample (nullptr, or NaN accelerometer or gyroscope)
};

class StreamingEstimator {
 public:
  StreamingEstimator(const Body& body, const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
                     const PipelineParams& params = {}, const CkfParams& ckf = body_worn_ckf_params(),
                     bool use_mag = true);
  StreamingEstimator(StreamingEstimator&&) noexcept = default;
  StreamingEstimator& operator=(StreamingEstimator&&) noexcept = default;
  StreamingEstimator(const StreamingEstimator&) = delete;
  StreamingEstimator& operator=(const StreamingEstimator&) = delete;

  // One frame of the seven sensors (kSegments order; nullptr: none this frame). nullptr until the filters are
  // all initialised. See the contract above for time, dropped samples and the result's lifetime.
  const FrameOutput* update(double time_s, const std::array<const ImuSample*, kSegmentCount>& imu);
  // Back to the state just after construction.
  void reset();

  const kinematics::Orientations& q_WB() const { return q_WB_; }
  const Pipeline& pipeline() const { return *pipeline_; }
  const kinematics::JointHeadingCheck& heading_check() const { return heading_check_; }
  std::size_t frames() const { return frames_; }  // update() calls accepted since construction or reset()
  std::array<SensorDiagnostics, kSegmentCount> diagnostics() const;

 private:
  void compensate(const std::array<const ImuSample*, kSegmentCount>& imu);
  void push_sensor_positions(double time_s, const FrameOutput& f);

  // What reset() rebuilds from.
  Body body_;
  PipelineParams params_;
  CkfParams ckf_;
  bool use_mag_ = true;

  std::array<Eigen::Quaterniond, kSegmentCount> q_BS_;
  kinematics::HeadingReference heading_;
  std::array<CkfFilter, kSegmentCount> filters_;
  std::unique_ptr<Pipeline> pipeline_;  // on the heap: it points into itself, and the estimator moves
  std::array<Eigen::Quaterniond, kSegmentCount> q_ES_;
  kinematics::Orientations q_WB_;
  std::optional<std::array<Eigen::Quaterniond, kSegmentCount>> q_WE_;
  std::array<Eigen::Quaterniond, kSegmentCount> q_WE_pose_;  // by the calibration pose alone
  kinematics::JointHeadingCheck heading_check_;
  std::array<Eigen::Quaterniond, kSegmentCount> q_WS_pose_;  // this frame's q_WS by the calibration pose
  bool started_ = false;
  double t_prev_ = 0.0;
  std::size_t frames_ = 0;
  std::array<std::size_t, kSegmentCount> dropped_{};
  bool acc_compensation_ = false;
  std::array<Eigen::Vector3d, kSegmentCount> p_B_sensor_;     // each sensor in its segment frame, m
  std::array<ImuSample, kSegmentCount> comp_;                 // this frame's samples as the filters get them
  // The last three frames' sensor positions in W from the chain (oldest first), m, and their times, s.
  std::array<std::array<Eigen::Vector3d, kSegmentCount>, 3> hist_p_{};
  std::array<double, 3> hist_t_{};
  std::size_t hist_n_ = 0;
  GapTracker gaps_;  // which sensors are in a gap: for the filters' restarts, the bridge and the pipeline
  GapBridge bridge_;
};

}  // namespace mmocap::pipeline
