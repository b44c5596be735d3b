#include "mmocap/io/trajectory_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mmocap/core/error.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

using test::fixture;
using ::testing::HasSubstr;

TEST(TrajectoryCsv, ReadsTruthColumns) {
  const Trajectory t = read_trajectory_csv(fixture("truth_valid.csv"));
  ASSERT_EQ(t.size(), 3u);
  EXPECT_TRUE(t.p_W_root[2].isApprox(Eigen::Vector3d(0.002, 0.0001, -0.0002)));
  EXPECT_EQ(t.phase, (std::vector<Phase>{Phase::stand, Phase::walk, Phase::flight}));
  EXPECT_EQ(t.contact[index(Side::left)], (std::vector<std::uint8_t>{1, 1, 0}));
  EXPECT_EQ(t.contact[index(Side::right)], (std::vector<std::uint8_t>{1, 0, 0}));
  EXPECT_TRUE(t.support.empty());
  EXPECT_EQ(t.q_WB[index(Segment::pelvis)].size(), 3u);
  EXPECT_TRUE(t.q_WB[index(Segment::thigh_l)].empty());
  EXPECT_FALSE(t.has_orientations());
}

TEST(TrajectoryCsv, UnknownPhaseNamesLineAndChoices) {
  try {
    read_trajectory_csv(fixture("truth_bad_phase.csv"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("truth_bad_phase.csv:4: column 'phase': expected one of stand, walk, squat, jump, "
                                    "flight, landing, run, found 'flying'"));
  }
}

TEST(TrajectoryCsv, RoundTripKeepsMicrometresAndNanoseconds) {
  test::TempDir dir;
  Trajectory t;
  for (int i = 0; i < 100; ++i) {
    t.time_s.push_back(3600.0 + 0.01 * i + 1e-9);
    t.p_W_root.emplace_back(12.345678 + 1e-6 * i, -0.000001 * i, 0.95);
    t.phase.push_back(i < 50 ? Phase::walk : Phase::flight);
    t.support.push_back(i % 3 == 0 ? Support::both : (i % 3 == 1 ? Support::left : Support::right));
    for (Side s : kSides) t.contact[index(s)].push_back(static_cast<std::uint8_t>(i % 2));
    for (Segment seg : kSegments) {
      t.q_WB[index(seg)].push_back(
          Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * i + static_cast<double>(index(seg)), Eigen::Vector3d(0.2, -0.5, 1).normalized())));
    }
  }
  write_trajectory_csv(t, dir.file("t.traj.csv"));
  const Trajectory b = read_trajectory_csv(dir.file("t.traj.csv"));
  ASSERT_EQ(b.size(), t.size());
  EXPECT_EQ(b.phase, t.phase);
  EXPECT_EQ(b.support, t.support);
  EXPECT_EQ(b.contact, t.contact);
  ASSERT_TRUE(b.has_orientations());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(b.time_s[i], t.time_s[i], 1e-9);
    EXPECT_LT((b.p_W_root[i] - t.p_W_root[i]).cwiseAbs().maxCoeff(), 0.6e-6);
    for (Segment seg : kSegments) EXPECT_LT(b.q_WB[index(seg)][i].angularDistance(t.q_WB[index(seg)][i]), 1e-8);
  }
}

}  // namespace
}  // namespace mmocap
