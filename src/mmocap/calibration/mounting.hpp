#pragma once
// Sensor-to-segment calibration from the recording itself (the paper's "measured at initialisation"): how each
// sensor sits on its segment, q_BS, from the still stance at the start and the first walking steps. No
// magnetometer is used (floors bend the field at shanks and feet). docs/CALIBRATION.md explains the method, its
// assumptions and the errors measured on neura-s02.
//
// B (docs/CONVENTIONS.md): at the calibration pose x forward, y left, z up; for thigh and shank z runs along the
// segment (distal -> proximal joint). What the data give:
//  - the still stance: each sensor's "up" in S (mean specific force) and its gyro bias;
//  - the first walking seconds, through a strapdown integration from the stance in each sensor's own level
//    frame (heading arbitrary; feet with zero-velocity updates while they stand):
//    * each sensor's direction of travel (its net horizontal displacement), in S at the start;
//    * for thigh, shank and foot the flexion axis: the principal axis of the angular rate projected onto the
//      plane perpendicular to up (rotation about the leg's long axis, and a thigh sensor's soft-tissue wobble,
//      would otherwise pull it off: unprojected it lies 30-40 degrees off on neura-s02's thighs).
// Then per segment z = up, and:
//  - pelvis: x = the direction of travel (level);
//  - thigh, shank: y = the flexion axis, signed so that x = y x z points along the travel;
//  - foot: x = the direction of travel (FootHeading::travel, default) or y from its rotation axis.
// What inertial data cannot see in the stance, and is therefore taken as zero unless given: the lean of thigh
// and shank (thighs lean 6-9 degrees on neura-s02; `thigh_stance_pitch_rad` / `shank_stance_pitch_rad` take a
// known forward lean), a sideways lean, and a foot's toe-out.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "mmocap/calibration/still_period.hpp"
#include "mmocap/core/body.hpp"
#include "mmocap/core/recording.hpp"

namespace mmocap {

// Where a foot's x (heel -> toe) points at the stance. Neither is the foot's own long axis: that differs from
// the travel by the toe-out angle (7.6 and 11.3 degrees on neura-s02), and the foot's dominant rotation axis is
// oblique to it (about 22 degrees there, the ankle's axis is not square to the foot).
enum class FootHeading : std::uint8_t {
  travel,         // the direction of travel (the feet's own strapdown)
  rotation_axis,  // perpendicular to the foot's dominant rotation axis
};

struct MountingCalibrationParams {
  StillPeriodParams still;          // the still stance at the start (calibration/still_period.hpp)
  double walk_window_s = 3.0;       // first seconds of motion after the stance used for axes and travel; short
                                    // enough to end before the first turn of a typical lab walk (4 m straight)
  double min_walk_s = 1.0;          // fewer seconds of motion than this: not enough to calibrate
  double min_axis_dominance = 1.5;  // sqrt(lambda1 / lambda2) of the angular velocity: below it the flexion axis
                                    // is not clear (no walking, or a sensor not on a leg segment)
  double min_travel_m = 0.5;        // net displacement a sensor's strapdown must show to tell forward from back
  // Known forward lean of the segment's long axis in the stance, rad, positive = proximal joint ahead of the
  // distal one (B = the level stance frame turned by this angle about +y). Inertial data cannot see it.
  double thigh_stance_pitch_rad = 0.0;
  FootHeading foot_heading = FootHeading::travel;
  bool foot_zero_velocity_updates = true;  // reset a foot's strapdown velocity while it stands on the floor
  double zupt_max_gyro_rad_s = 0.6;        // a foot turning slower than this ...
  double zupt_max_acc_deviation_m_s2 = 0.8;  // ... with |f| this close to g stands on the floor
  double shank_stance_pitch_rad = 0.0;
};

// What calibration found for one sensor, kept for reports and checks.
struct SensorMountingEstimate {
  Eigen::Quaterniond q_BS = Eigen::Quaterniond::Identity();
  Eigen::Vector3d up_S = Eigen::Vector3d::UnitZ();      // unit, mean specific force in the stance
  Eigen::Vector3d gyro_bias_S = Eigen::Vector3d::Zero();  // rad/s, mean angular rate in the stance
  Eigen::Vector3d axis_S = Eigen::Vector3d::UnitY();    // legs: flexion axis (B's y), pelvis: B's x; in S, unit
  double axis_dominance = 0;  // legs: sqrt(lambda1 / lambda2) of the flexion axis' principal components; pelvis 0
  double travel_m = 0;        // horizontal net displacement over the window (strapdown)
  Eigen::Vector3d travel_S = Eigen::Vector3d::UnitX();  // its direction in S (level at the start), unit
};

struct MountingCalibration {
  StillPeriod still;
  std::size_t walk_begin = 0, walk_end = 0;  // samples of the walking window [begin, end)
  std::array<SensorMountingEstimate, kSegmentCount> sensors;  // indexed by index(Segment)
};

// Needs the seven body sensors, a still start (find_initial_still_period) and at least min_walk_s of walking
// after it. Throws InputError naming the recording and the sensor for each of these.
MountingCalibration calibrate_mountings(const Recording& rec, const MountingCalibrationParams& params = {});

// Throws InputError naming `where`, the first parameter that is NaN, infinite or out of its range, and the range
// (calibrate_mountings runs it first).
void validate(const MountingCalibrationParams& params, const std::string& where);

// The body with every sensor's q_BS set from the calibration (positions kept).
Body with_mountings(const Body& body, const MountingCalibration& calibration);

// What `estimate` does with a body file: the body as it is when every sensor's q_BS is given; otherwise it
// calibrates from the recording and fills in the missing ones only (given mountings are kept).
Body complete_mountings(const Body& body, const Recording& rec, const MountingCalibrationParams& params = {});

}  // namespace mmocap
