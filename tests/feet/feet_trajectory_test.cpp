// Feet-only trajectories in files: foot_*_p{x,y,z} written and read back, no root needed where the feet do.

#include <gtest/gtest.h>

#include "input_error.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "temp_dir.hpp"

namespace mmocap {
namespace {

TEST(FeetTrajectoryCsv, RoundTripWithoutRoot) {
  test::TempDir dir;
  Trajectory t;
  t.time_s = {0.0, 0.01};
  t.p_W_foot[index(Side::right)] = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.123456, -0.5, 0.01)};
  t.contact[index(Side::right)] = {1, 0};
  t.q_WB[index(Segment::foot_r)] = {Eigen::Quaterniond::Identity(), Eigen::Quaterniond(0, 1, 0, 0)};
  const std::string path = dir.file("feet.traj.csv");
  write_trajectory_csv(t, path);
  const Trajectory back = read_trajectory_csv(path, TrajectoryNeeds::root_or_feet);
  EXPECT_FALSE(back.has_root());
  EXPECT_FALSE(back.has_foot(Side::left));
  ASSERT_TRUE(back.has_foot(Side::right));
  EXPECT_NEAR(back.p_W_foot[index(Side::right)][1].x(), 0.123456, 1e-9);
  EXPECT_EQ(back.contact[index(Side::right)][1], 0);
  EXPECT_NEAR(back.q_WB[index(Segment::foot_r)][1].x(), 1.0, 1e-9);
  // A job that lays a root over a truth says what is missing.
  EXPECT_NE(test::input_error_of([&] { read_trajectory_csv(path); }).find("missing columns pelvis_px"),
            std::string::npos);
}

}  // namespace
}  // namespace mmocap
