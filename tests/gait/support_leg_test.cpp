#include "mmocap/gait/support_leg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mmocap::gait {
namespace {

constexpr double g = 9.81;

// d_lr: how far the left contact moved relative to the right one this frame (x, metres).
SupportInput frame(double t, double acc_l, double gyr_l, double z_l, double acc_r, double gyr_r, double z_r,
                   double d_lr = 0.0) {
  SupportInput in;
  in.d_contact_lr_m = Eigen::Vector3d(d_lr, 0, 0);
  in.time_s = t;
  in.foot_acc_norm_mps2 = {acc_l, acc_r};
  in.foot_gyr_norm_radps = {gyr_l, gyr_r};
  in.contact_z_m = {z_l, z_r};
  return in;
}

TEST(SupportLeg, AlphaIsEqsFourAndFive) {
  EXPECT_DOUBLE_EQ(calc_alpha(g, g), 0.0);
  EXPECT_NEAR(calc_alpha(g + 0.25 * g, g), 0.5, 1e-12);  // sqrt(0.25)
  EXPECT_DOUBLE_EQ(calc_alpha(3 * g, g), 1.0);             // eq. 5 caps at 1
  EXPECT_DOUBLE_EQ(calc_alpha(0.0, g), 1.0);
}

TEST(SupportLeg, SupAllAboveOneHalfIsLeftAndTiesKeepThePrevious) {
  EXPECT_EQ(decide_support(0.9, Side::right, 0.02), Side::left);
  EXPECT_EQ(decide_support(0.1, Side::left, 0.02), Side::right);
  EXPECT_EQ(decide_support(0.5, Side::left, 0.02), Side::left);
  EXPECT_EQ(decide_support(0.5, Side::right, 0.02), Side::right);
  EXPECT_EQ(decide_support(0.51, Side::right, 0.02), Side::right);
}

TEST(SupportLeg, StillLowerFootCarriesAndSteppingOffPassesToTheStillFoot) {
  SupportDetector det;
  // Left still and lower, right swinging (2 m/s relative) and 5 cm up.
  for (int i = 0; i < 20; ++i) det.update(frame(0.01 * i, g, 0.1, -0.96, g + 6, 5.0, -0.91, -0.02));
  EXPECT_EQ(det.output().anchor, Side::left);
  EXPECT_EQ(det.output().label, Support::left);
  // Now the left moves and the right is still: the left is stepping off.
  for (int i = 20; i < 40; ++i) det.update(frame(0.01 * i, g - 5, 6.0, -0.90, g, 0.1, -0.96, 0.02));
  EXPECT_EQ(det.output().anchor, Side::right);
  EXPECT_EQ(det.output().label, Support::right);
}

// Walking: the swinging right foot lands (its contact stops moving relative to the left one) while both feet
// roll: the support passes to it, whatever the chain's heights say, and eqs. 4-7 do not take it back.
TEST(SupportLeg, HeelStrikeOfASwungFootHandsOver) {
  SupportDetector det;
  for (int i = 0; i < 30; ++i) det.update(frame(0.01 * i, g, 0.1, -0.96, g + 6, 5.0, -0.90, -0.03));
  ASSERT_EQ(det.output().anchor, Side::left);
  // Landed; the right even looks 1 cm higher (a tape-measure error), both feet rolling.
  for (int i = 30; i < 36; ++i) det.update(frame(0.01 * i, g + 3, 4.0, -0.96, g + 4, 4.0, -0.95, 0.0));
  EXPECT_EQ(det.output().anchor, Side::right);
  EXPECT_EQ(det.output().label, Support::right);  // double support while rolling reports the anchor
  for (int i = 36; i < 45; ++i) det.update(frame(0.01 * i, g + 3, 4.0, -0.97, g + 4, 4.0, -0.95, 0.0));
  EXPECT_EQ(det.output().anchor, Side::right);
  // The left lifts off: it moves relative to the right, which stays the support.
  for (int i = 45; i < 60; ++i) det.update(frame(0.01 * i, g + 6, 6.0, -0.93, g, 0.1, -0.96, 0.03));
  EXPECT_EQ(det.output().anchor, Side::right);
}

// An optical clip's feet (CMU 16_15) slide by a few millimetres a frame through a double support of 50 ms:
// the swung foot's motion relative to the support foot slows to 1.2 cm per 50 ms, never below planted_move_m,
// and grows again as the other foot lifts off. Its stopping to fall is the heel strike; a swing that only
// slows down (still above settle_move_m) is not.
TEST(SupportLeg, ASwungFootThatStopsApproachingHasLanded) {
  for (double plateau : {0.002, 0.004}) {
    SupportDetector det;
    int i = 0;
    for (; i < 30; ++i) det.update(frame(0.01 * i, g, 0.1, -0.96, g + 6, 5.0, -0.90, -0.03));
    ASSERT_EQ(det.output().anchor, Side::left);
    std::vector<double> d = {0.02, 0.01, 0.005, 0.003};
    for (int k = 0; k < 8; ++k) d.push_back(plateau);
    for (double step : {0.003, 0.004, 0.006, 0.01}) d.push_back(step);
    for (double step : d) {
      det.update(frame(0.01 * i, g + 1, 4.0, -0.96, g + 1, 4.0, -0.95, -step));
      ++i;
    }
    EXPECT_EQ(det.output().anchor, plateau < 0.003 ? Side::right : Side::left) << "plateau " << plateau;
  }
}

// CMU 131_01's kick: the support foot pivots on its ball (turning at 4 rad/s, so it is not inertially still)
// while the other foot, the anchor, is thrown up and forward. A foot that accelerates at more than a g for the
// whole stillness window carries no weight: the support passes to the lower foot whose |f| is about g.
TEST(SupportLeg, AThrownSupportFootHandsOverToTheLowerPivotingFoot) {
  SupportDetector det;
  for (int i = 0; i < 40; ++i) det.update(frame(0.01 * i, g, 0.0, -0.96, g, 0.0, -0.965));
  ASSERT_EQ(det.output().anchor, Side::right);
  for (int i = 40; i < 45; ++i) det.update(frame(0.01 * i, g + 1.0, 4.0, -0.96, g + 30.0, 8.0, -0.92, 0.03));
  EXPECT_EQ(det.output().anchor, Side::left);
}

// CMU 131_01's walk: the landing foot decelerates (|f| 18-23 m/s^2, 5 rad/s) while the support foot is thrown
// off at three times that (36-70 m/s^2). It carries the body though it is not yet at g: the support passes
// once the landing foot's | |f| - g | is below support.thrown_ratio of the thrown one's (0.5), not before, and
// not at all with the ratio 0 (the band of 2.5 m/s^2 alone, as before: 8 frames late on that clip).
TEST(SupportLeg, AThrownSupportFootHandsOverToALandingFootThatReadsLessThanHalfItsForce) {
  for (double ratio : {0.5, 0.0}) {
    SupportParams p;
    p.thrown_ratio = ratio;
    for (double landing_dev : {12.0, 20.0}) {
      SupportDetector det(p);
      for (int i = 0; i < 40; ++i) det.update(frame(0.01 * i, g, 0.0, -0.96, g, 0.0, -0.965));
      ASSERT_EQ(det.output().anchor, Side::right);
      for (int i = 40; i < 45; ++i) {
        det.update(frame(0.01 * i, g + landing_dev, 5.0, -0.96, g + 36.0, 14.0, -0.92, 0.03));
      }
      const bool passes = ratio > 0.0 && landing_dev < 0.5 * 36.0;
      EXPECT_EQ(det.output().anchor, passes ? Side::left : Side::right) << "ratio " << ratio << " dev " << landing_dev;
    }
  }
}

// A single violent sample of the support foot (an impact) is not a throw, nor is a thrown foot that the chain
// has lower than the other.
TEST(SupportLeg, AShortSpikeOrALowerThrownFootKeepsTheSupport) {
  for (bool spike : {true, false}) {
    SupportDetector det;
    for (int i = 0; i < 40; ++i) det.update(frame(0.01 * i, g, 0.0, -0.96, g, 0.0, -0.965));
    ASSERT_EQ(det.output().anchor, Side::right);
    for (int i = 40; i < 45; ++i) {
      const double acc_r = spike ? (i == 42 ? g + 30.0 : g + 2.0) : g + 30.0;
      const double z_r = spike ? -0.92 : -0.98;  // the spike with the right higher; the throw with it lower
      det.update(frame(0.01 * i, g + 1.0, 4.0, -0.96, acc_r, 8.0, z_r, 0.03));
    }
    EXPECT_EQ(det.output().anchor, Side::right) << (spike ? "spike" : "lower");
  }
}

TEST(SupportLeg, StandingStillIsDoubleSupportAndKeepsTheAnchor) {
  SupportDetector det;
  for (int i = 0; i < 20; ++i) det.update(frame(0.01 * i, g, 0.1, -0.96, g + 6, 5.0, -0.91, 0.0));
  for (int i = 20; i < 60; ++i) det.update(frame(0.01 * i, g, 0.0, -0.96, g, 0.0, -0.96));
  EXPECT_EQ(det.output().label, Support::both);
  EXPECT_EQ(det.output().anchor, Side::left);
  EXPECT_NEAR(det.output().sup_all, 0.5, 1e-9);
}

TEST(SupportLeg, FirstFrameTakesTheLowerFoot) {
  SupportDetector det;
  det.update(frame(0, g, 0, -0.95, g, 0, -0.96));
  EXPECT_EQ(det.output().anchor, Side::right);
}

}  // namespace
}  // namespace mmocap::gait
