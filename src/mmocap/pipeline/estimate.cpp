#include "mmocap/pipeline/estimate.hpp"

#include <algorithm>
#include <memory>
#include <string>

#include "mmocap/core/error.hpp"
#include "mmocap/pipeline/streaming_estimator.hpp"

namespace mmocap::pipeline {

namespace {

// How far the root is below its standing height: the gait detector's standing height minus the root's height
// above the lower contact point.
double depth_below_standing(const FrameOutput& f, const gait::GaitPatternDetector& gait) {
  return gait.stand_height_m() + std::min(f.pose.leg(Side::left).contact.z(), f.pose.leg(Side::right).contact.z());
}

// The offline part of the gait labels: a squat is the whole way down and up (gait::label_squats), each flight's
// countermovement is push-off (gait::label_countermovements).
void relabel_offline(EstimatePair& out, const std::vector<double>& depth_m) {
  gait::label_squats(depth_m, out.paper.phase);
  gait::label_countermovements(out.paper.time_s, depth_m, out.paper.phase);
  out.int_baseline.phase = out.paper.phase;
}

}  // namespace

std::array<Eigen::Quaterniond, kSegmentCount> require_mountings(const Body& body, const std::string& source) {
  std::array<Eigen::Quaterniond, kSegmentCount> q_BS;
  for (Segment seg : kSegments) {
    const auto& m = body.sensor(seg).q_BS;
    if (!m) {
      throw InputError(source + ": sensors." + std::string(name(seg)) +
                       ".q_segment_sensor: missing; the estimate needs every sensor's mounting q_BS (w, x, y, z)");
    }
    q_BS[index(seg)] = m->normalized();
  }
  return q_BS;
}

EstimatePair estimate_both_with_orientations(const Recording& rec, const Body& body,
                                             const std::vector<kinematics::Orientations>& q_WB,
                                             const EstimateOptions& options) {
  const auto series = require_body_sensors(rec);
  if (q_WB.size() != rec.size()) {
    throw InputError(rec.source + ": " + std::to_string(rec.size()) + " samples but " +
                     std::to_string(q_WB.size()) + " orientations");
  }
  const auto q_BS = require_mountings(body, "body");
  auto pipe = std::make_unique<Pipeline>(body, q_BS, options.params);
  EstimatePair out;
  for (Trajectory* t : {&out.paper, &out.int_baseline}) {
    t->time_s = rec.time_s;
    t->p_W_root.resize(rec.size());
    t->phase.resize(rec.size());
    t->support.resize(rec.size());
    if (options.write_orientations) {
      for (auto& q : t->q_WB) q.resize(rec.size());
    }
  }
  std::array<const ImuSample*, kSegmentCount> imu{};
  std::vector<double> depth(rec.size(), kNaN);
  for (std::size_t i = 0; i < rec.size(); ++i) {
    for (std::size_t s = 0; s < kSegmentCount; ++s) imu[s] = &series[s]->samples[i];
    const FrameOutput& f = pipe->update(rec.time_s[i], q_WB[i], imu);
    depth[i] = depth_below_standing(f, pipe->gait_detector());
    out.paper.p_W_root[i] = f.p_W_root;
    out.int_baseline.p_W_root[i] = f.p_W_root_int;
    out.paper.phase[i] = out.int_baseline.phase[i] = f.phase;
    out.paper.support[i] = out.int_baseline.support[i] = f.support;
    if (options.write_orientations) {
      for (std::size_t s = 0; s < kSegmentCount; ++s) out.paper.q_WB[s][i] = out.int_baseline.q_WB[s][i] = q_WB[i][s];
    }
  }
  relabel_offline(out, depth);
  return out;
}

Trajectory estimate_with_orientations(const Recording& rec, const Body& body,
                                      const std::vector<kinematics::Orientations>& q_WB,
                                      const EstimateOptions& options) {
  EstimatePair both = estimate_both_with_orientations(rec, body, q_WB, options);
  return options.method == Method::paper ? std::move(both.paper) : std::move(both.int_baseline);
}

std::vector<kinematics::Orientations> calc_orientations_W(
    const std::array<std::vector<Eigen::Quaterniond>, kSegmentCount>& q_ES,
    const std::array<Eigen::Quaterniond, kSegmentCount>& q_BS) {
  const std::size_t n = q_ES[0].size();
  std::vector<kinematics::Orientations> out(n);
  std::size_t first = n;
  for (std::size_t i = 0; i < n && first == n; ++i) {
    bool all = true;
    for (const auto& q : q_ES) all = all && q[i].coeffs().allFinite();
    if (all) first = i;
  }
  if (first == n) return {};
  const Eigen::Quaterniond q_WE = kinematics::calc_heading_W_from_E(
      q_ES[index(Segment::pelvis)][first] * q_BS[index(Segment::pelvis)].conjugate());
  std::array<Eigen::Quaterniond, kSegmentCount> frame;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      const Eigen::Quaterniond& q = q_ES[s][i < first ? first : i];
      if (q.coeffs().allFinite()) frame[s] = q;  // else the last one is held
    }
    kinematics::calc_segment_orientations(frame, q_BS, q_WE, out[i]);
  }
  return out;
}

EstimatePair estimate_both(const Recording& rec, const Body& body, const EstimateOptions& options) {
  const auto series = require_body_sensors(rec);
  const auto q_BS = require_mountings(body, "body");
  if (options.smooth_orientation || options.orientation.filter != FilterKind::ckf) {
    std::array<std::vector<Eigen::Quaterniond>, kSegmentCount> q_ES;
    OrientationConfig cfg = options.orientation;
    cfg.offline = options.smooth_orientation;
    for (std::size_t s = 0; s < kSegmentCount; ++s) q_ES[s] = estimate_orientation(rec.time_s, series[s]->samples, cfg);
    const auto q_WB = calc_orientations_W(q_ES, q_BS);
    if (q_WB.empty()) throw InputError(rec.source + ": no sample gives every sensor an orientation");
    return estimate_both_with_orientations(rec, body, q_WB, options);
  }
  auto est = std::make_unique<StreamingEstimator>(body, q_BS, options.params, options.orientation.ckf,
                                                  options.orientation.use_mag);
  EstimatePair out;
  for (Trajectory* t : {&out.paper, &out.int_baseline}) {
    t->time_s = rec.time_s;
    t->p_W_root.assign(rec.size(), Eigen::Vector3d::Zero());
    t->phase.assign(rec.size(), Phase::stand);
    t->support.assign(rec.size(), Support::both);
    if (options.write_orientations) {
      for (auto& q : t->q_WB) q.assign(rec.size(), Eigen::Quaterniond::Identity());
    }
  }
  std::array<const ImuSample*, kSegmentCount> imu{};
  std::vector<double> depth(rec.size(), kNaN);
  std::size_t first = rec.size();
  for (std::size_t i = 0; i < rec.size(); ++i) {
    for (std::size_t s = 0; s < kSegmentCount; ++s) imu[s] = &series[s]->samples[i];
    const FrameOutput* f = est->update(rec.time_s[i], imu);
    if (!f) continue;
    depth[i] = depth_below_standing(*f, est->pipeline().gait_detector());
    first = std::min(first, i);
    out.paper.p_W_root[i] = f->p_W_root;
    out.int_baseline.p_W_root[i] = f->p_W_root_int;
    out.paper.phase[i] = out.int_baseline.phase[i] = f->phase;
    out.paper.support[i] = out.int_baseline.support[i] = f->support;
    if (options.write_orientations) {
      for (std::size_t s = 0; s < kSegmentCount; ++s) out.paper.q_WB[s][i] = out.int_baseline.q_WB[s][i] = est->q_WB()[s];
    }
  }
  if (first == rec.size()) throw InputError(rec.source + ": no sample gives every sensor an orientation");
  relabel_offline(out, depth);
  if (options.write_orientations) {
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      for (std::size_t i = 0; i < first; ++i) out.paper.q_WB[s][i] = out.int_baseline.q_WB[s][i] = out.paper.q_WB[s][first];
    }
  }
  return out;
}

Trajectory estimate(const Recording& rec, const Body& body, const EstimateOptions& options) {
  EstimatePair both = estimate_both(rec, body, options);
  return options.method == Method::paper ? std::move(both.paper) : std::move(both.int_baseline);
}

}  // namespace mmocap::pipeline
