// The command line as a user meets it: help, version, exit codes (0 done, 1 bad input, 2 usage).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "mmocap/io/body_json.hpp"
#include "mmocap/io/recording_csv.hpp"
#include "mmocap/io/recording_hdf5.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/pipeline/feet_estimate.hpp"
#include "mmocap/report/stride_csv.hpp"
#include "run_cli.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

using test::fixture;
using test::run_cli;
using ::testing::HasSubstr;
using ::testing::Not;

// A file's bytes.
std::string file_text(const std::string& path) {
  std::ostringstream out;
  out << std::ifstream(path, std::ios::binary).rdbuf();
  return out.str();
}

TEST(Cli, HelpAndVersion) {
  const auto help = run_cli("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.output, HasSubstr("info"));
  const auto version = run_cli("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_THAT(version.output, HasSubstr(std::string("mmocap ") + MMOCAP_VERSION));
  EXPECT_EQ(run_cli("info --help").exit_code, 0);
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run_cli("").exit_code, 2) << "a subcommand is required";
  EXPECT_EQ(run_cli("no-such-command").exit_code, 2);
  EXPECT_EQ(run_cli("info").exit_code, 2) << "REC is required";
}

TEST(Cli, BadInputExitsWithOneAndNamesTheProblem) {
  const auto r = run_cli("info " + fixture("rec_non_numeric.csv"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("mmocap: error: "));
  EXPECT_THAT(r.output, HasSubstr("rec_non_numeric.csv:3: column 'pelvis_acc_y': expected a number, found 'abc'"));
}

TEST(Cli, InfoDescribesARecording) {
  const auto r = run_cli("info " + fixture("rec_valid.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("samples     4"));
  EXPECT_THAT(r.output, HasSubstr("rate        100.00 Hz"));
  EXPECT_THAT(r.output, HasSubstr("pelvis     acc+gyr+mag  dropped 2"));
  EXPECT_THAT(r.output, HasSubstr("other columns temperature"));
  EXPECT_THAT(r.output, HasSubstr("still start none"));
}

TEST(CliSharedData, InfoReadsXsensMtExportsWithASensorMap) {
  MMOCAP_NEEDS_SHARED_DATA();
  const std::string dir = test::shared_data("neura-s02/rawimu-mt");
  const std::string sensors = test::examples("neura-s02/SENSORS.json");
  const auto r = test::run_cli("info " + dir + " --sensors " + sensors);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::HasSubstr("samples     2503"));
  EXPECT_THAT(r.output, ::testing::HasSubstr("foot_r     acc+gyr+mag  dropped 0"));
  // The subject stands still for about 11 s before walking.
  EXPECT_THAT(r.output, ::testing::HasSubstr("still start 10."));

  const auto no_map = test::run_cli("info " + dir + " --format xsens-mt");
  EXPECT_EQ(no_map.exit_code, 1);
  EXPECT_THAT(no_map.output, ::testing::HasSubstr("--format xsens-mt needs --sensors SENSORS.json"));
}

TEST(CliSharedData, EvaluateTakesAPeersBvhAsTheEstimate) {
  MMOCAP_NEEDS_SHARED_DATA();
  // Xsens MVN's export of neura-s02 against the Vicon root, as the issue aligns them: 0.134 m horizontal.
  const auto r = test::run_cli("evaluate " + test::shared_data("neura-s02/xsens/S02-Trial-Walk-1.bvh") + " " +
                               test::shared_data("neura-s02/vicon/S02-Trial-Walk-1.csv") +
                               " --traj-format bvh --truth-format vicon-csv --align start+yaw");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::HasSubstr("rmse        horizontal 0.134 m"));
  const auto bad = test::run_cli("evaluate a.bvh b.csv --traj-format c3d");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

TEST(Cli, EstimateParamNamesWhatIsWrong) {
  const std::string rec = std::string(MMOCAP_TEST_FIXTURES) + "/rec_valid.csv";
  const auto no_eq = test::run_cli("estimate " + rec + " --body b.json -o t.csv --param foot_ins.min_still_s");
  EXPECT_EQ(no_eq.exit_code, 1);
  EXPECT_THAT(no_eq.output, ::testing::HasSubstr("--param: 'foot_ins.min_still_s': expected NAME=VALUE"));
  const auto not_number = test::run_cli("estimate " + rec + " --body b.json -o t.csv --param foot_ins.min_still_s=x");
  EXPECT_EQ(not_number.exit_code, 1);
  EXPECT_THAT(not_number.output, ::testing::HasSubstr("expected a number after '='"));
  // report shares the flags: a bad --param is refused before the (missing) body file is read.
  const auto report = test::run_cli("report " + rec + " --body b.json -o r.html --param nope=1");
  EXPECT_EQ(report.exit_code, 1);
  EXPECT_THAT(report.output, ::testing::HasSubstr("--param: unknown parameter 'nope'"));
  // A value the stage cannot work with (it used to give an all-NaN trajectory and exit 0).
  for (const char* bad : {"0", "nan", "-1"}) {
    const auto r = test::run_cli("estimate " + rec + " --body b.json -o t.csv --param ckf.acc_noise=" + bad);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_THAT(r.output, ::testing::HasSubstr("--param: ckf.acc_noise = "));
    EXPECT_THAT(r.output, ::testing::HasSubstr("expected a finite number in (0, inf)"));
  }
}

// A flag the recording's estimate would not use is refused, not ignored: --swing-smoother corrects the feet-alone
// strapdowns, and a full suit's feet are anchored by the chain (streamed or not, the same refusal).
TEST(Cli, EstimateRefusesTheSwingSmootherForAFullSuit) {
  test::TempDir dir;
  const std::string w = dir.file("w");
  ASSERT_EQ(run_cli("simulate walk-line --duration 4 -o " + w).exit_code, 0);
  const std::string args = "estimate " + w + ".csv --body " + w + ".body.json -o " + dir.file("t.csv");
  for (const std::string& extra : {std::string(), std::string(" --smooth-orientation")}) {  // streamed, whole
    const auto r = run_cli(args + extra + " --swing-smoother");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_THAT(r.output, HasSubstr(w + ".csv: --swing-smoother (swing_smoother.enabled) corrects the feet-alone strapdowns"));
  }
  EXPECT_EQ(run_cli(args).exit_code, 0);
  // The same for the other commands that estimate (they ignored it before).
  const auto report = run_cli("report " + w + ".csv --body " + w + ".body.json -o " + dir.file("r.html") +
                              " --zupt-filter causal");
  EXPECT_EQ(report.exit_code, 1) << report.output;
  EXPECT_THAT(report.output, HasSubstr(w + ".csv: --zupt-filter (zupt_smoother.enabled) corrects the feet-alone"));
  const auto batch = run_cli("batch " + w + ".csv --body " + w + ".body.json -o " + dir.file("out") + " --swing-smoother");
  EXPECT_NE(batch.exit_code, 0) << batch.output;
  EXPECT_THAT(batch.output, HasSubstr("--swing-smoother (swing_smoother.enabled) corrects the feet-alone"));
}

// The feet's stance-long zero-velocity filter: its strides from a simulated walk, and a refusal (not a silent
// choice) where it is asked for beside the per-swing corrections it replaces.
TEST(Cli, GaitTakesTheZuptFilterAloneNotWithLevelGround) {
  test::TempDir dir;
  const std::string w = dir.file("w");
  ASSERT_EQ(run_cli("simulate walk-line --duration 6 -o " + w).exit_code, 0);
  const std::string args = "gait " + w + ".csv -o " + dir.file("s.csv");
  const auto ok = run_cli(args + " --zupt-filter smoothed");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_THAT(ok.output, HasSubstr("strides"));
  const auto r = run_cli(args + " --force --zupt-filter causal --level-ground");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--zupt-filter replaces the feet's per-swing corrections"));
}

// `estimate` and `gait` stream the feet alone (pipeline/feet_stream.hpp): the trajectory file of each, and gait's
// stride table, are estimate_feet()'s of the recording read whole to the byte, with and without the pelvis.
TEST(Cli, EstimateAndGaitStreamTheFeetAloneToTheWholeRecordingsBytes) {
  test::TempDir dir;
  const std::string w = dir.file("w");
  ASSERT_EQ(run_cli("simulate walk-line --duration 30 --noise mems --drop-rate 0.01 -o " + w).exit_code, 0);
  const Recording suit = read_recording_csv(w + ".csv");
  for (const bool pelvis : {false, true}) {
    Recording rec = suit;
    std::erase_if(rec.sensors, [&](const SensorSeries& x) {
      return x.name != "foot_l" && x.name != "foot_r" && !(pelvis && x.name == "pelvis");
    });
    const std::string feet = dir.file(pelvis ? "pf.csv" : "f.csv");
    write_recording_csv(rec, feet, WriteOptions{true});
    const std::string body = " --body " + w + ".body.json";
    const auto streamed = run_cli("estimate " + feet + body + " --force -o " + dir.file("a.traj.csv"));
    ASSERT_EQ(streamed.exit_code, 0) << streamed.output;
    EXPECT_THAT(streamed.output, HasSubstr("foot_r ends at"));
    EXPECT_THAT(streamed.output, Not(HasSubstr("estimated whole")));  // streamed, not the fallback
    const auto gait = run_cli("gait " + feet + body + " --force -o " + dir.file("s.csv") + " --trajectory " +
                              dir.file("b.traj.csv"));
    ASSERT_EQ(gait.exit_code, 0) << gait.output;
    EXPECT_THAT(gait.output, Not(HasSubstr("estimated whole")));
    const Body measured = read_body_json(w + ".body.json");
    const pipeline::FeetEstimate whole = pipeline::estimate_feet(rec, &measured);
    write_trajectory_csv(whole.trajectory, dir.file("whole.traj.csv"), WriteOptions{true});
    write_strides_csv(whole.strides, dir.file("whole.strides.csv"), WriteOptions{true});
    const std::string a = file_text(dir.file("a.traj.csv")), b = file_text(dir.file("b.traj.csv"));
    EXPECT_GT(a.size(), 100000u);
    EXPECT_TRUE(a == file_text(dir.file("whole.traj.csv"))) << "pelvis " << pelvis;
    EXPECT_TRUE(b == file_text(dir.file("whole.traj.csv"))) << "pelvis " << pelvis;
    EXPECT_GT(whole.strides.size(), 20u);
    EXPECT_TRUE(file_text(dir.file("s.csv")) == file_text(dir.file("whole.strides.csv"))) << "pelvis " << pelvis;
    // The same recording as HDF5 streams to the same bytes.
    const std::string h5 = dir.file(pelvis ? "pf.h5" : "f.h5");
    write_recording_hdf5(rec, h5);
    const auto binary = run_cli("estimate " + h5 + body + " --force -o " + dir.file("h.traj.csv"));
    ASSERT_EQ(binary.exit_code, 0) << binary.output;
    EXPECT_THAT(binary.output, Not(HasSubstr("estimated whole")));
    EXPECT_TRUE(file_text(dir.file("h.traj.csv")) == a) << "pelvis " << pelvis;
  }
}

// Where the stream cannot hold what waits (pipeline/feet_stream.hpp: a foot silent longer than an open swing may
// last, 600 s), `estimate` says so and estimates the recording whole: the same file as `gait --trajectory` (which
// falls back the same way), and nothing of the abandoned stream left behind.
TEST(Cli, EstimateFallsBackToTheWholeRecordingWhereTheFeetCannotStream) {
  test::TempDir dir;
  const std::string w = dir.file("w");
  ASSERT_EQ(run_cli("simulate walk-line --duration 620 --rate 25 --noise mems -o " + w).exit_code, 0);
  Recording rec = read_recording_csv(w + ".csv");
  std::erase_if(rec.sensors, [](const SensorSeries& x) { return x.name != "foot_l" && x.name != "foot_r"; });
  for (SensorSeries& x : rec.sensors) {
    if (x.name != "foot_r") continue;
    for (std::size_t i = 0; i < rec.size(); ++i) {
      if (rec.time_s[i] > 10.0) x.samples[i] = ImuSample{};  // the right foot's sensor stops after 10 s
    }
  }
  const std::string feet = dir.file("f.csv");
  write_recording_csv(rec, feet, WriteOptions{true});
  const auto est = run_cli("estimate " + feet + " -o " + dir.file("a.traj.csv"));
  ASSERT_EQ(est.exit_code, 0) << est.output;
  EXPECT_THAT(est.output, HasSubstr("the recording is estimated whole"));
  const auto whole = run_cli("gait " + feet + " -o " + dir.file("s.csv") + " --trajectory " + dir.file("b.traj.csv"));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const std::string a = file_text(dir.file("a.traj.csv"));
  EXPECT_EQ(static_cast<std::size_t>(std::count(a.begin(), a.end(), '\n')), rec.size() + 1);  // header + rows
  EXPECT_TRUE(a == file_text(dir.file("b.traj.csv")));
}

}  // namespace
}  // namespace mmocap
