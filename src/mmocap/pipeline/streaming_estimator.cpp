#include "mmocap/pipeline/streaming_estimator.hpp"

namespace mmocap::pipeline {

namespace {
std::array<CkfFilter, kSegmentCount> make_filters(const CkfParams& ckf, bool use_mag) {
  return {CkfFilter(ckf, EarthFrame::nwu, use_mag), CkfFilter(ckf, EarthFrame::nwu, use_mag),
          CkfFilter(ckf, EarthFrame::nwu, use_mag), CkfFilter(ckf, EarthFrame::nwu, use_mag),
          CkfFilter(ckf, EarthFrame::nwu, use_mag), CkfFilter(ckf, EarthFrame::nwu, use_mag),
          CkfFilter(ckf, EarthFrame::nwu, use_mag)};
}
}  // namespace

StreamingEstimator::StreamingEstimator(const Body& body, const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
                                       const PipelineParams& params, const CkfParams& ckf, bool use_mag)
    : q_BS_(q_BS), heading_(params.heading), filters_(make_filters(ckf, use_mag)), pipeline_(body, q_BS, params),
      heading_check_(body, q_BS, params.joint_heading), acc_compensation_(params.acc_compensation) {
  for (Segment seg : kSegments) p_B_sensor_[index(seg)] = sensor_position(body, seg);
}

void StreamingEstimator::compensate(const std::array<const ImuSample*, kSegmentCount>& imu) {
  for (std::size_t s = 0; s < kSegmentCount; ++s) comp_[s] = *imu[s];
  if (hist_n_ < 3 || !q_WE_) return;
  const double h1 = hist_t_[1] - hist_t_[0];
  const double h2 = hist_t_[2] - hist_t_[1];
  if (!(h1 > 0) || !(h2 > 0)) return;
  for (std::size_t s = 0; s < kSegmentCount; ++s) {
    const Eigen::Quaterniond q_EW = (*q_WE_)[s].conjugate();
    // The sensor point's acceleration from the chain: a second difference of its last three positions, so
    // centred one frame back. Smoothing it was measured worse (its lag costs more than its noise).
    const Eigen::Vector3d a_W =
        2.0 * ((hist_p_[2][s] - hist_p_[1][s]) / h2 - (hist_p_[1][s] - hist_p_[0][s]) / h1) / (h1 + h2);
    if (!a_W.allFinite() || !comp_[s].acc_S.allFinite()) continue;
    comp_[s].acc_S -= q_ES_[s].conjugate() * (q_EW * a_W);  // f_S = R_SE (a_E - g_E): what remains is gravity
  }
}

void StreamingEstimator::push_sensor_positions(double time_s, const FrameOutput& f) {
  hist_t_[0] = hist_t_[1];
  hist_t_[1] = hist_t_[2];
  hist_p_[0] = hist_p_[1];
  hist_p_[1] = hist_p_[2];
  hist_t_[2] = time_s;
  for (Segment seg : kSegments) {
    hist_p_[2][index(seg)] = f.p_W_root + kinematics::calc_segment_point(f.pose, q_WB_, seg, p_B_sensor_[index(seg)]);
  }
  if (hist_n_ < 3) ++hist_n_;
}

const FrameOutput* StreamingEstimator::update(double time_s, const std::array<const ImuSample*, kSegmentCount>& imu) {
  const double dt = started_ ? time_s - t_prev_ : 0.0;
  started_ = true;
  t_prev_ = time_s;
  bool all = true;
  if (acc_compensation_) compensate(imu);
  for (std::size_t s = 0; s < kSegmentCount; ++s) {
    filters_[s].update(acc_compensation_ ? comp_[s] : *imu[s], dt);
    all = all && filters_[s].initialised();
    q_ES_[s] = filters_[s].q_ES();
  }
  if (!all) return nullptr;
  if (!q_WE_) {
    q_WE_pose_ = kinematics::calc_headings_W_from_E(q_ES_, q_BS_, heading_);
    q_WE_ = q_WE_pose_;
  }
  for (std::size_t s = 0; s < kSegmentCount; ++s) q_WS_pose_[s] = q_WE_pose_[s] * q_ES_[s];
  const bool turned = heading_check_.update(dt, q_WS_pose_, imu);
  if (turned) {
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      const Eigen::AngleAxisd turn(heading_check_.correction_rad()[s], Eigen::Vector3d::UnitZ());
      (*q_WE_)[s] = Eigen::Quaterniond(turn) * q_WE_pose_[s];
    }
  }
  kinematics::calc_segment_orientations(q_ES_, q_BS_, *q_WE_, q_WB_);
  const FrameOutput& f = pipeline_.update(time_s, q_WB_, imu, turned);
  if (acc_compensation_) push_sensor_positions(time_s, f);
  return &f;
}

}  // namespace mmocap::pipeline
