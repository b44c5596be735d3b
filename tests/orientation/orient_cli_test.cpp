// `mmocap orient` end to end: a recording CSV with any sensor names in, q_ES per sensor out; BROAD's table.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "orientation/scenario.hpp"
#include "run_cli.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

using test::kDeg;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::vector<std::string> data_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  }
  return lines;
}

// Two sensors with free names: "wrist" with a magnetometer, "chest" without; one dropped sample.
std::string write_recording(const test::TempDir& dir, test::Scenario& wrist, test::Scenario& chest) {
  wrist.q0_NS = rotation::exp_map(Eigen::Vector3d(0.2, -0.1, 0.7));
  wrist.omega_S = Eigen::Vector3d(0.3, -0.2, 0.5);
  chest.q0_NS = rotation::exp_map(Eigen::Vector3d(-0.1, 0.3, 0.0));
  const std::string path = dir.file("rec.csv");
  std::ofstream out(path);
  out << "# rate_hz=100\ntime,wrist_acc_x,wrist_acc_y,wrist_acc_z,wrist_gyr_x,wrist_gyr_y,wrist_gyr_z,wrist_mag_x,"
         "wrist_mag_y,wrist_mag_z,chest_acc_x,chest_acc_y,chest_acc_z,chest_gyr_x,chest_gyr_y,chest_gyr_z\n";
  for (int i = 0; i <= 1000; ++i) {
    const double t = i / 100.0;
    const ImuSample w = wrist.sample(t), c = chest.sample(t);
    out << fmt::format("{:.2f}", t);
    for (const auto* v : {&w.acc_S, &w.gyr_S, &w.mag_S}) out << fmt::format(",{:.12g},{:.12g},{:.12g}", v->x(), v->y(), v->z());
    if (i == 500) {
      out << ",,,,,,";  // chest dropped this sample
    } else {
      for (const auto* v : {&c.acc_S, &c.gyr_S}) out << fmt::format(",{:.12g},{:.12g},{:.12g}", v->x(), v->y(), v->z());
    }
    out << "\n";
  }
  return path;
}

TEST(OrientCli, WritesEachSensorsOrientation) {
  test::TempDir dir;
  test::Scenario wrist, chest;
  const std::string in = write_recording(dir, wrist, chest);
  const std::string out = dir.file("q.csv");
  const auto r = test::run_cli("orient " + in + " -o " + out + " --earth enu");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto lines = data_lines(out);
  ASSERT_EQ(lines.size(), 1002u);
  EXPECT_EQ(lines[0], "time,wrist_qw,wrist_qx,wrist_qy,wrist_qz,chest_qw,chest_qx,chest_qy,chest_qz");
  const auto last = split(lines.back());
  ASSERT_EQ(last.size(), 9u);
  const Eigen::Quaterniond q_wrist(std::stod(last[1]), std::stod(last[2]), std::stod(last[3]), std::stod(last[4]));
  const Eigen::Quaterniond q_ENU_N(std::sqrt(0.5), 0, 0, std::sqrt(0.5));
  EXPECT_LT(q_wrist.angularDistance(q_ENU_N * wrist.q_NS(10.0)), 0.2 * kDeg);
  // The chest has no magnetometer: only its inclination is defined.
  const Eigen::Quaterniond q_chest(std::stod(last[5]), std::stod(last[6]), std::stod(last[7]), std::stod(last[8]));
  EXPECT_LT(test::tilt_error(q_chest, chest.q0_NS), 0.2 * kDeg);
}

TEST(OrientCli, RefusesToOverwriteWithoutForce) {
  test::TempDir dir;
  test::Scenario wrist, chest;
  const std::string in = write_recording(dir, wrist, chest);
  const std::string out = dir.file("q.csv");
  { std::ofstream(out) << "precious\n"; }
  const auto r = test::run_cli("orient " + in + " -o " + out + " --filter madgwick");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find(out), std::string::npos) << r.output;
  EXPECT_EQ(data_lines(out).front(), "precious");
  const auto forced = test::run_cli("orient " + in + " -o " + out + " --filter madgwick --offline --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(data_lines(out).size(), 1002u);
}

TEST(OrientCli, RejectsAnUnknownParameter) {
  test::TempDir dir;
  test::Scenario wrist, chest;
  const std::string in = write_recording(dir, wrist, chest);
  const auto r = test::run_cli("orient " + in + " -o " + dir.file("q.csv") + " --param tau=3");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--param: unknown ckf parameter 'tau'"), std::string::npos) << r.output;
}

TEST(OrientCliSharedData, PrintsTheBroadTable) {
  MMOCAP_NEEDS_SHARED_DATA();
  const std::string trial = test::shared_data("broad/11_undisturbed_slow_translation_B.hdf5");
  const auto r = test::run_cli("orient --broad " + trial);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("trial"), std::string::npos);
  EXPECT_NE(r.output.find("11_undisturbed_slow_translation_B"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("mean (deg RMSE)"), std::string::npos) << r.output;
}

// --body-worn runs the filter the pipeline uses (body_worn_ckf_params): another heading weighting, so another
// score on the same trial, and the output file says which.
TEST(OrientCliSharedData, BodyWornSelectsThePipelinesParameters) {
  MMOCAP_NEEDS_SHARED_DATA();
  const std::string trial = test::shared_data("broad/07_undisturbed_fast_rotation_B.hdf5");
  const auto mean_line = [](const std::string& out) { return out.substr(out.find("mean (deg RMSE)")); };
  const auto plain = test::run_cli("orient --broad " + trial);
  const auto body = test::run_cli("orient --broad " + trial + " --body-worn");
  const auto same = test::run_cli("orient --broad " + trial + " --param mag_noise=5");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  ASSERT_EQ(body.exit_code, 0) << body.output;
  EXPECT_NE(mean_line(plain.output), mean_line(body.output));
  EXPECT_EQ(mean_line(same.output), mean_line(body.output));
  test::TempDir dir;
  const auto csv = test::run_cli("orient " + trial + " -o " + dir.file("q.csv") + " --body-worn");
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  std::ifstream in(dir.file("q.csv"));
  std::string first;
  std::getline(in, first);
  EXPECT_NE(first.find("body-worn=yes"), std::string::npos) << first;
}

TEST(OrientCliSharedData, TurnsABroadTrialIntoACsv) {
  MMOCAP_NEEDS_SHARED_DATA();
  test::TempDir dir;
  const std::string trial = test::shared_data("broad/11_undisturbed_slow_translation_B.hdf5");
  const auto r = test::run_cli("orient " + trial + " -o " + dir.file("q.csv") + " --no-mag --earth ned");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto lines = data_lines(dir.file("q.csv"));
  EXPECT_EQ(lines.front(), "time,imu_qw,imu_qx,imu_qy,imu_qz");
  EXPECT_GT(lines.size(), 40000u);
}

}  // namespace
}  // namespace mmocap
