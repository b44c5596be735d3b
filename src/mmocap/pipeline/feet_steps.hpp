#pragma once
// The steps of a foot's estimate over its rows (the strapdown's step at one sample, the landing correction of
// each swing, the sorting of a rolling-rest instant into a zero-velocity update or a stride's end, the move of a
// stride's end to the least speed near it), shared by the feet's whole-recording estimate
// (pipeline/feet_estimate.cpp) and the streamed one (pipeline/feet_stream.cpp) over a small row accessor, so that
// both run the same arithmetic in the same order (the streamed estimate equals the whole one to the bit).
//
// Frames and units: the filter's frame E (Z up), positions in m, velocities in m/s, times in s.
//
// A row accessor `rows` for the samples j (by the series' sample number) it reads gives (each function uses some):
//   rows.t(j)          the sample's time, s
//   rows.imu(j)        its ImuSample (const ImuSample&)
//   rows.measured(j)   it has accelerometer and gyroscope and an orientation (the strapdown ran on it)
//   rows.q_nom(j)      FootIns::strapdown_orientation() after it
//   rows.w(j)          FootIns::swing_weight() after it
//   rows.p(j), rows.v(j)  the strapdown's position and velocity in E after it (Eigen::Vector3d&, corrected in place)
//   rows.standing(j)   the still test's stance flag (std::uint8_t&, set in place)

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "mmocap/core/physics.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/displacement/foot_ins.hpp"
#include "mmocap/displacement/rolling_rest.hpp"
#include "mmocap/displacement/swing_smoother.hpp"
#include "mmocap/pipeline/feet_estimate.hpp"

namespace mmocap::pipeline {

// One sample of the foot's strapdown, which has accelerometer, gyroscope and an orientation q_ES: a zero-velocity
// update at the rolling foot's velocity (displacement::rolling_velocity, sensor_height_m above the sole) where
// at_rest (a rolling-rest instant of the plan), else the still test's own. Says whether it ended a swing (the
// foot stands again after swinging), ins.epoch() before it, and the velocity at rest it took (zero without).
struct FootStep {
  bool landed = false;
  std::uint32_t epoch = 0;
  Eigen::Vector3d v_rest = Eigen::Vector3d::Zero();
};
inline FootStep step_foot(displacement::FootIns& ins, double t, const Eigen::Quaterniond& q_ES, const ImuSample& s,
                          bool at_rest, double sensor_height_m) {
  FootStep out;
  const bool was_standing = ins.standing();
  out.epoch = ins.epoch();
  if (at_rest) {
    out.v_rest = displacement::rolling_velocity(q_ES, s.gyr_S, sensor_height_m);
    ins.update_at_rest(t, q_ES, s.acc_S, s.gyr_S, out.v_rest);
  } else {
    ins.update(t, q_ES, s.acc_S, s.gyr_S);
  }
  out.landed = ins.standing() && !was_standing;
  return out;
}

// The foot's mean |f| while the still test has it standing (its g, m/s^2; kGravity_mps2 before any stance).
class StanceGravity {
 public:
  void add(const displacement::FootIns& ins, const ImuSample& s) {
    if (!ins.standing()) return;
    sum_ += s.acc_S.norm();
    ++count_;
  }
  double g_mps2() const { return count_ > 0 ? sum_ / static_cast<double>(count_) : kGravity_mps2; }

 private:
  double sum_ = 0.0;
  std::size_t count_ = 0;
};

// The part of a swing's velocity error at landing, v_err (E, m/s), that its clipped samples lost: the feet alone
// have no chain to restore a clipped run (FootIns::update_with_chain), but a reading clipped at +range is short of
// the truth, so the strapdown's velocity lacks +lost_S along that axis of S from that sample on, and its error
// holds -q_nom lost_S. lost_S is what of v_err fits that: along the clipped axes only, with their signs, at most
// what the clipped samples could have hidden ((clip_peak_max_mps2 - |f_j|) dt each), turned with the orientation
// at the swing's last clipped sample; the error is a step there (its time in t_s), the rest linear. Zero where
// no sample of the swing (last_stand, last] clipped (FootInsParams::saturation_mps2).
struct ClipStep {
  Eigen::Vector3d v_E = Eigen::Vector3d::Zero();
  double t_s = 0.0;
};
template <typename Rows>
ClipStep clip_step(Rows& rows, std::size_t last_stand, std::size_t last, const Eigen::Vector3d& v_err,
                   const displacement::FootInsParams& fp) {
  ClipStep out;
  Eigen::Vector3d room_up = Eigen::Vector3d::Zero(), room_down = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  bool clipped = false;
  std::size_t prev = last_stand;
  for (std::size_t j = last_stand + 1; j <= last; ++j) {
    if (!rows.measured(j)) continue;
    const Eigen::Vector3d& f = rows.imu(j).acc_S;
    const double dt = rows.t(j) - rows.t(prev);
    prev = j;
    if (f.cwiseAbs().maxCoeff() < fp.saturation_mps2) continue;
    displacement::add_clip_room(fp, f, dt, room_up, room_down);
    clipped = true;
    q = rows.q_nom(j);
    out.t_s = rows.t(j);
  }
  if (!clipped) return out;
  Eigen::Vector3d lost_S = -(q.conjugate() * v_err);
  for (Eigen::Index k = 0; k < 3; ++k) lost_S(k) = std::clamp(lost_S(k), -room_down(k), room_up(k));
  out.v_E = -(q * lost_S);
  return out;
}

// The landing of the swing (last_stand, last] that `ins` has just ended (ins.standing(), it was swinging before
// the sample after `last`): its velocity error at landing (against v_rest, the true velocity there: zero, or the
// rolling foot's) spread over the swing's samples, by the per-stride smoother (options.swing_smoother.enabled) or
// linear in FootIns::swing_weight less what clipped samples lost (a step there, clip_step), then what the landing
// moves beyond that (the strapdown's own landing, or foot_ins.level_ground's height) linear in time. epoch: ins.epoch() before the sample that ended the swing; a
// swing the strapdown restarted after (no trusted landing) holds the last standing position instead. shift: where
// the corrected landings lie beyond the strapdown's positions, updated. Returns whether the swing landed.
template <typename Rows>
bool correct_landing(Rows& rows, std::size_t last_stand, std::size_t last, std::uint32_t epoch,
                     const displacement::FootIns& ins, const Eigen::Vector3d& v_rest,
                     displacement::SwingSmoother& smoother, const FeetOptions& options, Eigen::Vector3d& shift) {
  const auto& fp = options.foot_ins;
  const double t0 = rows.t(last_stand);
  const double T = rows.t(last) - t0;
  if (!(ins.epoch() == epoch && T > 0)) {
    for (std::size_t j = last_stand + 1; j <= last; ++j) rows.p(j) = rows.p(last_stand);
    return false;
  }
  bool smoothed = false;
  Eigen::Vector3d target;
  if (options.swing_smoother.enabled) {
    // The forward pass over the swing's samples, then the backward one. A dropped sample (no sample, or no
    // orientation: the strapdown skipped it) holds the one before it, as the strapdown's integration steps over it.
    smoother.begin();
    Eigen::Vector3d f_prev = rows.imu(last_stand).acc_S;
    for (std::size_t j = last_stand + 1; j <= last; ++j) {
      const Eigen::Vector3d f = rows.measured(j) ? rows.imu(j).acc_S : f_prev;
      smoother.propagate(rows.t(j) - rows.t(j - 1), rows.q_nom(j - 1), f_prev, rows.q_nom(j), f);
      f_prev = f;
    }
    // The landing's tilt: the still samples just before it (within min_still_s), their f turned to E.
    Eigen::Vector3d f_W = Eigen::Vector3d::Zero();
    for (std::size_t j = last; j > last_stand && rows.t(last) - rows.t(j) <= fp.min_still_s; --j) {
      const ImuSample& sj = rows.imu(j);
      if (!ins.still_sample(sj.acc_S, sj.gyr_S)) break;
      f_W += rows.q_nom(j) * sj.acc_S;
    }
    if (smoother.finish(rows.v(last) - v_rest, displacement::tilt_of(f_W))) {
      smoothed = true;
      for (std::size_t j = last_stand + 1; j <= last; ++j) {
        const auto& x = smoother.error(j - last_stand);
        rows.p(j) -= x.segment<3>(6);
        rows.v(j) -= x.segment<3>(3);
      }
    }
  }
  if (!smoothed) {
    // Linear in time by default (FootIns::swing_weight), as the strapdown's own landing.
    // What clipped samples lost is a step where they were (clip_step), the rest of the error linear.
    const ClipStep step = clip_step(rows, last_stand, last, rows.v(last) - v_rest, fp);
    const Eigen::Vector3d rate = (rows.v(last) - v_rest - step.v_E) / rows.w(last);
    double moment = 0.0;
    for (std::size_t j = last_stand + 1; j <= last; ++j) {
      moment += rows.w(j) * (rows.t(j) - rows.t(j - 1));
      rows.p(j) -= rate * moment;
      rows.v(j) -= rate * rows.w(j);
      if (!step.v_E.isZero(0.0) && rows.t(j) >= step.t_s) {
        rows.p(j) -= step.v_E * (rows.t(j) - step.t_s);
        rows.v(j) -= step.v_E;
      }
    }
    target = ins.position() + shift;
    if (!step.v_E.isZero(0.0)) {
      // The strapdown's own landing took all of the error as linear: the step's part lands elsewhere by this.
      target += step.v_E * (moment / rows.w(last) - (rows.t(last) - step.t_s));
      target.z() = displacement::level_stance(fp, rows.p(last_stand).z(), target.z());
    }
  } else {
    target = rows.p(last);
    target.z() = displacement::level_stance(fp, rows.p(last_stand).z(), target.z());
  }
  // Where the landing goes beyond that: foot_ins.level_ground's height, spread linearly in time.
  const Eigen::Vector3d rest = target - rows.p(last);
  for (std::size_t j = last_stand + 1; j <= last; ++j) rows.p(j) += rest * (rows.t(j) - t0) / T;
  shift = target - ins.position();
  return true;
}

// Whether the still test's swing around the rolling-rest instant i (a sample where !standing[i]) is closed: it
// ends at a standing sample before `end` (one past the last sample known) within max_swing_s (FootInsParams) of
// the standing sample before it, so the strapdown integrates through the instant and it only ends a stride; else
// the instant takes a zero-velocity update. time(j): sample j's time, s.
template <typename Time>
bool swing_closed(const std::vector<std::uint8_t>& standing, std::size_t i, std::size_t end, const Time& time,
                  double max_swing_s) {
  std::size_t a = i, b = i;  // the swing around i: (a, b)
  while (a > 0 && !standing[a]) --a;
  while (b < end && !standing[b]) ++b;
  return b < end && time(b) - time(a) <= max_swing_s;
}

// An instant of the rolling rest that only ends a stride (sample i, in a swing the still test's stances close)
// moves to the least speed of the corrected strapdown within rr.instant_search_s of it in its swing (the foot's
// zero-velocity point), which then stands; it is dropped where even that is faster than rr.max_stride_end_speed_mps
// (a swing's turning point). end: one past the last row the accessor holds.
template <typename Rows>
void move_stride_end(Rows& rows, std::size_t i, std::size_t end, const displacement::RollingRestParams& rr) {
  std::size_t best = i;
  for (std::size_t j = i; j > 0 && !rows.standing(j) && rows.t(i) - rows.t(j) <= rr.instant_search_s; --j) {
    if (rows.v(j).norm() < rows.v(best).norm()) best = j;
  }
  for (std::size_t j = i; j < end && !rows.standing(j) && rows.t(j) - rows.t(i) <= rr.instant_search_s; ++j) {
    if (rows.v(j).norm() < rows.v(best).norm()) best = j;
  }
  if (rows.v(best).norm() <= rr.max_stride_end_speed_mps) rows.standing(best) = 1;
}

}  // namespace mmocap::pipeline
