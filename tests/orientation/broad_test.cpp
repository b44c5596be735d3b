// BROAD: the reader, the metric, and the filters' scores on the 8 shared trials (../shared/data/broad).

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

#include "mmocap/core/error.hpp"
#include "mmocap/evaluation/orientation_error.hpp"
#include "mmocap/io/broad_hdf5.hpp"
#include "mmocap/orientation/estimate.hpp"
#include "orientation/scenario.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

using test::kDeg;

const std::array<const char*, 8> kTrials = {
    "02_undisturbed_slow_rotation_B",    "07_undisturbed_fast_rotation_B", "11_undisturbed_slow_translation_B",
    "16_undisturbed_fast_translation_B", "24_disturbed_tapping_A",         "27_disturbed_phone_vibration_B",
    "30_disturbed_stationary_magnet_C",  "33_disturbed_attached_magnet_2cm"};

std::string trial_path(const char* name) { return test::shared_data("broad/") + name + ".hdf5"; }

TEST(OrientationError, SplitsHeadingAndInclination) {
  const Eigen::Quaterniond ref = rotation::exp_map(Eigen::Vector3d(0.3, -0.5, 1.0));
  const OrientationError about_z = orientation_error(rotation::exp_map(Eigen::Vector3d(0, 0, 10 * kDeg)) * ref, ref);
  EXPECT_NEAR(about_z.total_rad, 10 * kDeg, 1e-9);
  EXPECT_NEAR(about_z.heading_rad, 10 * kDeg, 1e-9);
  EXPECT_NEAR(about_z.inclination_rad, 0.0, 1e-6);
  const OrientationError about_x = orientation_error(rotation::exp_map(Eigen::Vector3d(-7 * kDeg, 0, 0)) * ref, ref);
  EXPECT_NEAR(about_x.total_rad, 7 * kDeg, 1e-9);
  EXPECT_NEAR(about_x.heading_rad, 0.0, 1e-9);
  EXPECT_NEAR(about_x.inclination_rad, 7 * kDeg, 1e-9);
  // q and -q are the same orientation.
  EXPECT_NEAR(orientation_error(Eigen::Quaterniond(-ref.coeffs()), ref).total_rad, 0.0, 1e-6);
}

TEST(OrientationError, RmseSkipsNaNAndUnscoredSamples) {
  const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond off = rotation::exp_map(Eigen::Vector3d(0, 0, 2 * kDeg));
  const Eigen::Quaterniond nan(kNaN, kNaN, kNaN, kNaN);
  const std::vector<Eigen::Quaterniond> est = {off, nan, off, rotation::exp_map(Eigen::Vector3d(1, 0, 0))};
  const std::vector<Eigen::Quaterniond> ref = {id, id, nan, id};
  const OrientationRmse r = orientation_rmse(est, ref, {1, 1, 1, 0});
  EXPECT_EQ(r.count, 1u);
  EXPECT_NEAR(r.total_deg, 2.0, 1e-9);
  EXPECT_NEAR(r.heading_deg, 2.0, 1e-9);
}

TEST(BroadReaderSharedData, ReadsATrial) {
  MMOCAP_NEEDS_SHARED_DATA();
  const BroadTrial t = read_broad_hdf5(trial_path(kTrials[0]));
  EXPECT_NEAR(t.rate_hz, 285.714, 1e-2);
  ASSERT_GT(t.samples.size(), 40000u);
  EXPECT_EQ(t.q_ES_opt.size(), t.samples.size());
  EXPECT_EQ(t.movement.size(), t.samples.size());
  std::size_t moving = 0;
  for (auto m : t.movement) moving += m;
  EXPECT_GT(moving, t.samples.size() / 2);
  EXPECT_LT(moving, t.samples.size());
  // At the start the IMU rests: gravity about 9.8 m/s^2, the field some tens of uT.
  EXPECT_NEAR(t.samples[0].acc_S.norm(), 9.8, 0.3);
  EXPECT_GT(t.samples[0].mag_S.norm(), 10.0);
  EXPECT_LT(t.samples[0].mag_S.norm(), 100.0);
  EXPECT_DOUBLE_EQ(t.time_s[1], 1.0 / t.rate_hz);
}

TEST(BroadReaderSharedData, NamesTheFileWhenItIsNotHdf5) {
  MMOCAP_NEEDS_SHARED_DATA();
  const std::string path = test::shared_data("broad/SOURCES.txt");
  try {
    read_broad_hdf5(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": not an HDF5 file (expected a BROAD trial)");
  }
  EXPECT_THROW(read_broad_hdf5("/nonexistent/trial.hdf5"), InputError);
}

struct Score {
  double total = 0, heading = 0, inclination = 0;
};

Score mean_score(const OrientationConfig& config, const char* label) {
  Score s;
  for (const char* name : kTrials) {
    const BroadTrial t = read_broad_hdf5(trial_path(name));
    OrientationConfig c = config;
    c.earth = EarthFrame::enu;
    const OrientationRmse r = orientation_rmse(estimate_orientation(t.time_s, t.samples, c), t.q_ES_opt, t.movement);
    std::printf("%-9s %-36s total %6.3f  heading %6.3f  incl %6.3f deg\n", label, name, r.total_deg, r.heading_deg,
                r.inclination_deg);
    s.total += r.total_deg / kTrials.size();
    s.heading += r.heading_deg / kTrials.size();
    s.inclination += r.inclination_deg / kTrials.size();
  }
  std::printf("%-9s mean total %.3f deg\n", label, s.total);
  return s;
}

// Bounds: what the defaults achieve (docs/ORIENTATION.md) plus a small margin; VQF's causal mean is 2.42.
TEST(BroadSharedData, CkfCausalAndOfflineScores) {
  MMOCAP_NEEDS_SHARED_DATA();
  OrientationConfig c;
  const Score causal = mean_score(c, "causal");
  c.offline = true;
  const Score offline = mean_score(c, "offline");
  EXPECT_LT(causal.total, 2.20);  // 2.157 measured
  EXPECT_LT(offline.total, 1.85);  // 1.792 measured
  EXPECT_LT(offline.total, causal.total);
}

TEST(BroadSharedData, MadgwickScore) {
  MMOCAP_NEEDS_SHARED_DATA();
  OrientationConfig c;
  c.filter = FilterKind::madgwick;
  const Score s = mean_score(c, "madgwick");
  EXPECT_LT(s.total, 5.4);  // 5.24 measured
}

}  // namespace
}  // namespace mmocap
