#include "mmocap/pipeline/gap_bridge.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace mmocap::pipeline {

namespace {

// The segment a thigh, shank or foot hangs from.
Segment parent(Segment seg) {
  for (Side s : kSides) {
    if (seg == thigh(s)) return Segment::pelvis;
    if (seg == shank(s)) return thigh(s);
    if (seg == foot(s)) return shank(s);
  }
  return Segment::pelvis;
}

std::string how_bridged(Segment seg) {
  if (seg == Segment::pelvis) {
    return "orientation from the thighs (their mean relative rotation to the pelvis), realigned on them after the "
           "gap";
  }
  if (is_foot(seg)) {
    return fmt::format("orientation from {} (the last {} -> {} rotation), position from the chain, support judged by "
                       "{}; its strapdown restarts from the chain after the gap",
                       name(parent(seg)), name(parent(seg)), name(seg), name(parent(seg)));
  }
  return fmt::format("orientation from {} (their mean {} -> {} rotation), position from the chain, realigned on {} "
                     "after the gap", name(parent(seg)), name(parent(seg)), name(seg), name(parent(seg)));
}

}  // namespace

bool GapBridge::predict(Segment seg, const std::array<bool, kSegmentCount>& usable,
                        const kinematics::Orientations& q_WB, Eigen::Quaterniond& q) const {
  if (seg != Segment::pelvis) {
    const std::size_t c = index(seg);
    if (!known_[c] || !usable[index(parent(seg))]) return false;
    q = q_WB[index(parent(seg))] * q_parent_child_[c];
    return true;
  }
  int n = 0;
  for (Side s : kSides) {
    const std::size_t t = index(thigh(s));
    if (!usable[t] || !known_[t]) continue;
    const Eigen::Quaterniond from_thigh = q_WB[t] * q_parent_child_[t].conjugate();
    q = n == 0 ? from_thigh : q.slerp(0.5, from_thigh);  // half way between the two
    ++n;
  }
  return n > 0;
}

void GapBridge::update(const GapTracker& gaps, kinematics::Orientations& q_WB) {
  const double time_s = gaps.time_s();
  const std::array<bool, kSegmentCount>& measured = gaps.measured();
  const double dt = started_ ? time_s - t_prev_ : 0.0;
  const double k = std::min(1.0, dt / params_.mean_time_constant_s);
  // A segment is trusted (to learn from, to carry others) when measured and not realigning.
  std::array<bool, kSegmentCount> trusted{};
  for (std::size_t s = 0; s < kSegmentCount; ++s) {
    realigned_[s] = false;
    if (started_ && gaps.gap_ended()[s]) {
      realigning_[s] = true;  // the first sample after a gap
      realign_until_[s] = time_s + params_.realign_window_s;
      realign_sum_[s].setZero();
    }
    trusted[s] = measured[s] && !realigning_[s];
  }
  // Bridge the missing segments, parent first; a bridged segment carries its children.
  std::array<bool, kSegmentCount> usable = trusted;
  for (Segment seg : kSegments) {
    const std::size_t s = index(seg);
    if (measured[s]) continue;
    Eigen::Quaterniond q;
    if (predict(seg, usable, q_WB, q)) {
      q_WB[s] = q.normalized();
      usable[s] = true;
    }
  }
  // Realign the segments whose window runs, against what their (trusted) neighbours predict.
  for (Segment seg : kSegments) {
    const std::size_t s = index(seg);
    if (!realigning_[s]) continue;
    if (!restarts_filter(seg)) {  // a foot: its filter goes on from the attitude it held
      realigning_[s] = false;
      continue;
    }
    Eigen::Quaterniond pred;
    if (!measured[s] || !predict(seg, trusted, q_WB, pred)) {
      realigning_[s] = false;  // the neighbours are gone too: the filter stays as it is
      continue;
    }
    Eigen::Vector4d d = (q_WB[s] * pred.conjugate()).coeffs();
    if (!realign_sum_[s].isZero(0.0) && d.dot(realign_sum_[s]) < 0) d = -d;
    realign_sum_[s] += d;
    if (time_s + 1e-9 < realign_until_[s]) continue;
    const Eigen::Quaterniond L = Eigen::Quaterniond(realign_sum_[s]).normalized();
    q_WB[s] = (L.conjugate() * q_WB[s]).normalized();
    realigning_[s] = false;
    realigned_[s] = true;
  }
  // Learn the mean relative rotations where both segments are trusted.
  for (Segment seg : kSegments) {
    if (seg == Segment::pelvis) continue;
    const std::size_t c = index(seg);
    const std::size_t p = index(parent(seg));
    if (!trusted[c] || !trusted[p]) continue;
    Eigen::Quaterniond r = q_WB[p].conjugate() * q_WB[c];
    if (!known_[c] || is_foot(seg)) {  // a foot: the last relative rotation (see the header)
      q_parent_child_[c] = r;
      known_[c] = true;
      continue;
    }
    if (r.coeffs().dot(q_parent_child_[c].coeffs()) < 0) r.coeffs() = -r.coeffs();
    q_parent_child_[c].coeffs() += k * (r.coeffs() - q_parent_child_[c].coeffs());
    q_parent_child_[c].normalize();
  }
  started_ = true;
  t_prev_ = time_s;
}

std::vector<std::string> gap_bridge_notes(const Recording& rec, double min_gap_s) {
  constexpr std::size_t kMaxPerSensor = 3;
  std::vector<std::string> out;
  const double step = median_time_step(rec.time_s);
  for (Segment seg : kSegments) {
    const SensorSeries* series = rec.find(name(seg));
    if (series == nullptr) continue;
    std::size_t count = 0;
    std::size_t last_valid = rec.size();  // none yet
    for (std::size_t i = 0; i <= rec.size(); ++i) {  // i == size: the end, for a gap that runs to it
      if (i < rec.size() && !series->samples[i].has_inertial()) continue;
      if (last_valid < rec.size() && i > last_valid + 1) {
        // As io/data_quality.hpp measures it: the time between the two valid samples less one step (a gap that
        // runs to the end: to the last sample).
        const double length = i == rec.size() ? rec.time_s.back() - rec.time_s[last_valid]
                                              : rec.time_s[i] - rec.time_s[last_valid] - step;
        if (length > min_gap_s && ++count <= kMaxPerSensor) {
          out.push_back(fmt::format("{}: the {:.2f} s without data from t = {:.2f} s{} is bridged: {}", name(seg),
                                    length, rec.time_s[last_valid], i == rec.size() ? " (to the end)" : "",
                                    how_bridged(seg)));
        }
      }
      last_valid = i;
    }
    if (count > kMaxPerSensor) {
      out.push_back(fmt::format("{}: {} more gaps longer than {:.2f} s bridged the same way", name(seg),
                                count - kMaxPerSensor, min_gap_s));
    }
  }
  return out;
}

}  // namespace mmocap::pipeline
