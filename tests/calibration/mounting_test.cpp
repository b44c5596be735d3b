// Sensor-to-segment calibration on neura-s02, checked against what Vicon's segment orientations and the sensors'
// onboard orientations imply (q_BS_ref: q_WB_vicon(t) * q_BS = R_z(yaw) * q_ES_onboard(t), fitted over the walk),
// plus the frame bookkeeping (turning every sensor turns its q_BS exactly) and the refusals.

#include "mmocap/calibration/mounting.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "mmocap/core/error.hpp"
#include "mmocap/evaluation/mounting_truth.hpp"
#include "mmocap/io/vicon_csv.hpp"
#include "mmocap/io/xsens_mt.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

const std::string kNeura = test::shared_data("neura-s02");
const std::string kSensors = test::examples("neura-s02/SENSORS.json");
constexpr std::size_t kCropFirst = 1119;  // Vicon row 0 = recording row 1119 (SOURCES.txt)

double deg(double r) { return r * 180.0 / std::numbers::pi; }

const XsensMtRecording& neura() {
  static const XsensMtRecording x = read_xsens_mt({kNeura + "/rawimu-mt"}, read_sensor_map_json(kSensors));
  return x;
}

TEST(MountingRealSharedData, NeuraS02AgainstVicon) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto& x = neura();
  const auto cal = calibrate_mountings(x.recording);
  const auto truth = vicon_truth(read_vicon_csv(kNeura + "/vicon/S02-Trial-Walk-1.csv"));
  EXPECT_EQ(cal.still.end, 1096u);  // 10.95 s of standing
  EXPECT_EQ(cal.walk_end - cal.walk_begin, 300u);
  // Measured (deg, total / tilt / heading): pelvis 7.6/7.1/2.6, thigh_l 13.1/9.3/9.2, shank_l 8.0/5.1/6.2,
  // foot_l 13.9/5.5/12.8, thigh_r 12.0/9.4/7.5, shank_r 7.4/6.5/3.6, foot_r 15.6/7.0/13.9. The tilts are what
  // Vicon's frames lean at the stance (pelvis 7.8, thighs 8.8/9.6, shanks 7.2/7.7: anatomical frames that level
  // standing does not see); the feet's headings are mostly their toe-out (7.6/11.3).
  const std::array<double, kSegmentCount> max_total_deg = {9, 15, 10, 16, 14, 9, 17};
  const std::array<double, kSegmentCount> max_heading_deg = {4, 11, 8, 15, 9, 5, 15};
  for (Segment seg : kSegments) {
    const auto& onboard =
        std::find_if(x.onboard.begin(), x.onboard.end(), [&](const auto& o) { return o.segment == seg; })->q_ES;
    std::vector<Eigen::Quaterniond> q_ES(onboard.begin() + kCropFirst, onboard.begin() + kCropFirst + truth.size());
    const auto ref = calc_reference_mounting(truth.q_WB[index(seg)], q_ES);
    const auto& est = cal.sensors[index(seg)];
    const auto err = calc_mounting_error(est.q_BS, ref.q_BS);
    const Eigen::Vector3d z0 = truth.q_WB[index(seg)][0] * Eigen::Vector3d::UnitZ();
    std::printf("%-8s error total %5.1f tilt %5.1f heading %5.1f deg | reference: yaw %6.1f, residual %4.1f, "
                "stance tilt %.1f deg\n",
                std::string(name(seg)).c_str(), deg(err.total_rad), deg(err.tilt_rad), deg(err.heading_rad),
                deg(ref.yaw_rad), deg(ref.rms_residual_rad), deg(std::acos(z0.z())));
    EXPECT_LT(deg(err.total_rad), max_total_deg[index(seg)]) << name(seg);
    EXPECT_LT(deg(err.heading_rad), max_heading_deg[index(seg)]) << name(seg);
    EXPECT_LT(deg(err.tilt_rad), 10.0) << name(seg);
  }
}

TEST(MountingRealSharedData, AKnownStanceLeanIsHonoured) {
  MMOCAP_NEEDS_SHARED_DATA();
  // Vicon sees the thighs lean 8.8/9.6 and the shanks 7.2/7.7 degrees in the stance (part of it sideways).
  // Passing a forward lean of 7 and 6 degrees brings the tilt errors from 5-9 down to 1.0-4.4 degrees (measured);
  // the wrong sign would double them.
  const auto& x = neura();
  MountingCalibrationParams params;
  params.thigh_stance_pitch_rad = 7.0 * std::numbers::pi / 180.0;
  params.shank_stance_pitch_rad = 6.0 * std::numbers::pi / 180.0;
  const auto cal = calibrate_mountings(x.recording, params);
  const auto truth = vicon_truth(read_vicon_csv(kNeura + "/vicon/S02-Trial-Walk-1.csv"));
  for (Segment seg : {Segment::thigh_l, Segment::shank_l, Segment::thigh_r, Segment::shank_r}) {
    const auto& onboard =
        std::find_if(x.onboard.begin(), x.onboard.end(), [&](const auto& o) { return o.segment == seg; })->q_ES;
    std::vector<Eigen::Quaterniond> q_ES(onboard.begin() + kCropFirst, onboard.begin() + kCropFirst + truth.size());
    const auto ref = calc_reference_mounting(truth.q_WB[index(seg)], q_ES);
    EXPECT_LT(deg(calc_mounting_error(cal.sensors[index(seg)].q_BS, ref.q_BS).tilt_rad), 5.0) << name(seg);
  }
}

TEST(MountingRealSharedData, TurningTheSensorsTurnsTheMountings) {
  MMOCAP_NEEDS_SHARED_DATA();
  // S' = R S for every sensor: q_BS' must be q_BS * R^-1, whatever R (no axis of S is special to calibration).
  auto rec = neura().recording;
  const auto before = calibrate_mountings(rec);
  const Eigen::Quaterniond q_SpS =
      Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  for (auto& s : rec.sensors) {
    for (auto& x : s.samples) {
      x.acc_S = q_SpS * x.acc_S;
      x.gyr_S = q_SpS * x.gyr_S;
      x.mag_S = q_SpS * x.mag_S;
    }
  }
  const auto after = calibrate_mountings(rec);
  for (Segment seg : kSegments) {
    const Eigen::Quaterniond expected = before.sensors[index(seg)].q_BS * q_SpS.conjugate();
    EXPECT_LT(deg(after.sensors[index(seg)].q_BS.angularDistance(expected)), 1e-6) << name(seg);
  }
}

TEST(MountingRealSharedData, BodyGetsEveryMounting) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto cal = calibrate_mountings(neura().recording);
  Body body;
  body.sensor(Segment::pelvis).p_B_sensor = Eigen::Vector3d(-0.1, 0, 0.05);
  const auto b = with_mountings(body, cal);
  EXPECT_TRUE(b.has_all_mountings());
  EXPECT_EQ(*b.sensor(Segment::pelvis).p_B_sensor, Eigen::Vector3d(-0.1, 0, 0.05));
}

TEST(MountingRealSharedData, CompleteMountingsKeepsGivenOnes) {
  MMOCAP_NEEDS_SHARED_DATA();
  Body body;
  const Eigen::Quaterniond given(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  body.sensor(Segment::foot_r).q_BS = given;
  const auto b = complete_mountings(body, neura().recording);
  EXPECT_TRUE(b.has_all_mountings());
  EXPECT_EQ(b.sensor(Segment::foot_r).q_BS->coeffs(), given.coeffs());
  // A body with all of them is not calibrated again (a recording without a stance would be refused).
  Recording empty;
  EXPECT_NO_THROW(complete_mountings(b, empty));
}

std::string error_of(const Recording& rec) {
  try {
    calibrate_mountings(rec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MountingBadSharedData, Refusals) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto& full = neura().recording;
  // No still stance: start the recording in the middle of the walk.
  Recording walking = full;
  walking.source = "walk.csv";
  const std::size_t from = 1300;
  walking.time_s.erase(walking.time_s.begin(), walking.time_s.begin() + from);
  for (auto& s : walking.sensors) s.samples.erase(s.samples.begin(), s.samples.begin() + from);
  EXPECT_THAT(error_of(walking), ::testing::StartsWith("walk.csv: no still stance at the start"));
  // Standing only: cut the recording at the end of the stance.
  Recording standing = full;
  standing.source = "stand.csv";
  standing.time_s.resize(1100);
  for (auto& s : standing.sensors) s.samples.resize(1100);
  EXPECT_EQ(error_of(standing),
            "stand.csv: only 0.00 s of motion after the still stance; calibration needs at least 1.00 s of walking");
  // A sensor missing.
  Recording six = full;
  six.source = "six.csv";
  six.sensors.pop_back();
  EXPECT_THAT(error_of(six), ::testing::StartsWith("six.csv: no sensor 'foot_r'"));
}

}  // namespace
}  // namespace mmocap
