// `mmocap simulate` end to end: the three files, byte-identical for a seed, read back by the project's readers;
// overwrite protection; errors that name the flag.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "mmocap/io/body_json.hpp"
#include "mmocap/io/recording_csv.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

namespace fs = std::filesystem;

struct Result {
  int code = 0;
  std::string output;
};

Result run_cli(const std::string& args) {
  const std::string cmd = std::string(MMOCAP_CLI) + " " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return {-1, "popen failed"};
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class SimulateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mmocap_sim_cli_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(SimulateCli, ListNamesEveryScenario) {
  const Result r = run_cli("simulate --list");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* s : {"stand", "walk-line", "walk-circle", "walk-backward", "side-step", "jump-vertical",
                        "jump-forward", "squat", "run", "compound", "hops", "jumping-jacks", "jump-rope",
                        "figure-eight", "start-stop", "--bvh"}) {
    EXPECT_NE(("\n" + r.output).find(std::string("\n") + s + " "), std::string::npos) << s << "\n" << r.output;
  }
}

// The BVH flags: bad values named, and only with --bvh; the old scenario name still runs.
TEST_F(SimulateCli, BvhFlagsAndOldNamesSharedData) {
  MMOCAP_NEEDS_SHARED_DATA();
  const std::string clip = test::shared_data("bvh/cmu_09_03_run.bvh");
  Result r = run_cli("simulate --bvh " + clip + " --bvh-unit feet -o " + at("u"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("--bvh-unit: expected m, cm, mm, inch or asf, got 'feet'"), std::string::npos) << r.output;
  r = run_cli("simulate --bvh " + clip + " --bvh-up x -o " + at("u"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("--bvh-up: expected y or z, got 'x'"), std::string::npos) << r.output;
  r = run_cli("simulate walk-line --bvh-start 1 -o " + at("u"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("need --bvh FILE"), std::string::npos) << r.output;
  r = run_cli("simulate run --speed 7 -o " + at("u"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("--speed: expected a running speed in [2.5, 5] m/s"), std::string::npos) << r.output;
  // 09_03 with its glitch frames cut off, in ASF units given explicitly.
  r = run_cli("simulate --bvh " + clip + " --bvh-end 125 --bvh-unit asf --bvh-up y -o " + at("ok"));
  EXPECT_EQ(r.code, 0) << r.output;
  r = run_cli("simulate walk-sideways -o " + at("side") + " --duration 4");
  EXPECT_EQ(r.code, 0) << r.output;
}

TEST_F(SimulateCli, WritesThreeReadableFilesByteIdenticalPerSeed) {
  const std::string flags = " --seed 5 --noise mems --mag-disturbance --drop-rate 0.01 --jitter 0.0005";
  ASSERT_EQ(run_cli("simulate jump-vertical -o " + at("a") + flags).code, 0);
  ASSERT_EQ(run_cli("simulate jump-vertical -o " + at("b") + flags).code, 0);
  ASSERT_EQ(run_cli("simulate jump-vertical -o " + at("c") + " --seed 6 --noise mems").code, 0);
  for (const char* ext : {".csv", ".truth.csv", ".body.json"}) {
    const std::string a = slurp(at(std::string("a") + ext)), b = slurp(at(std::string("b") + ext));
    EXPECT_FALSE(a.empty()) << ext;
    EXPECT_EQ(a, b) << ext;
  }
  EXPECT_NE(slurp(at("a.csv")), slurp(at("c.csv")));

  const Recording rec = read_recording_csv(at("a.csv"));
  const auto sensors = require_body_sensors(rec);
  for (const SensorSeries* s : sensors) EXPECT_TRUE(s->has_mag_channels);
  const Trajectory truth = read_trajectory_csv(at("a.truth.csv"));
  EXPECT_TRUE(truth.has_orientations());
  EXPECT_EQ(truth.phase.size(), truth.size());
  EXPECT_EQ(truth.contact[0].size(), truth.size());
  EXPECT_GE(truth.size(), rec.size());
  const Body body = read_body_json(at("a.body.json"));
  EXPECT_TRUE(body.has_all_mountings());
  EXPECT_NE(body.leg(Side::left).thigh_length_m, 0.45);  // tape-measure error
  EXPECT_NEAR(body.leg(Side::left).thigh_length_m, 0.45, 0.05);
}

// Readings are interval means unless --sampling point says otherwise, and the recording's metadata says which;
// the truth is the same motion either way.
TEST_F(SimulateCli, SamplingIsIntervalMeansByDefaultAndRecorded) {
  ASSERT_EQ(run_cli("simulate jump-vertical --seed 3 -o " + at("m")).code, 0);
  ASSERT_EQ(run_cli("simulate jump-vertical --seed 3 --sampling point -o " + at("p")).code, 0);
  ASSERT_EQ(run_cli("simulate jump-vertical --seed 3 --sampling mean -o " + at("e")).code, 0);
  EXPECT_EQ(slurp(at("m.csv")), slurp(at("e.csv")));
  EXPECT_EQ(slurp(at("m.truth.csv")), slurp(at("p.truth.csv")));
  const Recording mean = read_recording_csv(at("m.csv")), point = read_recording_csv(at("p.csv"));
  auto has = [](const Recording& r, const std::string& line) {
    return std::find(r.metadata.begin(), r.metadata.end(), line) != r.metadata.end();
  };
  EXPECT_TRUE(has(mean, "sampling=mean"));
  EXPECT_TRUE(has(point, "sampling=point"));
  ASSERT_EQ(mean.size(), point.size());
  // The jump's push-off and landing change the acceleration within a sample interval: the two differ there.
  double largest = 0.0;
  const auto& a = mean.find("pelvis")->samples;
  const auto& b = point.find("pelvis")->samples;
  for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, (a[i].acc_S - b[i].acc_S).norm());
  EXPECT_GT(largest, 0.1);
}

TEST_F(SimulateCli, NoMountingsLeavesThemOut) {
  ASSERT_EQ(run_cli("simulate stand --duration 4 --no-mountings --length-error-sd 0 -o " + at("s")).code, 0);
  const Body body = read_body_json(at("s.body.json"));
  EXPECT_FALSE(body.has_all_mountings());
  EXPECT_EQ(body.leg(Side::right).shank_length_m, 0.43);
  const Recording rec = read_recording_csv(at("s.csv"));
  EXPECT_NEAR(rec.time_s.back(), 4.0, 1e-9);
}

TEST_F(SimulateCli, RefusesToOverwriteWithoutForce) {
  ASSERT_EQ(run_cli("simulate stand --duration 4 -o " + at("x")).code, 0);
  const Result again = run_cli("simulate stand --duration 4 -o " + at("x"));
  EXPECT_EQ(again.code, 1);
  EXPECT_NE(again.output.find("x.csv"), std::string::npos) << again.output;
  EXPECT_EQ(run_cli("simulate stand --duration 4 --force -o " + at("x")).code, 0);
}

TEST_F(SimulateCli, BadInputNamesTheFlag) {
  struct Case {
    std::string args, expect;
  };
  for (const Case& c : {Case{"simulate hop -o " + at("h"), "unknown scenario 'hop'"},
                        Case{"simulate stand --noise perfect -o " + at("h"), "--noise"},
                        Case{"simulate stand --rate 0 -o " + at("h"), "--rate"},
                        Case{"simulate stand --drop-rate 0.7 -o " + at("h"), "--drop-rate"},
                        Case{"simulate stand --sampling integrating -o " + at("h"), "--sampling"},
                        Case{"simulate stand --duration 1 -o " + at("h"), "--duration"},
                        Case{"simulate stand", "-o PREFIX"}}) {
    const Result r = run_cli(c.args);
    EXPECT_EQ(r.code, 1) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(at("h.csv")));
}

}  // namespace
}  // namespace mmocap
