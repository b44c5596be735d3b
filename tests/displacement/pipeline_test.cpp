// The whole method on recordings built here: standing still (exact truth: nothing moves), and the command line.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <unistd.h>

#include "mmocap/core/error.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/recording_csv.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/pipeline/estimate.hpp"

namespace mmocap::pipeline {
namespace {

namespace fs = std::filesystem;

Body body_with_mountings() {
  Body body;
  for (auto& s : body.sensors) s.q_BS = Eigen::Quaterniond::Identity();
  return body;
}

// Standing upright, sensors aligned with their segments: each reads +g up, no rotation, a field to the north.
// The pelvis accelerometer has a bias; the noise has seed 11.
Recording standing(double seconds, double rate) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  Recording rec;
  rec.source = "standing";
  for (Segment s : kSegments) rec.sensors.push_back({std::string(name(s)), true, {}});
  const auto count = static_cast<std::size_t>(seconds * rate);
  for (std::size_t i = 0; i < count; ++i) {
    rec.time_s.push_back(static_cast<double>(i) / rate);
    for (auto& s : rec.sensors) {
      ImuSample x;
      x.acc_S = Eigen::Vector3d(0.02 * n(rng), 0.02 * n(rng), 9.81 + 0.02 * n(rng));
      x.gyr_S = Eigen::Vector3d(0.002 * n(rng), 0.002 * n(rng), 0.002 * n(rng));
      x.mag_S = Eigen::Vector3d(20.0, 0.0, -40.0);
      if (s.name == "pelvis") x.acc_S += Eigen::Vector3d(0.05, 0.03, 0.0);
      s.samples.push_back(x);
    }
  }
  return rec;
}

TEST(Pipeline, StandingStillStaysPut) {
  const Recording rec = standing(5.0, 100.0);
  const EstimatePair both = estimate_both(rec, body_with_mountings());
  ASSERT_EQ(both.paper.size(), rec.size());
  double worst = 0.0;
  for (const auto& p : both.paper.p_W_root) worst = std::max(worst, p.norm());
  EXPECT_LT(worst, 0.005);
  for (std::size_t i = 0; i < rec.size(); ++i) {
    EXPECT_EQ(both.paper.phase[i], Phase::stand) << i;
    EXPECT_EQ(both.paper.support[i], Support::both) << i;
  }
  // (A constant accelerometer bias at rest only tilts the filter's vertical, so INT need not drift here.)
  EXPECT_TRUE(both.int_baseline.p_W_root.back().allFinite());
}

TEST(Pipeline, StandingStillAtAnyRateAndWithDroppedSamples) {
  for (double rate : {60.0, 400.0}) {
    Recording rec = standing(3.0, rate);
    rec.sensors[3].samples[rec.size() / 2].acc_S.setConstant(kNaN);  // one foot's packet lost
    rec.sensors[0].samples[rec.size() / 3].gyr_S.setConstant(kNaN);
    const Trajectory t = estimate(rec, body_with_mountings());
    for (const auto& p : t.p_W_root) {
      ASSERT_TRUE(p.allFinite());
      EXPECT_LT(p.norm(), 0.005) << rate;
    }
  }
}

TEST(Pipeline, MissingMountingIsAnInputErrorNamingTheSensor) {
  Body body = body_with_mountings();
  body.sensor(Segment::shank_r).q_BS.reset();
  try {
    (void)estimate(standing(1.0, 100.0), body);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sensors.shank_r.q_segment_sensor"), std::string::npos) << e.what();
  }
}

// --- the command line ---

struct CliRun {
  int rc;
  std::string out;
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string(MMOCAP_CLI) + " " + args + " 2>&1";
  CliRun r{0, {}};
  FILE* p = popen(cmd.c_str(), "r");
  char buf[512];
  while (fgets(buf, sizeof buf, p)) r.out += buf;
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mmocap_pipeline_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    rec_ = (dir_ / "stand.csv").string();
    body_ = (dir_ / "stand.body.json").string();
    traj_ = (dir_ / "stand.traj.csv").string();
    write_recording_csv(standing(3.0, 100.0), rec_);
    write_body_json(body_with_mountings(), body_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string rec_, body_, traj_;
};

TEST_F(Cli, EstimateWritesATrajectoryAndEvaluateReadsIt) {
  CliRun r = run("estimate " + rec_ + " --body " + body_ + " -o " + traj_);
  ASSERT_EQ(r.rc, 0) << r.out;
  // The default is the chain re-anchored on the feet, the most accurate on real walks (docs/METHOD.md).
  EXPECT_NE(r.out.find("method zupt"), std::string::npos) << r.out;
  const Trajectory t = read_trajectory_csv(traj_);
  EXPECT_EQ(t.size(), 300u);
  EXPECT_EQ(t.phase.size(), 300u);
  EXPECT_EQ(t.support.size(), 300u);
  // Never overwrites without --force.
  r = run("estimate " + rec_ + " --body " + body_ + " -o " + traj_);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find("--force"), std::string::npos) << r.out;
  r = run("estimate " + rec_ + " --body " + body_ + " -o " + traj_ + " --method int --force");
  EXPECT_EQ(r.rc, 0) << r.out;
  // The estimate against itself: no error, alignment printed.
  r = run("evaluate " + traj_ + " " + traj_ + " --align start+yaw");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("alignment   start+yaw"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("x 0.000  y 0.000  z 0.000 m"), std::string::npos) << r.out;
}

// --param takes the orientation filters' parameters as ckf.NAME beside the pipeline's, in estimate and reproduce.
TEST_F(Cli, ParamReachesTheOrientationFilters) {
  CliRun r = run("estimate " + rec_ + " --body " + body_ + " -o " + traj_ + " --param ckf.mag_noise=0.6 --param " +
                 "foot_ins.min_still_s=0.1");
  EXPECT_EQ(r.rc, 0) << r.out;
  r = run("estimate " + rec_ + " --body " + body_ + " -o " + traj_ + " --force --param ckf.mag_nois=0.6");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find("--param: unknown ckf parameter 'mag_nois': expected one of gyr_noise,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mag_noise"), std::string::npos) << r.out;
  r = run("reproduce --trials 1 --param nope=1");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find("--param: unknown parameter 'nope': expected ckf.NAME"), std::string::npos) << r.out;
}

TEST_F(Cli, BadInputNamesTheFile) {
  CliRun r = run("estimate " + (dir_ / "missing.csv").string() + " --body " + body_ + " -o " + traj_);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find("missing.csv"), std::string::npos) << r.out;
  r = run("evaluate " + traj_ + " " + traj_ + " --align sideways");
  EXPECT_EQ(r.rc, 2) << r.out;
}

}  // namespace
}  // namespace mmocap::pipeline
