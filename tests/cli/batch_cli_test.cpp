// mmocap batch (app/cmd_batch.cpp, report/batch.hpp): several recordings on two threads, a summary row each, the
// same trajectory as estimate writes, failures reported without stopping the others, no overwriting.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.hpp"
#include "temp_dir.hpp"

namespace mmocap {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> fields_of(const std::string& row) {
  std::stringstream in(row);
  std::vector<std::string> f;
  for (std::string x; std::getline(in, x, ',');) f.push_back(x);
  return f;
}

TEST(Batch, EveryRecordingGetsARowAndFailuresDoNotStopTheOthers) {
  const test::TempDir dir;
  for (const char* name : {"a", "b", "c"}) {
    const auto r = test::run_cli(std::string("simulate walk-line --duration 8 --seed 2 -o ") + dir.file(name));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  std::filesystem::remove(dir.file("c.truth.csv"));  // c: no truth, so no errors in its row
  std::ofstream(dir.file("broken.csv")) << "time,pelvis_acc_x\n0,oops\n";
  std::filesystem::copy_file(dir.file("a.body.json"), dir.file("broken.body.json"));
  std::filesystem::copy_file(dir.file("a.csv"), dir.file("nobody.csv"));  // no nobody.body.json beside it

  const std::string recs = dir.file("a.csv") + " " + dir.file("b.csv") + " " + dir.file("c.csv") + " " +
                           dir.file("broken.csv") + " " + dir.file("nobody.csv");
  const auto r = test::run_cli("batch " + recs + " -o " + dir.file("out") + " --threads 2");
  EXPECT_EQ(r.exit_code, 1) << r.output;  // two failed
  EXPECT_THAT(r.output, HasSubstr("batch: broken failed: " + dir.file("broken.csv")));
  EXPECT_THAT(r.output, HasSubstr("batch: nobody failed: " + dir.file("nobody.body.json")));
  EXPECT_THAT(r.output, HasSubstr("batch: 5 recordings, 2 failed"));
  EXPECT_THAT(r.output, HasSubstr("on 2 threads"));
  const auto rows = lines_of(dir.file("out/summary.csv"));
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0], "name,status,samples,duration_s,distance_m,rmse_horizontal_m,rmse_3d_m,end_error_m,warnings,error");
  EXPECT_THAT(rows[1], StartsWith("\"a\",ok,801,8.000,"));
  EXPECT_THAT(rows[3], StartsWith("\"c\",ok,801,8.000,"));
  EXPECT_THAT(rows[3], HasSubstr(",,,,"));  // no truth: no errors
  EXPECT_THAT(rows[4], StartsWith("\"broken\",failed,,,,,,,"));
  EXPECT_THAT(rows[5], StartsWith("\"nobody\",failed,"));
  // a and b are the same simulation: the same row but for the name, and a small error against the truth.
  EXPECT_EQ(rows[1].substr(3), rows[2].substr(3));
  const auto f = fields_of(rows[1]);
  ASSERT_GE(f.size(), 8u);
  EXPECT_GT(std::stod(f[4]), 1.0);  // distance: it walked (8 s, after a still start)
  EXPECT_GT(std::stod(f[5]), 0.0);  // horizontal RMSE against the truth, m
  EXPECT_LT(std::stod(f[5]), 0.3);
  for (const char* name : {"a", "b", "c"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.file(std::string("out/") + name + ".traj.csv"))) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/broken.traj.csv")));

  // The same again refuses to overwrite, before any work; with --force it runs.
  const auto again = test::run_cli("batch " + dir.file("a.csv") + " -o " + dir.file("out"));
  EXPECT_EQ(again.exit_code, 1) << again.output;
  EXPECT_THAT(again.output, HasSubstr("summary.csv"));
  EXPECT_THAT(again.output, HasSubstr("--force"));
  const auto forced = test::run_cli("batch " + dir.file("a.csv") + " -o " + dir.file("out") + " --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(lines_of(dir.file("out/summary.csv")).size(), 2u);
}

TEST(Batch, WritesWhatEstimateWritesWithOneBodyForAll) {
  const test::TempDir dir;
  ASSERT_EQ(test::run_cli("simulate walk-line --duration 8 -o " + dir.file("w")).exit_code, 0);
  const auto one = test::run_cli("estimate " + dir.file("w.csv") + " --body " + dir.file("w.body.json") +
                                 " --method paper -o " + dir.file("w.traj.csv"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  std::filesystem::rename(dir.file("w.body.json"), dir.file("all.body.json"));
  const auto many = test::run_cli("batch " + dir.file("w.csv") + " --body " + dir.file("all.body.json") +
                                  " --method paper -o " + dir.file("out"));
  ASSERT_EQ(many.exit_code, 0) << many.output;
  EXPECT_EQ(lines_of(dir.file("w.traj.csv")), lines_of(dir.file("out/w.traj.csv")));
}

TEST(Batch, RefusesTwoRecordingsOfOneNameAndABadParameterBeforeAnyWork) {
  const test::TempDir dir;
  std::filesystem::create_directories(dir.file("x"));
  std::ofstream(dir.file("w.csv")) << "time\n";
  std::ofstream(dir.file("x/w.csv")) << "time\n";
  const auto twice = test::run_cli("batch " + dir.file("w.csv") + " " + dir.file("x/w.csv") + " -o " + dir.file("out"));
  EXPECT_EQ(twice.exit_code, 1) << twice.output;
  EXPECT_THAT(twice.output, HasSubstr("another recording is also named 'w'"));
  const auto bad = test::run_cli("batch " + dir.file("w.csv") + " -o " + dir.file("out") + " --param ckf.acc_noise=0");
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("ckf.acc_noise = 0 is not allowed"));
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}

}  // namespace
}  // namespace mmocap
