#include "mmocap/kinematics/body_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mmocap::kinematics {
namespace {

Orientations upright() {
  Orientations q;
  q.fill(Eigen::Quaterniond::Identity());
  return q;
}

Eigen::Quaterniond about_y(double rad) { return Eigen::Quaterniond(Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitY())); }

TEST(BodyKinematics, UprightChainIsHipsOverAnklesOverSoles) {
  Body body;  // hip width 0.22, thigh 0.45, shank 0.43, ankle height 0.08, foot 0.25, heel_to_ankle 0.0625
  const KinematicModel model = make_kinematic_model(body);
  const BodyPose pose = calc_body_pose(model, upright());
  const LegPose& l = pose.leg(Side::left);
  const LegPose& r = pose.leg(Side::right);
  EXPECT_TRUE(l.hip.isApprox(Eigen::Vector3d(0, 0.11, 0)));
  EXPECT_TRUE(r.hip.isApprox(Eigen::Vector3d(0, -0.11, 0)));
  EXPECT_TRUE(l.knee.isApprox(Eigen::Vector3d(0, 0.11, -0.45)));
  EXPECT_TRUE(l.ankle.isApprox(Eigen::Vector3d(0, 0.11, -0.88)));
  EXPECT_NEAR(l.contact.z(), -0.96, 1e-12);  // flat sole: any sole point is lowest
  EXPECT_NEAR(r.contact.z(), -0.96, 1e-12);
}

SoleParams corners() {
  SoleParams p;
  p.heel_radius_m = 0.0;
  p.forefoot_radius_m = 0.0;
  return p;
}

TEST(BodyKinematics, CornerSoleRollsFromHeelTipToToeTip) {
  Body body;
  const KinematicModel model = make_kinematic_model(body, corners());
  ASSERT_EQ(model.sole_points, 2u);
  Orientations q = upright();
  // Toe up by 10 degrees (heel strike): a negative turn about y lifts the toe (x forward, z up).
  const double a = 10.0 * std::numbers::pi / 180.0;
  q[index(Segment::foot_l)] = about_y(-a);
  BodyPose pose = calc_body_pose(model, q);
  EXPECT_EQ(pose.leg(Side::left).lowest_sole_point, 0u);  // heel
  EXPECT_NEAR(pose.leg(Side::left).contact.x(), -0.0625 * std::cos(a) + 0.08 * std::sin(a), 1e-12);
  // Heel up (push-off): the toe tip is lowest.
  q[index(Segment::foot_l)] = about_y(2 * a);
  pose = calc_body_pose(model, q);
  EXPECT_EQ(pose.leg(Side::left).lowest_sole_point, 1u);
  const Eigen::Vector3d toe = pose.leg(Side::left).ankle + q[index(Segment::foot_l)] * Eigen::Vector3d(0.1875, 0, -0.08);
  EXPECT_TRUE(pose.leg(Side::left).contact.isApprox(toe));
  EXPECT_TRUE(calc_sole_point(model, q, pose.leg(Side::left), Side::left, 1).isApprox(toe));
}

// A foot that stood turned out at the calibration pose has its sole turned in B: rolling onto the toe, the
// contact is the toe tip along the foot's long axis, not along B's x.
TEST(BodyKinematics, ToeYawTurnsTheSoleInTheFootFrame) {
  Body body;
  const double yaw = 20.0 * std::numbers::pi / 180.0;
  body.leg(Side::left).foot.toe_yaw_rad = yaw;
  const KinematicModel model = make_kinematic_model(body, corners());
  Orientations q = upright();
  const Eigen::Vector3d axis(-std::sin(yaw), std::cos(yaw), 0.0);  // heel up, about the foot's own y
  q[index(Segment::foot_l)] = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, axis));
  const BodyPose pose = calc_body_pose(model, q);
  EXPECT_EQ(pose.leg(Side::left).lowest_sole_point, 1u);
  const Eigen::Vector3d toe_B(0.1875 * std::cos(yaw), 0.1875 * std::sin(yaw), -0.08);
  EXPECT_TRUE(pose.leg(Side::left).contact.isApprox(pose.leg(Side::left).ankle + q[index(Segment::foot_l)] * toe_B));
  EXPECT_GT(pose.leg(Side::left).contact.y() - pose.leg(Side::left).ankle.y(), 0.05);
}

// On a rounded sole the contact lies straight below the centre of the arc the foot rolls on.
TEST(BodyKinematics, RoundedSoleContactIsBelowTheArcCentre) {
  Body body;
  const SoleParams sole;
  const KinematicModel model = make_kinematic_model(body, sole);
  Orientations q = upright();
  for (double deg : {-12.0, -25.0, 15.0, 40.0, 60.0}) {  // < 0 toe up (heel arc), > 0 heel up (forefoot arc)
    const double a = deg * std::numbers::pi / 180.0;
    q[index(Segment::foot_r)] = about_y(a);
    const BodyPose pose = calc_body_pose(model, q);
    const bool heel = a < 0;
    const double r = heel ? sole.heel_radius_m : sole.forefoot_radius_m;
    const double x_t = heel ? -0.0625 + sole.heel_flat_offset_m : -0.0625 + 0.75 * 0.25;
    const Eigen::Vector3d centre = pose.leg(Side::right).ankle + q[index(Segment::foot_r)] * Eigen::Vector3d(x_t, 0, -0.08 + r);
    const Eigen::Vector3d expected = centre - Eigen::Vector3d(0, 0, r);
    EXPECT_LT((pose.leg(Side::right).contact - expected).norm(), r * sole.step_rad) << deg << " deg";
    EXPECT_NEAR(pose.leg(Side::right).contact.z(), expected.z(), 1e-3 * r) << deg << " deg";
  }
}

TEST(BodyKinematics, KneeFlexionFollowsEqsOneToThree) {
  Body body;
  const KinematicModel model = make_kinematic_model(body);
  Orientations q = upright();
  const double hip = -0.4;   // thigh forward (hip flexion) by 0.4 rad
  const double knee = 0.7;   // shank back relative to the thigh
  q[index(Segment::thigh_r)] = about_y(hip);
  q[index(Segment::shank_r)] = about_y(hip + knee);
  const BodyPose pose = calc_body_pose(model, q);
  const LegPose& r = pose.leg(Side::right);
  EXPECT_NEAR(r.knee.x(), 0.45 * std::sin(0.4), 1e-12);
  EXPECT_NEAR(r.knee.z(), -0.45 * std::cos(0.4), 1e-12);
  EXPECT_NEAR(r.ankle.x(), 0.45 * std::sin(0.4) - 0.43 * std::sin(0.3), 1e-12);
  EXPECT_NEAR(r.ankle.z(), -0.45 * std::cos(0.4) - 0.43 * std::cos(0.3), 1e-12);
}

TEST(BodyKinematics, SegmentOrientationsCancelFrames) {
  // q_WB = q_WE q_ES q_SB: a sensor mounted turned by 90 degrees about x reads that turn back out.
  std::array<Eigen::Quaterniond, kSegmentCount> q_BS;
  q_BS.fill(Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX())));
  const Eigen::Quaterniond q_EB(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  std::array<Eigen::Quaterniond, kSegmentCount> q_ES;
  for (auto& q : q_ES) q = q_EB * q_BS[0];
  const auto q_WE = calc_headings_W_from_E(q_ES, q_BS);
  Orientations q_WB;
  calc_segment_orientations(q_ES, q_BS, q_WE, q_WB);
  const Eigen::Vector3d x_W = q_WB[0] * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x_W.y(), 0.0, 1e-12);  // forward axis has no heading in W
  EXPECT_GT(x_W.x(), 0.9);
  EXPECT_TRUE(q_WB[3].isApprox(q_WE[3] * q_EB));
}

TEST(BodyKinematics, EachSensorsEarthFrameIsTurnedOnItsOwn) {
  // A disturbed floor field: every sensor's earth frame E_i is turned from the true one by its own yaw. At the
  // calibration pose every segment faces +X; 1 s later the body has turned 40 degrees and the right shank
  // flexed 30 degrees. Per-sensor headings read both back.
  const std::array<double, kSegmentCount> yaw_deg{0, 25, -170, 60, -40, 10, 90};
  std::array<Eigen::Quaterniond, kSegmentCount> q_BS, q_ES0, q_ES1;
  const auto about_z = [](double deg) { return Eigen::Quaterniond(Eigen::AngleAxisd(deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ())); };
  const Eigen::Quaterniond q_W1 = about_z(40);
  const Eigen::Quaterniond flex(Eigen::AngleAxisd(0.5236, Eigen::Vector3d::UnitY()));
  for (std::size_t i = 0; i < kSegmentCount; ++i) {
    q_BS[i] = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * static_cast<double>(i) + 0.2, Eigen::Vector3d(1, 2, 3).normalized()));
    const Eigen::Quaterniond q_EW = about_z(yaw_deg[i]);
    const Eigen::Quaterniond q_WB1 = i == index(Segment::shank_r) ? q_W1 * flex : q_W1;
    q_ES0[i] = q_EW * q_BS[i];
    q_ES1[i] = q_EW * q_WB1 * q_BS[i];
  }
  const auto q_WE = calc_headings_W_from_E(q_ES0, q_BS);
  Orientations q_WB;
  calc_segment_orientations(q_ES1, q_BS, q_WE, q_WB);
  for (std::size_t i = 0; i < kSegmentCount; ++i) {
    const Eigen::Quaterniond want = i == index(Segment::shank_r) ? q_W1 * flex : q_W1;
    EXPECT_LT(q_WB[i].angularDistance(want), 1e-9) << name(kSegments[i]);
  }
  // The old way, the pelvis' heading for every sensor, leaves the shank off by its own yaw.
  std::array<Eigen::Quaterniond, kSegmentCount> pelvis_only;
  pelvis_only.fill(q_WE[index(Segment::pelvis)]);
  calc_segment_orientations(q_ES1, q_BS, pelvis_only, q_WB);
  EXPECT_NEAR(q_WB[index(Segment::shank_r)].angularDistance(q_W1 * flex),
              yaw_deg[index(Segment::shank_r)] * std::numbers::pi / 180, 1e-9);
}

}  // namespace
}  // namespace mmocap::kinematics
