#include "mmocap/displacement/displacement.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mmocap::displacement {
namespace {

using kinematics::Orientations;

Orientations turned(const Eigen::Quaterniond& q) {
  Orientations o;
  o.fill(q);
  return o;
}

// The default body with a sole of heel and toe tips only: the toe tip is a material pivot.
kinematics::KinematicModel corner_model() {
  kinematics::SoleParams corners;
  corners.heel_radius_m = 0.0;
  corners.forefoot_radius_m = 0.0;
  return kinematics::make_kinematic_model(Body{}, corners);
}

// The whole body, rigid and upright, tips forward about the left toe tip as an inverted pendulum.
// The truth root is the toe tip plus the turned toe -> root vector; the chain must reproduce it.
TEST(Displacement, RootPivotsAboutTheFixedToe) {
  Body body;
  kinematics::SoleParams corners;  // heel and toe tips only: the toe tip is a material pivot
  corners.heel_radius_m = 0.0;
  corners.forefoot_radius_m = 0.0;
  const auto model = kinematics::make_kinematic_model(body, corners);
  PatternAwareDisplacement disp(model, DisplacementParams{0.0, 2.0});  // no floor pull: the root really drops
  const double rate = 200.0;
  Eigen::Vector3d toe0 = Eigen::Vector3d::Zero();
  for (int i = 0; i <= 100; ++i) {
    const double t = i / rate;
    const double angle = 0.2 * t * t;  // forward tilt, rad
    // Heels up first: start already tilted 0.05 rad so that the toe is the lowest point.
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.05 + angle, Eigen::Vector3d::UnitY()));
    const Orientations o = turned(q);
    const kinematics::BodyPose pose = kinematics::calc_body_pose(model, o);
    ASSERT_EQ(pose.leg(Side::left).lowest_sole_point, model.sole_points - 1);
    if (i == 0) toe0 = pose.leg(Side::left).contact;  // relative to the root at t = 0
    DisplacementInput in;
    in.time_s = t;
    in.pose = &pose;
    in.q_WB = &o;
    in.phase = Phase::walk;
    in.anchor = Side::left;
    const Eigen::Vector3d p = disp.update(in);
    const Eigen::Vector3d truth = toe0 - pose.leg(Side::left).contact;
    EXPECT_LT((p - truth).norm(), 1e-12) << "t = " << t;
  }
}

TEST(Displacement, HandOverBetweenLegsDoesNotJump) {
  Body body;
  const auto model = kinematics::make_kinematic_model(body);
  PatternAwareDisplacement disp(model);
  const Orientations o = turned(Eigen::Quaterniond::Identity());
  const kinematics::BodyPose pose = kinematics::calc_body_pose(model, o);
  for (int i = 0; i < 50; ++i) {
    DisplacementInput in;
    in.time_s = i * 0.01;
    in.pose = &pose;
    in.q_WB = &o;
    in.phase = Phase::stand;
    in.anchor = (i / 5) % 2 == 0 ? Side::left : Side::right;
    EXPECT_LT(disp.update(in).norm(), 1e-12);
  }
}

// One frame of a slow rigid pivot about the left toe tip at omega from 0.05 rad: the root is the toe plus
// r(angle), its velocity omega x r, its acceleration -omega^2 r (centripetal).
struct PivotFrame {
  Orientations o;
  kinematics::BodyPose pose;
  Eigen::Vector3d r_toe_root;
  DisplacementInput in;
  Eigen::Vector3d v_root;
  PivotFrame(const kinematics::KinematicModel& model, double t, double omega)
      : o(turned(Eigen::Quaterniond(Eigen::AngleAxisd(0.05 + omega * t, Eigen::Vector3d::UnitY())))),
        pose(kinematics::calc_body_pose(model, o)),
        r_toe_root(-pose.leg(Side::left).contact),
        v_root(Eigen::Vector3d(0, omega, 0).cross(r_toe_root)) {
    in.time_s = t;
    in.pose = &pose;
    in.q_WB = &o;
    in.phase = Phase::walk;
    in.anchor = Side::left;
    in.a_W_root = -omega * omega * r_toe_root;
  }
  PivotFrame(const PivotFrame&) = delete;  // in points at pose and o
  PivotFrame& operator=(const PivotFrame&) = delete;
};

// Flight: eq. 8 is exact for constant acceleration, from the velocity the ground filter ends with.
TEST(Displacement, FlightIsBallisticFromTheTakeOffVelocity) {
  const auto model = corner_model();
  PatternAwareDisplacement disp(model, DisplacementParams{0.0, 2.0});
  const double rate = 100.0;
  // On the ground: a slow rigid pivot about the left toe at a constant rate; the filter's velocity must
  // follow the chain's.
  const double omega = 0.5;  // rad/s
  Eigen::Vector3d v_truth;
  int i = 0;
  Eigen::Vector3d p_takeoff;
  Eigen::Vector3d a_last;
  for (; i <= 200; ++i) {
    const PivotFrame f(model, i / rate, omega);
    p_takeoff = disp.update(f.in);
    a_last = f.in.a_W_root;
    v_truth = f.v_root;
  }
  EXPECT_LT((disp.velocity() - v_truth).norm(), 0.01 * v_truth.norm());
  // Then a free-fall flight of 0.3 s (a = -g) from there.
  const Orientations o = turned(Eigen::Quaterniond::Identity());
  const kinematics::BodyPose pose = kinematics::calc_body_pose(model, o);
  const Eigen::Vector3d v_start = disp.velocity();
  const Eigen::Vector3d gW(0, 0, -9.81);
  Eigen::Vector3d p;
  for (int k = 1; k <= 30; ++k) {
    DisplacementInput in;
    in.time_s = (i - 1 + k) / rate;
    in.pose = &pose;
    in.q_WB = &o;
    in.phase = Phase::flight;
    in.airborne = true;
    in.a_W_root = gW;
    p = disp.update(in);
  }
  // The first flight step ramps from the last ground acceleration to free fall (linear over the step).
  const double dt = 1.0 / rate;
  const double T = 0.3 - dt;
  const Eigen::Vector3d p1 = p_takeoff + v_start * dt + (2.0 * a_last + gW) * dt * dt / 6.0;
  const Eigen::Vector3d v1 = v_start + 0.5 * (a_last + gW) * dt;
  const Eigen::Vector3d expected = p1 + v1 * T + 0.5 * gW * T * T;
  EXPECT_LT((p - expected).norm(), 1e-9);
}

// A clipped pelvis sample is no measurement along its clipped axis: the take-off filter holds the last
// acceleration and, at the next measured sample, takes the chain's velocity over that frame along that axis.
// The same spike, taken as a measurement, leaves the velocity off by a quarter metre per second half a second
// later (the 1 Hz crossover is slow to forget it).
TEST(Displacement, AClippedAccelerometerSampleGivesWayToTheChainsVelocity) {
  const auto model = corner_model();
  auto velocity_error = [&](bool flag_clipped, const Eigen::Vector3d& axis_W) {
    PatternAwareDisplacement disp(model, DisplacementParams{0.0, 1.0});
    const double rate = 100.0;
    const double omega = 0.5;  // rad/s, a rigid pivot about the left toe as above
    Eigen::Vector3d v_truth = Eigen::Vector3d::Zero();
    for (int i = 0; i <= 200; ++i) {
      PivotFrame f(model, i / rate, omega);
      if (i == 150) {  // one sample at the sensor's range, far from the truth
        f.in.a_W_root = Eigen::Vector3d(-157.0, 0.0, 0.0);
        f.in.acc_clipped = flag_clipped;
        if (flag_clipped) f.in.clipped_W = axis_W * axis_W.transpose();
      }
      disp.update(f.in);
      v_truth = f.v_root;
    }
    return (disp.velocity() - v_truth).norm();
  };
  EXPECT_LT(velocity_error(true, Eigen::Vector3d::UnitX()), 0.05);
  EXPECT_GT(velocity_error(false, Eigen::Vector3d::UnitX()), 0.2);
}

// A push-off the pelvis sensor clipped: the root's pivot about the left toe speeds up from 0.5 to 3 rad/s across
// frame `jump`, whose reading is at the range (held: no measurement), so only the chain sees the velocity change.
// Where the last ground frame is the clipped one (at low rates the free-fall test lags the lift by a frame or two)
// the flight starts with the chain's velocity over it along the clipped axis; a clipped run over two axes (x,
// then z) restores both at the next measured sample.
TEST(Displacement, APushOffThatClippedIsRestoredBeforeATakeOffAndOnEveryClippedAxis) {
  const auto model = corner_model();
  const double dt = 0.01, w1 = 0.5, w2 = 3.0;
  const int jump = 150;
  struct Clip {
    int frame;
    Eigen::Vector3d axis_W;
  };
  auto velocity_error = [&](const std::vector<Clip>& clips, int take_off, int last) {
    PatternAwareDisplacement disp(model, DisplacementParams{0.0, 1.0});
    Eigen::Vector3d v_truth = Eigen::Vector3d::Zero();
    for (int i = 0; i <= last; ++i) {
      const double t = i * dt;
      const double w = i < jump ? w1 : w2;
      const double t1 = (jump - 1) * dt;  // the root stands over the toe (5 degrees ahead) at the last slow frame
      const double theta = 0.05 + (i < jump ? w1 * (t - t1) : w2 * (t - t1));
      const Orientations o = turned(Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY())));
      const kinematics::BodyPose pose = kinematics::calc_body_pose(model, o);
      const Eigen::Vector3d r = -pose.leg(Side::left).contact;
      DisplacementInput in;
      in.time_s = t;
      in.pose = &pose;
      in.q_WB = &o;
      in.phase = i >= take_off ? Phase::flight : Phase::walk;
      in.airborne = i >= take_off;
      in.anchor = Side::left;
      in.a_W_root = -w * w * r;
      for (const Clip& c : clips) {
        if (c.frame != i) continue;
        in.a_W_root = 157.0 * c.axis_W;
        in.acc_clipped = true;
        in.clipped_W = c.axis_W * c.axis_W.transpose();
      }
      disp.update(in);
      v_truth = Eigen::Vector3d(0, w, 0).cross(r);
    }
    Eigen::Vector3d lost = Eigen::Vector3d::Zero();  // the error along the clipped axes (the others are measured)
    for (const Clip& c : clips) lost += c.axis_W * c.axis_W.dot(disp.velocity() - v_truth);
    return lost.norm();
  };
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), z = Eigen::Vector3d::UnitZ();
  const double dv = (w2 - w1) * 0.9;  // about the lost velocity change (the root ~0.9 m above the toe), m/s
  EXPECT_LT(velocity_error({{jump, x}}, jump + 1, jump + 1), 0.1 * dv);  // taken off right after the clip
  EXPECT_LT(velocity_error({{jump, x}, {jump + 1, z}}, 1000, jump + 3), 0.1 * dv);  // x, then z, then measured
}

// The support foot rolls off (its rate about the horizontal rises through takeoff_roll_rate_radps) while the
// chain still stands on it: the chain holds the root still, the pelvis reads +20 m/s^2 upwards (the body
// leaving). A take-off soon after starts from the roll-off's state carried by that acceleration, not from the
// chain's, with the other foot up or down too (a two-footed push-off rolls off over the toes as well); without
// the roll-off, from the chain's.
TEST(Displacement, ATakeOffSoonAfterTheSupportFootRollsOffStartsFromTheRollOff) {
  const auto model = corner_model();
  const Orientations o = turned(Eigen::Quaterniond::Identity());
  const double dt = 0.01;
  const int roll_off = 100;  // frame at which the left foot's rate crosses the threshold
  const int take_off = 105;  // first airborne frame
  const Eigen::Vector3d a_up(0.0, 0.0, 20.0);
  struct Result {
    Eigen::Vector3d p;
    Eigen::Vector3d v_roll_off;
  };
  auto run = [&](double roll_rate_radps, double other_up_m) {
    PatternAwareDisplacement disp(model, DisplacementParams{0.0, 1.0});
    kinematics::BodyPose pose = kinematics::calc_body_pose(model, o);
    pose.legs[index(Side::right)].contact.z() += other_up_m;
    Result r{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    for (int i = 0; i <= take_off; ++i) {
      DisplacementInput in;
      in.time_s = i * dt;
      in.pose = &pose;
      in.q_WB = &o;
      in.phase = i < take_off ? Phase::run : Phase::flight;
      in.airborne = i >= take_off;
      in.anchor = Side::left;
      in.a_W_root = i >= roll_off ? a_up : Eigen::Vector3d::Zero();
      in.anchor_roll_rate_radps = i >= roll_off ? roll_rate_radps : 1.0;
      r.p = disp.update(in);
      if (i == roll_off) r.v_roll_off = disp.velocity();
    }
    return r;
  };
  const Result carried = run(8.0, 0.1);
  const double T = (take_off - roll_off) * dt;
  EXPECT_LT((carried.p - (carried.v_roll_off * T + 0.5 * a_up * T * T)).norm(), 1e-9);
  const Result no_roll_off = run(3.0, 0.1);
  const Result two_feet = run(8.0, 0.0);
  EXPECT_GT((carried.p - no_roll_off.p).norm(), 0.01);
  EXPECT_LT((two_feet.p - (two_feet.v_roll_off * T + 0.5 * a_up * T * T)).norm(), 1e-9);
  EXPECT_GT((two_feet.p - no_roll_off.p).norm(), 0.01);
}

// The root's force dips below the flight threshold for a frame after the roll-off and comes back before the
// feet have confirmed a flight (the CMU runs' pelvis, whose markers are not ballistic while the foot leaves): the
// roll-off state goes on being carried through the dip, and the take-off that follows starts from it, not from
// the chain's state after the dip. A confirmed flight's landing drops it.
TEST(Displacement, ARollOffStateIsCarriedThroughADipThatIsNoFlight) {
  const auto model = corner_model();
  const Orientations o = turned(Eigen::Quaterniond::Identity());
  const double dt = 0.01;
  const int roll_off = 100, dip = 102, take_off = 105;
  const Eigen::Vector3d a_up(0.0, 0.0, 20.0);
  auto run = [&](bool with_dip, double roll_rate_radps, Eigen::Vector3d* v_roll_off, bool dip_clipped = false) {
    PatternAwareDisplacement disp(model, DisplacementParams{0.0, 1.0});
    kinematics::BodyPose pose = kinematics::calc_body_pose(model, o);
    pose.legs[index(Side::right)].contact.z() += 0.1;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int i = 0; i <= take_off; ++i) {
      DisplacementInput in;
      in.time_s = i * dt;
      in.pose = &pose;
      in.q_WB = &o;
      in.phase = Phase::run;
      in.airborne = i >= take_off || (with_dip && i == dip);
      in.flight_confirmed = i >= take_off;
      in.acc_clipped = dip_clipped && i == dip;
      in.anchor = Side::left;
      in.a_W_root = i >= roll_off ? a_up : Eigen::Vector3d::Zero();
      in.anchor_roll_rate_radps = i >= roll_off ? roll_rate_radps : 1.0;
      p = disp.update(in);
      if (i == roll_off && v_roll_off) *v_roll_off = disp.velocity();
    }
    return p;
  };
  Eigen::Vector3d v0 = Eigen::Vector3d::Zero();
  const Eigen::Vector3d through_dip = run(true, 8.0, &v0);
  const double T = (take_off - roll_off) * dt;
  EXPECT_LT((through_dip - (v0 * T + 0.5 * a_up * T * T)).norm(), 1e-9);
  EXPECT_LT((through_dip - run(false, 8.0, nullptr)).norm(), 1e-9);  // as without the dip
  EXPECT_GT((through_dip - run(true, 3.0, nullptr)).norm(), 0.01);    // no roll-off: the chain's state
  // A clipped sample in the dip drops the carried state, as one on the ground does: the take-off starts from the
  // filter's state, which the chain's velocity over the next measured frame has corrected.
  EXPECT_GT((through_dip - run(true, 8.0, nullptr, true)).norm(), 0.01);
}

TEST(IntegrationBaseline, DoubleIntegratesFromRest) {
  IntegrationBaseline integ;
  Eigen::Vector3d p;
  for (int i = 0; i <= 100; ++i) p = integ.update(i * 0.01, Eigen::Vector3d(1.0, 0, 0));
  EXPECT_NEAR(p.x(), 0.5, 1e-9);  // exact for constant acceleration
}

}  // namespace
}  // namespace mmocap::displacement
