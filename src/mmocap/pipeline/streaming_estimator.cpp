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
    : q_BS_(q_BS), heading_(params.heading), filters_(make_filters(ckf, use_mag)), pipeline_(body, q_BS, params) {}

const FrameOutput* StreamingEstimator::update(double time_s, const std::array<const ImuSample*, kSegmentCount>& imu) {
  const double dt = started_ ? time_s - t_prev_ : 0.0;
  started_ = true;
  t_prev_ = time_s;
  bool all = true;
  for (std::size_t s = 0; s < kSegmentCount; ++s) {
    filters_[s].update(*imu[s], dt);
    all = all && filters_[s].initialised();
    q_ES_[s] = filters_[s].q_ES();
  }
  if (!all) return nullptr;
  if (!q_WE_) {
    q_WE_ = kinematics::calc_headings_W_from_E(q_ES_, q_BS_, heading_);
  }
  kinematics::calc_segment_orientations(q_ES_, q_BS_, *q_WE_, q_WB_);
  return &pipeline_.update(time_s, q_WB_, imu);
}

}  // namespace mmocap::pipeline
