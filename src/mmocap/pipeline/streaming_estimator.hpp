#pragma once
// The whole method as one streaming step per frame, the seven orientation filters included (Fig. 1 of the
// paper): IMU samples -> q_ES per sensor (CKF) -> q_WB -> Pipeline. No heap allocation per frame.
//
// W is fixed at the first frame at which every filter has an orientation, the calibration pose: each sensor's
// earth frame is turned so that its segment faces +X there (kinematics::calc_headings_W_from_E), and the root's
// displacement is 0 there. Frames before
// that have no estimate (update() returns nullptr).

#include <array>
#include <optional>

#include "mmocap/orientation/ckf.hpp"
#include "mmocap/pipeline/pipeline.hpp"

namespace mmocap::pipeline {

class StreamingEstimator {
 public:
  StreamingEstimator(const Body& body, const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
                     const PipelineParams& params = {}, const CkfParams& ckf = {}, bool use_mag = true);

  // One frame of the seven sensors (kSegments order). nullptr until the filters are all initialised.
  const FrameOutput* update(double time_s, const std::array<const ImuSample*, kSegmentCount>& imu);
  const kinematics::Orientations& q_WB() const { return q_WB_; }

 private:
  std::array<Eigen::Quaterniond, kSegmentCount> q_BS_;
  kinematics::HeadingReference heading_;
  std::array<CkfFilter, kSegmentCount> filters_;
  Pipeline pipeline_;
  std::array<Eigen::Quaterniond, kSegmentCount> q_ES_;
  kinematics::Orientations q_WB_;
  std::optional<std::array<Eigen::Quaterniond, kSegmentCount>> q_WE_;
  bool started_ = false;
  double t_prev_ = 0.0;
};

}  // namespace mmocap::pipeline
