#pragma once
// A gap in one sensor bridged from its neighbours (issue 14, docs/RELIABILITY.md "Bridging a gap"): while a
// sensor gives no valid sample, its segment's orientation q_WB is carried by a neighbour's, turned by the mean
// relative rotation the two had while both were measured (GapBridgeParams), instead of the orientation filter's
// attitude held from the gap's start. The chain then places the segment (root + chain), so a foot's position
// during the gap is the leg chain's.
//   thigh, shank, foot: from the parent segment (pelvis, thigh, shank), q_WB = q_WB_parent * q_parent_child;
//   pelvis:             from the thighs, q_WB = q_WB_thigh * q_parent_child^-1 (half way between the two when both
//                       are measured); with neither, it is held.
// After a gap longer than the filter integrates through (GapTracker::gap_ended) a thigh's, shank's or the pelvis'
// filter restarts from the bridged orientation (streaming_estimator.hpp), which is off by the joint's angle at that
// moment; over the next realign_window_s the filter's orientation is compared with the neighbour's prediction and
// their mean difference is taken off once (realigned()).
// Segments are bridged parent first (kSegments order), so a shank and its foot both missing are carried by the
// thigh. The relative rotations are learnt only at frames where both segments are measured.
// Frames: W (docs/CONVENTIONS.md), rotations segment B -> W. Streaming, no heap allocation.

#include <array>
#include <string>
#include <vector>

#include "mmocap/core/recording.hpp"
#include "mmocap/core/segment.hpp"
#include "mmocap/kinematics/body_kinematics.hpp"
#include "mmocap/pipeline/gap_tracker.hpp"

namespace mmocap::pipeline {

// The feet are the exception, measured on the gap sweep (`mmocap reproduce --gaps`, seeds 3, 8, 9; the choice was
// made there, docs/RELIABILITY.md): a foot is carried by the last shank -> foot rotation, and after the gap its
// filter neither restarts from it nor is realigned. The ankle's mean over a stride mixes stance (foot flat) and
// swing: a 2 s foot gap in the walks ended 0.11 m off with the last rotation against 0.96 m with the mean; and
// the filter's held attitude keeps the foot's heading, which the shank's rotation gives less well (the feet's
// mean end error 0.165 m restarted, 0.130 m not).
struct GapBridgeParams {
  // The relative rotation a missing segment is carried by is the exponential mean over this time of the two
  // segments' relative rotation (a stride's mean, not the last sample's angle of a swinging joint), s.
  double mean_time_constant_s = 1.0;
  // After a gap longer than CkfParams::max_step the filter restarts from the bridged orientation, and for
  // this long its orientation is compared with what the neighbour and the mean relative rotation say; the mean
  // difference (a constant turn in W: the restart's error carried by the gyroscope) is then taken off, s.
  double realign_window_s = 1.0;
};

class GapBridge {
 public:
  explicit GapBridge(const GapBridgeParams& params = {}) : params_(params) {}

  // One frame: gaps (updated for this frame) says which sensors gave a valid inertial sample and which are back
  // from a gap their filter did not integrate through (GapTracker::gap_ended: their realignment starts); q_WB
  // holds the filters' orientations and is changed in place: the missing segments bridged, and a segment whose
  // realignment window ends here turned by that realignment (realigned() says which).
  void update(const GapTracker& gaps, kinematics::Orientations& q_WB);

  // Whether a segment's filter restarts from the bridged orientation after a gap: not a foot's (its held attitude
  // keeps the heading, which the shank's gives less well; measured, see above).
  static bool restarts_filter(Segment seg) { return seg != Segment::foot_l && seg != Segment::foot_r; }
  // The segments turned at the last update() (their filters are to restart from the turned q_WB).
  const std::array<bool, kSegmentCount>& realigned() const { return realigned_; }

 private:
  // Where the neighbours put segment `seg` (false: they cannot yet).
  bool predict(Segment seg, const std::array<bool, kSegmentCount>& usable, const kinematics::Orientations& q_WB,
               Eigen::Quaterniond& q) const;

  GapBridgeParams params_;
  bool started_ = false;
  double t_prev_ = 0.0;
  std::array<Eigen::Quaterniond, kSegmentCount> q_parent_child_{};  // the mean; the pelvis' entry is unused
  std::array<bool, kSegmentCount> known_{};                          // a relative rotation has been learnt
  std::array<bool, kSegmentCount> realigning_{};                     // in a realignment window ...
  std::array<double, kSegmentCount> realign_until_{};                // ... which ends then, s
  std::array<Eigen::Vector4d, kSegmentCount> realign_sum_{};         // sum of q_WB * predicted^-1 (coefficients)
  std::array<bool, kSegmentCount> realigned_{};
};

// One sentence per gap longer than `min_gap_s` in a body sensor (the sensor, where, how long and how it is
// bridged), for the estimate's warnings.
std::vector<std::string> gap_bridge_notes(const Recording& rec, double min_gap_s = 0.1);

}  // namespace mmocap::pipeline
