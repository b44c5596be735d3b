// The least-motion instants of a foot that the still test never passes (displacement/rolling_rest.hpp), on a
// synthetic rolling gait: each cycle a swing (large rate, |f| far from g) and a contact whose rate only dips to
// 0.8 rad/s (never under the still test's 0.5 rad/s) with |f| near g at its least.

#include "mmocap/displacement/rolling_rest.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mmocap/core/physics.hpp"

namespace mmocap::displacement {
namespace {

constexpr double kRate_hz = 200.0;

struct Series {
  std::vector<double> t;
  std::vector<ImuSample> imu;
  std::vector<std::uint8_t> standing;
};

// stand_s of stillness, then `cycles` cycles of cycle_s, each with its contact's least motion at k * cycle_s +
// contact_at_s after the stand; the rate in the contact never goes under min_rate_rad_s.
Series rolling_gait(int cycles, double cycle_s, double contact_at_s, double stand_s, double min_rate_rad_s) {
  Series s;
  const double end = stand_s + cycles * cycle_s;
  for (int i = 0; i / kRate_hz < end; ++i) {
    const double t = i / kRate_hz;
    ImuSample x;
    x.gyr_S.setZero();
    x.acc_S = Eigen::Vector3d(0, 0, kGravity_mps2);
    if (t >= stand_s) {
      const double u = std::fmod(t - stand_s, cycle_s);
      // Distance in the cycle from the contact's least-motion instant, as a phase in [-pi, pi].
      const double phase = 2 * std::numbers::pi * (u - contact_at_s) / cycle_s;
      const double swing = 0.5 * (1 - std::cos(phase));  // 0 at the contact, 1 mid-swing
      x.gyr_S = Eigen::Vector3d(0.3 * swing, min_rate_rad_s + 6.0 * swing, 0.0);
      x.acc_S = Eigen::Vector3d(12.0 * swing, 0, kGravity_mps2 + 15.0 * swing);
    }
    s.t.push_back(t);
    s.imu.push_back(x);
    s.standing.push_back(t < stand_s ? 1 : 0);
  }
  return s;
}

TEST(RollingRest, OneInstantPerCycleAtTheContactsLeastMotion) {
  const double stand = 1.0, cycle = 0.9, at = 0.45;
  const Series s = rolling_gait(8, cycle, at, stand, 0.8);
  const auto found = find_rolling_rest(s.t, s.imu, s.standing, kGravity_mps2);
  // Every contact is found (the last has its swing's peak at the recording's end), within 10 ms.
  ASSERT_EQ(found.size(), 8u);
  for (std::size_t k = 0; k < found.size(); ++k) {
    EXPECT_NEAR(s.t[found[k]], stand + static_cast<double>(k) * cycle + at, 0.01) << "cycle " << k;
  }
}

TEST(RollingRest, ShortSwingsAreNotSearched) {
  // The still test stands the foot at every contact: its swings are 0.5 s, under min_swing_s.
  Series s = rolling_gait(8, 0.9, 0.45, 1.0, 0.0);
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (s.imu[i].gyr_S.norm() < 0.5) s.standing[i] = 1;
  }
  EXPECT_TRUE(find_rolling_rest(s.t, s.imu, s.standing, kGravity_mps2).empty());
}

TEST(RollingRest, ASteadyTurnOrAPauseHasNoCycle) {
  Series s = rolling_gait(0, 0.9, 0.45, 1.0, 0.0);
  for (int i = 0; i < 800; ++i) {  // 4 s turning at 1 rad/s, |f| = g
    ImuSample x;
    x.gyr_S = Eigen::Vector3d(0, 0, 1.0);
    x.acc_S = Eigen::Vector3d(0, 0, kGravity_mps2);
    s.t.push_back(s.t.back() + 1 / kRate_hz);
    s.imu.push_back(x);
    s.standing.push_back(0);
  }
  EXPECT_TRUE(find_rolling_rest(s.t, s.imu, s.standing, kGravity_mps2).empty());
}

TEST(RollingRest, TheSensorMovesAtOmegaCrossItsHeightAboveTheContact) {
  // A foot pitching forward at 2 rad/s about its contact 5 cm under the sensor: the sensor moves forward at
  // 0.1 m/s; turned by 90 degrees about z, the same in W's y.
  const Eigen::Vector3d omega_S(0.0, 2.0, 0.0);
  EXPECT_TRUE(rolling_velocity(Eigen::Quaterniond::Identity(), omega_S, 0.05).isApprox(Eigen::Vector3d(0.1, 0, 0)));
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(rolling_velocity(yaw, omega_S, 0.05).isApprox(Eigen::Vector3d(0, 0.1, 0), 1e-12));
  // A turn about the vertical moves a sensor right above its contact not at all.
  EXPECT_TRUE(rolling_velocity(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 3), 0.05).isZero());
}

}  // namespace
}  // namespace mmocap::displacement
