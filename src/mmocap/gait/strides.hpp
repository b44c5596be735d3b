#pragma once
// Strides and the gait parameters clinicians read, per stride and foot, from each foot sensor's path and
// contact (pipeline/feet_estimate.hpp) and its gyroscope (docs/GAIT.md has the definitions and the results).
//
// A stride of one foot runs from the middle of one of its stances to the middle of its next (the sample of
// least angular rate in each; gaitmap's "min_vel" strides; in a stance over 1 s, a pause, within 0.5 s of the
// stance's end or begin; two stances closer than min_length_m are one), so each holds exactly one swing with its
// toe-off (TC) and its initial contact (IC). While the foot stands its strapdown holds the position, so the stride's
// length is the horizontal distance between its two stances: any point of a foot that stands flat twice moves
// by the same, heel or sensor. Events come from the sagittal rate r (the angular rate about the foot's
// medio-lateral axis, found as the gyroscope's principal axis over the swings, signed so that the middle of
// every swing, the dorsiflexion, is negative and plantarflexion positive): the swing is the dorsiflexion around
// the mid-swing (min r),
//   TC: where r falls through zero before the mid-swing (the push-off's plantarflexion ends: the toe is off),
//   IC: where r rises through zero after the swing's last dip below a fifth of the mid-swing's r (the heel is
//       down and the foot rotates onto its sole; a foot that turns back and forth in its swing dips twice),
// both interpolated between samples; where r does not cross within the stride, the stance's end or begin. A stride
// that ends at a rolling or running foot's least-motion instant (a one-sample stance) takes its IC from the
// touch-down's impact, the greatest specific force |f| between r's last rise through zero and the instant.
// Time in s, lengths in m, angles in degrees only in the written table (turning_deg).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "mmocap/core/recording.hpp"
#include "mmocap/core/segment.hpp"
#include "mmocap/core/trajectory.hpp"

namespace mmocap::gait {

struct Stride {
  Side foot = Side::left;
  double start_s = 0, end_s = 0;  // mid-stance to mid-stance
  double ic_s = 0, tc_s = 0;      // initial contact (end of the swing), toe-off (start of the swing)
  double length_m = 0;            // horizontal distance between the two stances
  double width_m = kNaN;          // the other foot's stance in the stride off the stride's line (NaN: unknown)
  double time_s = 0;              // end_s - start_s
  double stance_s = 0;            // time_s - swing_s
  double swing_s = 0;             // ic_s - tc_s
  double cadence_spm = 0;         // steps per minute: 2 * 60 / time_s
  double speed_mps = 0;           // length_m / time_s
  double clearance_m = 0;         // the sensor's highest point in the swing above the line joining its stances
  double turning_rad = 0;         // heading change of the foot from stance to stance, + to the left
};

struct StrideParams {
  double max_stride_s = 3.0;      // a longer gap between two stances is a pause, not a stride, s
  // Two stances closer than this are one (the foot never left the ground: a shuffle, a turn on the spot, a
  // contact's drift between a rolling foot's least-motion instants), m.
  double min_length_m = 0.1;
  // A break in a foot's stillness shorter than this is part of its stance, not a swing (the stillness test
  // flickers while the foot rolls: on gaitmap's walk a third of the stances came in two to four pieces), s.
  double min_swing_s = 0.2;
};

// A swing's vote on the sign of a given sagittal axis: +1 where the middle half of the swing turns mostly the
// positive way about it (the axis is then to be turned: the swings' middles are the dorsiflexion, negative), -1
// the other way, 0 neither. start_s: the time its stride starts (the mid_out of the stance before the swing), s.
struct SwingVote {
  double start_s = 0;
  double vote = 0;
};

// The sagittal axis of each foot given, for a trajectory that comes in windows (pipeline/feet_stream.hpp: the
// axis is the whole recording's): used as it is, not found from the trajectory's swings nor signed by them.
struct GivenAxes {
  std::array<std::optional<Eigen::Vector3d>, 2> axis_S;  // by Side; none: found from the trajectory as usual
  // When set: each given foot's votes on its axis's sign, one per pair of consecutive stances, by start_s.
  std::array<std::vector<SwingVote>, 2>* votes = nullptr;
};

// The strides of the trajectory's feet (those with p_W_foot, q_WB and contact), ordered by start time. `rec`
// gives each foot sensor's gyroscope (foot_l / foot_r), on the trajectory's time axis. Stride width is only
// filled with `feet_apart_known` (both feet in one frame with their true start apart, pipeline::FeetEstimate).
std::vector<Stride> find_strides(const Trajectory& traj, const Recording& rec, bool feet_apart_known = false,
                                 const StrideParams& params = {}, const GivenAxes* given = nullptr);

// The sagittal axis over a trajectory that comes in pieces, up to its sign: the gyroscope's scatter over the
// swings, sample by sample in order (as find_strides sums it, so the same to the bit), and its principal axis.
void add_swing_scatter(Eigen::Matrix3d& scatter, std::uint8_t contact, const Eigen::Vector3d& gyr_S);
Eigen::Vector3d principal_axis(const Eigen::Matrix3d& scatter);

}  // namespace mmocap::gait
