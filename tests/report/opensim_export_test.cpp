// OpenSim exports (io/opensim.hpp): OpenSense's orientation file and the root's motion file, checked line by
// line against the format OpenSim's STO/MOT adapters read, read back by our reader, and the frame change to
// OpenSim's Y-up ground checked on turns whose result is known.

#include "mmocap/io/opensim.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "mmocap/core/error.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/bvh_export.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "report/synthetic.hpp"
#include "run_cli.hpp"
#include "temp_dir.hpp"

namespace mmocap {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

Body body_with_mountings(const Eigen::Quaterniond& q_BS) {
  Body b;
  for (auto& s : b.sensors) s.q_BS = q_BS;
  return b;
}

TEST(OpenSimExport, HeaderAndColumnsAreOpenSensesOrientationFormat) {
  const Trajectory t = test::synthetic_walk();
  const std::string sto = make_opensense_orientations(t, body_with_mountings(Eigen::Quaterniond::Identity()), "walk");
  const auto lines = lines_of(sto);
  ASSERT_GT(lines.size(), 6u);
  EXPECT_EQ(std::vector<std::string>(lines.begin(), lines.begin() + 6),
            (std::vector<std::string>{
                "DataRate=100.000000", "DataType=Quaternion", "version=3", "OpenSimVersion=4.5", "endheader",
                "time\tpelvis_imu\tfemur_r_imu\ttibia_r_imu\tcalcn_r_imu\tfemur_l_imu\ttibia_l_imu\tcalcn_l_imu"}));
  EXPECT_EQ(lines.size(), 6 + t.size());
  // A row: the time, then seven tab-separated quaternions of four comma-separated numbers.
  std::istringstream row(lines[6]);
  std::vector<std::string> fields;
  for (std::string f; std::getline(row, f, '\t');) fields.push_back(f);
  ASSERT_EQ(fields.size(), 8u);
  EXPECT_EQ(fields[0], "0.000000");
  EXPECT_EQ(std::count(fields[1].begin(), fields[1].end(), ','), 3);
}

TEST(OpenSimExport, OrientationsAreTheSensorsInOpenSimsYUpGround) {
  // Turned 90 degrees to the left about W's vertical is turned 90 degrees about G's y (up); a sensor mounted
  // upside down (180 degrees about the segment's x) is that turn times the mounting.
  Trajectory t;
  t.time_s = {0.0, 0.01};
  t.p_W_root = {Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 2.0, 0.1)};
  const Eigen::Quaterniond left90(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
  for (auto& seg : t.q_WB) seg = {Eigen::Quaterniond::Identity(), left90};
  const Eigen::Quaterniond flip(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()));
  test::TempDir dir;
  const std::string path = dir.file("walk.sto");
  const Body body = body_with_mountings(flip);
  { std::ofstream(path) << make_opensense_orientations(t, body, "walk"); }
  const OpenSenseOrientations o = read_opensense_orientations(path);
  EXPECT_NEAR(o.data_rate_hz, 100.0, 1e-9);
  ASSERT_EQ(o.imu_names.size(), 7u);
  EXPECT_EQ(o.imu_names[0], "pelvis_imu");
  EXPECT_EQ(o.imu_names[6], "calcn_l_imu");
  ASSERT_EQ(o.time_s.size(), 2u);
  // The sensor's axes at the second sample, in G: its x (along the segment's x, forward at the start) points
  // left after the turn, W_y = -G_z; its z (upside down) points down, -G_y.
  for (std::size_t c = 0; c < 7; ++c) {
    EXPECT_NEAR((o.q_GS[c][1] * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-8) << o.imu_names[c];
    EXPECT_NEAR((o.q_GS[c][1] * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-8) << o.imu_names[c];
    EXPECT_NEAR((o.q_GS[c][0] * Eigen::Vector3d::UnitX() - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-8) << "forward";
  }
  // The root's motion: W (1, 2, 0.1) is G (1, 0.1 + standing height, -2).
  const std::string mot = dir.file("walk.mot");
  { std::ofstream(mot) << make_opensim_root_motion(t, body, "walk.mot"); }
  const auto lines = lines_of(make_opensim_root_motion(t, body, "walk.mot"));
  ASSERT_GT(lines.size(), 7u);
  EXPECT_EQ(std::vector<std::string>(lines.begin(), lines.begin() + 7),
            (std::vector<std::string>{"walk.mot", "version=1", "nRows=2", "nColumns=4", "inDegrees=no", "endheader",
                                      "time\tpelvis_tx\tpelvis_ty\tpelvis_tz"}));
  const OpenSimTable m = read_opensim_motion(mot);
  ASSERT_EQ(m.labels, (std::vector<std::string>{"pelvis_tx", "pelvis_ty", "pelvis_tz"}));
  EXPECT_FALSE(m.in_degrees);
  EXPECT_NEAR(m.columns[0][1], 1.0, 1e-6);
  EXPECT_NEAR(m.columns[1][1], 0.1 + standing_height(body), 1e-6);
  EXPECT_NEAR(m.columns[2][1], -2.0, 1e-6);
  EXPECT_NEAR(m.columns[1][0], standing_height(body), 1e-6) << "the soles on the floor at the start";
}

TEST(OpenSimExport, ReadsBackEverySampleOfAWalk) {
  const Trajectory t = test::synthetic_walk();
  const Eigen::Quaterniond q_BS = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized();
  const Body body = body_with_mountings(q_BS);
  test::TempDir dir;
  const std::string path = dir.file("walk.sto");
  { std::ofstream(path) << make_opensense_orientations(t, body, "walk"); }
  const OpenSenseOrientations o = read_opensense_orientations(path);
  ASSERT_EQ(o.time_s.size(), t.size());
  const Eigen::Quaterniond q_GW = q_opensim_ground_from_w();
  double worst = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(o.time_s[i], t.time_s[i], 1e-6);
    worst = std::max(worst, o.q_GS[1][i].angularDistance(q_GW * t.q_WB[index(Segment::thigh_r)][i] * q_BS));
    worst = std::max(worst, o.q_GS[6][i].angularDistance(q_GW * t.q_WB[index(Segment::foot_l)][i] * q_BS));
  }
  EXPECT_LT(worst, 1e-8);
}

TEST(OpenSimExport, ARejectedFileNamesItsLine) {
  test::TempDir dir;
  const std::string path = dir.file("bad.sto");
  const auto message = [&](const std::string& text) {
    { std::ofstream(path) << text; }
    try {
      read_opensense_orientations(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message("DataType=Quaternion\ntime\tpelvis_imu\n0\t1,0,0,0\n"), HasSubstr("endheader"));
  EXPECT_THAT(message("DataType=Vec3\nendheader\ntime\tpelvis_imu\n0\t1,0,0\n"), HasSubstr("DataType=Quaternion"));
  EXPECT_THAT(message("DataType=Quaternion\nendheader\nframe\tpelvis_imu\n"), HasSubstr("'time' first"));
  const std::string bad_row = message("DataType=Quaternion\nendheader\ntime\tpelvis_imu\n0\t1,0,0,0\n0.01\t1,0,0\n");
  EXPECT_THAT(bad_row, HasSubstr("bad.sto"));
  EXPECT_THAT(bad_row, HasSubstr(":5"));
  EXPECT_THAT(bad_row, HasSubstr("w,x,y,z"));
  EXPECT_THAT(message("DataType=Quaternion\nendheader\ntime\tpelvis_imu\n0\t1,0,x,0\n"), HasSubstr("expected a number"));
  Trajectory no_q = test::synthetic_walk();
  for (auto& seg : no_q.q_WB) seg.clear();
  EXPECT_THROW(make_opensense_orientations(no_q, body_with_mountings(Eigen::Quaterniond::Identity()), "walk"), InputError);
  EXPECT_THROW(make_opensense_orientations(test::synthetic_walk(), Body{}, "walk"), InputError) << "no mountings";
}

// The tables are read line by line with the CSV readers' bound (1 MiB a line, io/input_limits.hpp): a file with
// no line end, or a device that never ends, is refused naming the file and the line, not read into memory whole.
TEST(OpenSimExport, ALineLongerThanTheBoundIsRefusedNamingItsLine) {
  test::TempDir dir;
  const std::string path = dir.file("long.mot");
  const auto message = [&](const auto& read) {
    try {
      read(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  { std::ofstream(path) << "inDegrees=yes\n" << std::string(std::size_t{3} << 20, 'x'); }
  EXPECT_THAT(message(read_opensim_motion), AllOf(HasSubstr("long.mot:2"), HasSubstr("a line longer than 1048576")));
  {
    std::ofstream(path) << "DataType=Quaternion\nendheader\ntime\tpelvis_imu\n0\t"
                        << std::string(std::size_t{2} << 20, '1');
  }
  EXPECT_THAT(message(read_opensense_orientations), AllOf(HasSubstr("long.mot:4"), HasSubstr("a line longer")));
  EXPECT_THAT(message([](const std::string&) { read_opensim_motion("/dev/zero"); }),
              HasSubstr("/dev/zero:1: a line longer"));
}

TEST(OpenSimExport, CommandWritesBothFilesAndRefusesToOverwrite) {
  test::TempDir dir;
  const std::string traj = dir.file("walk.traj.csv"), body = dir.file("walk.body.json");
  write_trajectory_csv(test::synthetic_walk(), traj);
  { std::ofstream(body) << test::kBodyWithMountings; }
  const std::string cmd = "export-opensim " + traj + " --body " + body + " -o " + dir.file("walk.sto");
  const auto r = test::run_cli(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.file("walk.mot")));
  EXPECT_EQ(read_opensense_orientations(dir.file("walk.sto")).time_s.size(), test::synthetic_walk().size());
  const auto again = test::run_cli(cmd);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_THAT(again.output, HasSubstr("exists already"));
  const auto wrong = test::run_cli("export-opensim " + traj + " --body " + body + " -o " + dir.file("walk.csv"));
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_THAT(wrong.output, HasSubstr(".sto"));
}

}  // namespace
}  // namespace mmocap
