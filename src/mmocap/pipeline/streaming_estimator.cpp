#include "mmocap/pipeline/streaming_estimator.hpp"

#include <cmath>
#include <fmt/format.h>

#include "mmocap/core/error.hpp"

namespace mmocap::pipeline {

namespace {
std::array<CkfFilter, kSegmentCount> make_filters(const CkfParams& ckf, bool use_mag) {
  return {CkfFilter(ckf, EarthFrame::nwu, use_mag), CkfFilter(ckf, EarthFrame::nwu, use_mag),
          CkfFilter(ckf, EarthFrame::nwu, use_mag), CkfFilter(ckf, EarthFrame::nwu, use_mag),
          CkfFilter(ckf, EarthFrame::nwu, use_mag), CkfFilter(ckf, EarthFrame::nwu, use_mag),
          CkfFilter(ckf, EarthFrame::nwu, use_mag)};
}

// The sample a missing sensor stands for: a dropped one (NaN everywhere), as a recording's dropped row.
const ImuSample kDropped{};

// The attitude standard deviation a filter restarts with after a gap (per axis): what the neighbours' last
// relative rotation may be off by after a few strides (the ankle turns by about 0.3 rad in a stride), rad.
constexpr double kRestartSigma_rad = 0.2;
// ... and after the realignment that follows (GapBridge::realigned()), rad.
constexpr double kRealignedSigma_rad = 0.1;
}  // namespace

StreamingEstimator::StreamingEstimator(const Body& body, const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS,
                                       const PipelineParams& params, const CkfParams& ckf, bool use_mag)
    : body_(body), params_(params), ckf_(ckf), use_mag_(use_mag), q_BS_(q_BS), heading_(params.heading),
      filters_(make_filters(ckf, use_mag)), pipeline_(std::make_unique<Pipeline>(body, q_BS, params)),
      heading_check_(body, q_BS, params.joint_heading), acc_compensation_(params.acc_compensation),
      gaps_(ckf) {
  for (Segment seg : kSegments) p_B_sensor_[index(seg)] = sensor_position(body, seg);
}

void StreamingEstimator::reset() { *this = StreamingEstimator(body_, q_BS_, params_, ckf_, use_mag_); }

std::array<SensorDiagnostics, kSegmentCount> StreamingEstimator::diagnostics() const {
  std::array<SensorDiagnostics, kSegmentCount> out;
  for (std::size_t s = 0; s < kSegmentCount; ++s) {
    const CkfState& st = filters_[s].state();
    out[s] = {st.initialised, st.b_S, st.rest, st.mag_disturbed, st.mag_ref_norm > 0, dropped_[s]};
  }
  return out;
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

const FrameOutput* StreamingEstimator::update(double time_s, const std::array<const ImuSample*, kSegmentCount>& in) {
  if (!std::isfinite(time_s)) {
    throw InputError(fmt::format("StreamingEstimator::update: frame time {} s is not finite", time_s));
  }
  if (started_ && !(time_s > t_prev_)) {
    throw InputError(fmt::format("StreamingEstimator::update: frame time {} s is not after the previous frame's {} s "
                                 "(time must increase)", time_s, t_prev_));
  }
  std::array<const ImuSample*, kSegmentCount> imu;
  std::array<bool, kSegmentCount> measured;
  for (std::size_t s = 0; s < kSegmentCount; ++s) {
    imu[s] = in[s] ? in[s] : &kDropped;
    measured[s] = imu[s]->has_inertial();
    if (!measured[s]) ++dropped_[s];
  }
  gaps_.update(time_s, measured);
  const double dt = started_ ? time_s - t_prev_ : 0.0;
  started_ = true;
  t_prev_ = time_s;
  ++frames_;
  bool all = true;
  if (acc_compensation_) compensate(imu);
  for (std::size_t s = 0; s < kSegmentCount; ++s) {
    if (params_.bridge_gaps && gaps_.gap_ended()[s] && q_WE_ && GapBridge::restarts_filter(kSegments[s])) {
      // The first sample after a gap the filter did not integrate through: its attitude restarts from the
      // orientation the neighbours carried the segment with (last frame's q_WB), not from the gap's start.
      filters_[s].restart_attitude((*q_WE_)[s].conjugate() * q_WB_[s] * q_BS_[s], kRestartSigma_rad);
    }
    filters_[s].update(acc_compensation_ ? comp_[s] : *imu[s], dt);
    all = all && filters_[s].initialised();
    // The filters run in NWU (make_filters), so q_ES is their q_NS: q_ES() would multiply it by the identity.
    q_ES_[s] = filters_[s].state().q_NS;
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
  if (params_.bridge_gaps) {
    bridge_.update(gaps_, q_WB_);
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      if (bridge_.realigned()[s]) {
        filters_[s].restart_attitude((*q_WE_)[s].conjugate() * q_WB_[s] * q_BS_[s], kRealignedSigma_rad);
      }
    }
  }
  const FrameOutput& f = pipeline_->update(time_s, q_WB_, imu, gaps_, turned);
  if (acc_compensation_) push_sensor_positions(time_s, f);
  return &f;
}

}  // namespace mmocap::pipeline
