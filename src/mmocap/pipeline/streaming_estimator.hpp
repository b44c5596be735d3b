#pragma once
// The whole method as one streaming step per frame, the seven orientation filters included (Fig. 1 of the
// paper): IMU samples -> q_ES per sensor (CKF) -> q_WB -> Pipeline. No heap allocation per frame.
//
// W is fixed at the first frame at which every filter has an orientation, the calibration pose: each sensor's
// earth frame is turned so that its segment faces +X there (kinematics::calc_headings_W_from_E), and the root's
// displacement is 0 there. Frames before
// that have no estimate (update() returns nullptr). From then on the joints check those headings
// (kinematics::JointHeadingCheck): a segment the first steps show to be turned from its neighbour by more than
// a quarter turn has its earth frame turned by what the joints say, from that frame on.
//
// With PipelineParams::acc_compensation (off by default; docs/METHOD.md, "Acceleration compensation") each
// filter gets its accelerometer sample minus that sensor's own acceleration as the chain and the displacement
// gave it over the last three frames (rotated into S with the filter's last orientation), so that its
// inclination reference is gravity alone. The pipeline itself always sees the raw samples.

#include <array>
#include <optional>

#include "mmocap/kinematics/joint_heading.hpp"
#include "mmocap/orientation/ckf.hpp"
#include "mmocap/pipeline/pipeline.hpp"

namespace mmocap::pipeline {

class StreamingEstimator {
 public:
  StreamingEstimator(const Body& body, const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
                     const PipelineParams& params = {}, const CkfParams& ckf = body_worn_ckf_params(),
                     bool use_mag = true);

  // One frame of the seven sensors (kSegments order). nullptr until the filters are all initialised.
  const FrameOutput* update(double time_s, const std::array<const ImuSample*, kSegmentCount>& imu);
  const kinematics::Orientations& q_WB() const { return q_WB_; }
  const Pipeline& pipeline() const { return pipeline_; }
  const kinematics::JointHeadingCheck& heading_check() const { return heading_check_; }

 private:
  void compensate(const std::array<const ImuSample*, kSegmentCount>& imu);
  void push_sensor_positions(double time_s, const FrameOutput& f);

  std::array<Eigen::Quaterniond, kSegmentCount> q_BS_;
  kinematics::HeadingReference heading_;
  std::array<CkfFilter, kSegmentCount> filters_;
  Pipeline pipeline_;
  std::array<Eigen::Quaterniond, kSegmentCount> q_ES_;
  kinematics::Orientations q_WB_;
  std::optional<std::array<Eigen::Quaterniond, kSegmentCount>> q_WE_;
  std::array<Eigen::Quaterniond, kSegmentCount> q_WE_pose_;  // by the calibration pose alone
  kinematics::JointHeadingCheck heading_check_;
  std::array<Eigen::Quaterniond, kSegmentCount> q_WS_pose_;  // this frame's q_WS by the calibration pose
  bool started_ = false;
  double t_prev_ = 0.0;
  bool acc_compensation_ = false;
  std::array<Eigen::Vector3d, kSegmentCount> p_B_sensor_;     // each sensor in its segment frame, m
  std::array<ImuSample, kSegmentCount> comp_;                 // this frame's samples as the filters get them
  // The last three frames' sensor positions in W from the chain (oldest first), m, and their times, s.
  std::array<std::array<Eigen::Vector3d, kSegmentCount>, 3> hist_p_{};
  std::array<double, 3> hist_t_{};
  std::size_t hist_n_ = 0;
};

}  // namespace mmocap::pipeline
