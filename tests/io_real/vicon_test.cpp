// Vicon CSV truth and the MVN BVH as a peer trajectory on neura-s02: the segment frames checked against the
// joint centres, the lengths, and MVN's error against the Vicon root as the issue states it (start aligned, one
// best constant yaw): 0.134 m horizontal (x 0.119, y 0.062, z 0.012), end 0.30 m over 7.76 m.

#include "mmocap/io/vicon_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "mmocap/core/error.hpp"
#include "mmocap/evaluation/align.hpp"
#include "mmocap/io/bvh_trajectory.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

const std::string kNeura = test::shared_data("neura-s02");
const std::string kVicon = kNeura + "/vicon/S02-Trial-Walk-1.csv";
const std::string kMvn = kNeura + "/xsens/S02-Trial-Walk-1.bvh";

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }
double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return deg(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
}

TEST(ViconRealSharedData, ReadsTheToolboxCsv) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto v = read_vicon_csv(kVicon);
  EXPECT_EQ(v.size(), 955u);
  EXPECT_EQ(v.rate_hz, 100.0);
  EXPECT_NEAR(v.time_s.back(), 9.54, 1e-12);
  ASSERT_TRUE(v.idx.has_value());
  EXPECT_EQ(v.idx->first, 1120u);
  EXPECT_EQ(v.idx->second, 2074u);
  EXPECT_EQ(v.points.size(), 9u);  // PELV, and hip, knee, ankle, toe of each leg
  EXPECT_EQ(v.rotations.size(), 7u);
  // First row, as printed in the file.
  EXPECT_EQ(v.require_point("LFEP")[0].x(), 0.114057138426168);
  // SOURCES.txt: PELV x -0.07..0.27, y -1.95..2.41, z 0.90..0.98 m.
  double lo_y = 1e9, hi_y = -1e9;
  for (const auto& p : v.require_point("PELV")) {
    lo_y = std::min(lo_y, p.y());
    hi_y = std::max(hi_y, p.y());
  }
  EXPECT_NEAR(lo_y, -1.95, 0.01);
  EXPECT_NEAR(hi_y, 2.41, 0.01);
}

TEST(ViconRealSharedData, SegmentFramesAreMmocapsB) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto v = read_vicon_csv(kVicon);
  const auto t = vicon_truth(v);
  ASSERT_TRUE(t.has_orientations());
  EXPECT_EQ(t.p_W_root[0], Eigen::Vector3d::Zero());
  for (std::size_t i : {0u, 200u, 400u, 700u}) {
    const auto& P = [&](const char* n) { return v.require_point(n)[i]; };
    // Thigh and shank z run from the distal to the proximal joint centre.
    EXPECT_LT(angle_deg(t.q_WB[index(Segment::thigh_l)][i] * Eigen::Vector3d::UnitZ(), P("LFEP") - P("LFEO")), 0.1);
    EXPECT_LT(angle_deg(t.q_WB[index(Segment::shank_r)][i] * Eigen::Vector3d::UnitZ(), P("RFEO") - P("RTIO")), 0.1);
    // Pelvis y points from the right to the left hip joint centre (its frame comes from the pelvis markers).
    EXPECT_LT(angle_deg(t.q_WB[index(Segment::pelvis)][i] * Eigen::Vector3d::UnitY(), P("LFEP") - P("RFEP")), 6.0);
    // Foot x points forward along the foot (ankle -> toe marker, levelled by ~10 degrees), z up.
    const Eigen::Vector3d x_foot = t.q_WB[index(Segment::foot_l)][i] * Eigen::Vector3d::UnitX();
    EXPECT_LT(angle_deg(x_foot, P("LTOE") - P("LTIO")), 20.0) << i;
  }
  // At the first frame the feet stand flat: x level, z up.
  for (Segment f : {Segment::foot_l, Segment::foot_r}) {
    EXPECT_NEAR((t.q_WB[index(f)][0] * Eigen::Vector3d::UnitX()).z(), 0.0, 1e-9);
    EXPECT_GT((t.q_WB[index(f)][0] * Eigen::Vector3d::UnitZ()).z(), 0.97);
  }
}

TEST(ViconRealSharedData, MvnAgainstViconRoot) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto truth = vicon_truth(read_vicon_csv(kVicon));
  const auto mvn = bvh_trajectory(read_bvh(kMvn), mvn_neura_s02_options());
  ASSERT_EQ(truth.size(), 955u);
  ASSERT_EQ(mvn.size(), 955u);
  EXPECT_TRUE(mvn.has_orientations());
  // Both on the IMU recording's time axis: row 1119 at 11.19 s (Vicon from its idx=1120,2074 comment).
  EXPECT_NEAR(truth.time_s.front(), 11.19, 1e-9);
  EXPECT_NEAR(mvn.time_s.front(), 11.19, 1e-9);
  EXPECT_NEAR(truth.time_s.back(), mvn.time_s.back(), 1e-9);
  const auto e = calc_path_errors(mvn, truth);
  // Measured: yaw 20.57 deg, 0.1342 (x 0.1190, y 0.0621, z 0.0120), end 0.297, path 7.760 m.
  EXPECT_NEAR(e.rmse_horizontal_m, 0.134, 0.001);
  EXPECT_NEAR(e.rmse_x_m, 0.119, 0.001);
  EXPECT_NEAR(e.rmse_y_m, 0.062, 0.001);
  EXPECT_NEAR(e.rmse_z_m, 0.012, 0.001);
  EXPECT_NEAR(e.end_error_m, 0.30, 0.01);
  EXPECT_NEAR(e.truth_path_length_m, 7.76, 0.01);
  EXPECT_NEAR(deg(e.yaw_rad), 20.6, 0.1);
}

TEST(ViconRealSharedData, StandingLengths) {
  MMOCAP_NEEDS_SHARED_DATA();
  const auto l = measure_vicon_lengths(read_vicon_csv(kVicon), 10);
  EXPECT_NEAR(l.thigh_l_m, 0.4165, 0.001);
  EXPECT_NEAR(l.hip_width_m, 0.185, 0.002);
  EXPECT_NEAR(l.ankle_height_l_m, 0.082, 0.002);
}

TEST(Align, BestYawIsExactForARotatedPath) {
  std::vector<Eigen::Vector3d> truth, est;
  const Eigen::AngleAxisd turn(-0.3, Eigen::Vector3d::UnitZ());
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d p(0.1 * i, 0.02 * i * i * 0.01, 0.01 * std::sin(i));
    truth.push_back(p + Eigen::Vector3d(5, 6, 1));
    est.push_back(turn * p + Eigen::Vector3d(-1, 2, 0.0));
  }
  const auto e = calc_path_errors(est, truth);
  EXPECT_NEAR(e.yaw_rad, 0.3, 1e-12);
  EXPECT_NEAR(e.rmse_horizontal_m, 0.0, 1e-12);
  EXPECT_NEAR(e.rmse_z_m, 0.0, 1e-12);
}

// ---- bad input ---------------------------------------------------------------------------------------------

std::string error_of(const std::string& text) {
  test::TempDir dir;
  const auto p = dir.file("v.csv");
  std::ofstream(p, std::ios::binary) << text;
  try {
    read_vicon_csv(p);
  } catch (const InputError& e) {
    std::string s = e.what();
    return s.starts_with(p) ? "v.csv" + s.substr(p.size()) : s;
  }
  return "(no error)";
}

TEST(ViconBad, Messages) {
  EXPECT_EQ(error_of("// posUnit=m\nLFEP_1,LFEP_2,LFEP_3\n1,2,3\n"),
            "v.csv: no '// fs=<rate in Hz>' comment: the file's rows cannot be timed");
  EXPECT_EQ(error_of("// fs=100\nLFEP_1,LFEP_2\n1,2\n"),
            "v.csv: missing column 'LFEP_3' in the header (the file has LFEP_1...; a point needs 3 columns)");
  EXPECT_EQ(error_of("// fs=100\nLFEP_1,LFEP_2,LFEP_3\n1,x,3\n"), "v.csv:3: column 'LFEP_2': expected a number, found 'x'");
  EXPECT_EQ(error_of("// fs=100\nqRPV_1,qRPV_2,qRPV_3,qRPV_4\n1,0,0,0.5\n"),
            "v.csv:3: columns qRPV_1..4: expected a unit quaternion (w, x, y, z), its norm is 1.118034");
  EXPECT_EQ(error_of("// fs=100 posUnit=cm\nLFEP_1,LFEP_2,LFEP_3\n1,2,3\n"), "v.csv: comment 'posUnit=cm': expected m or mm");
  EXPECT_EQ(error_of("// fs=100\nLFEP_1,LFEP_2,LFEP_3\n1,2,3\n4,5"),
            "v.csv:4: expected 3 fields as in the header, found 2 (truncated last line)");
}

}  // namespace
}  // namespace mmocap

#include "mmocap/io/trajectory_input.hpp"

namespace mmocap {
namespace {

TEST(TrajectoryInputSharedData, EveryFormatGivesTheSameRoot) {
  MMOCAP_NEEDS_SHARED_DATA();
  EXPECT_EQ(find_trajectory_format("vicon-csv"), TrajectoryFormat::vicon_csv);
  EXPECT_EQ(find_trajectory_format("bvh"), TrajectoryFormat::bvh);
  EXPECT_EQ(find_trajectory_format("c3d"), std::nullopt);
  const auto vicon = read_trajectory_input({kVicon, TrajectoryFormat::vicon_csv, {}});
  const auto mvn = read_trajectory_input({kMvn, TrajectoryFormat::bvh, mvn_neura_s02_options()});
  EXPECT_EQ(vicon.size(), mvn.size());
  EXPECT_NEAR(calc_path_errors(mvn, vicon).rmse_horizontal_m, 0.134, 0.001);
  // A crop outside the clip is refused.
  auto bad = mvn_neura_s02_options();
  bad.first_frame = 2000;
  try {
    read_trajectory_input({kMvn, TrajectoryFormat::bvh, bad});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              kMvn + ": frames 2000..2955 (0-based, end excluded) are outside the clip's 2503");
  }
}

}  // namespace
}  // namespace mmocap
