// Issue 14's hostile inputs as a user meets them on the command line: output lost on stdout, a device as the
// output, a legal long output name, a BVH frame time that once hung `simulate --bvh`, a body of the wrong
// size, a truth with a NaN, /dev/zero as a recording, a SENSORS.json nested 100,000 deep. Each: exit 1 with a
// message, or exit 0 with the right result, never a silent loss.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_cli.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

using test::fixture;
using test::run_cli;
using ::testing::HasSubstr;

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// A short simulated walk (recording, truth, body) in `dir`, made once per test that needs it.
std::string simulate_walk(const test::TempDir& dir) {
  const std::string prefix = dir.file("w");
  const auto r = run_cli("simulate walk-line --duration 6 -o " + prefix);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return prefix;
}

TEST(HostileCli, LostStandardOutputIsAnError) {
  test::TempDir dir;
  const auto info = run_cli("info " + fixture("rec_valid.csv") + " >/dev/full");
  EXPECT_EQ(info.exit_code, 1);
  EXPECT_EQ(run_cli("info " + fixture("rec_valid.csv") + " >/dev/null").exit_code, 0) << "a working stdout";
  EXPECT_EQ(run_cli("evaluate " + fixture("truth_valid.csv") + " " + fixture("truth_valid.csv") + " >/dev/full").exit_code,
            1);
  const std::string w = simulate_walk(dir);
  EXPECT_EQ(run_cli("estimate " + w + ".csv --body " + w + ".body.json -o " + dir.file("t.csv") + " >/dev/full").exit_code,
            1);
  const auto err = run_cli("info " + fixture("rec_valid.csv") + " 2>&1 >/dev/full | cat");
  EXPECT_THAT(err.output, HasSubstr("mmocap: error: cannot write the results to standard output"));
}

TEST(HostileCli, ADeviceIsNeverReplacedAndALongNameIsWritten) {
  test::TempDir dir;
  const std::string w = simulate_walk(dir);
  const auto r = run_cli("estimate " + w + ".csv --body " + w + ".body.json -o /dev/null --force");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("/dev/null: exists and is not a regular file"));
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null is still the device";

  const std::string long_name = dir.file(std::string(242, 't') + ".traj.csv");  // 251 characters
  const auto ok = run_cli("estimate " + w + ".csv --body " + w + ".body.json -o " + long_name);
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(std::filesystem::exists(long_name));
}

TEST(HostileCli, ABvhFrameTimeOfANanosecondIsRefusedNotSimulated) {
  test::TempDir dir;
  const std::string bvh = dir.file("fast.bvh");
  write_text(bvh, "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation "
                  "Xrotation Yrotation\n  End Site\n  {\n    OFFSET 0 10 0\n  }\n}\nMOTION\nFrames: 2\n"
                  "Frame Time: 1e-9\n0 0 0 0 0 0\n0 0 0 0 0 0\n");
  const auto r = run_cli("simulate --bvh " + bvh + " -o " + dir.file("s"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("fast.bvh:13: expected the frame time in seconds"));
}

TEST(HostileCli, ABodyOfTheWrongSizeIsRefusedUnlessAllowed) {
  test::TempDir dir;
  const std::string w = simulate_walk(dir);
  std::ifstream in(w + ".body.json");
  std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = body.find("\"thigh_l\"");
  ASSERT_NE(pos, std::string::npos);
  const auto len = body.find("\"length\"", pos);
  const auto colon = body.find(':', len);
  const auto end = body.find_first_of(",}\n", colon);
  body.replace(colon + 1, end - colon - 1, " 100.0");
  write_text(dir.file("big.json"), body);
  const auto r = run_cli("estimate " + w + ".csv --body " + dir.file("big.json") + " -o " + dir.file("t.csv"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("'segments.thigh_l.length': 100 m is outside a human's"));
  EXPECT_FALSE(std::filesystem::exists(dir.file("t.csv")));
  const auto allowed = run_cli("estimate " + w + ".csv --body " + dir.file("big.json") + " --allow-any-body -o " +
                               dir.file("t.csv"));
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
}

TEST(HostileCli, EvaluateSkipsANonFiniteTruthSampleAndSaysSo) {
  test::TempDir dir;
  const std::string w = simulate_walk(dir);
  ASSERT_EQ(run_cli("estimate " + w + ".csv --body " + w + ".body.json -o " + dir.file("t.csv")).exit_code, 0);
  // The truth with one position made NaN.
  std::ifstream in(w + ".truth.csv");
  std::string line, truth;
  int row = 0;
  while (std::getline(in, line)) {
    if (row++ == 100) {
      const auto a = line.find(',');
      const auto b = line.find(',', a + 1);
      line = line.substr(0, a) + ",nan" + line.substr(b);
    }
    truth += line + "\n";
  }
  write_text(dir.file("holed.truth.csv"), truth);
  const auto r = run_cli("evaluate " + dir.file("t.csv") + " " + dir.file("holed.truth.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("skipped     1 samples with a non-finite truth position, 0 with a non-finite estimate"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr(" nan")));
}

// `info /dev/zero` hung (the format guess read the whole first line) until this test's fix; now the CSV reader's
// line limit refuses it.
TEST(HostileCli, DevZeroAsARecordingIsRefusedNotReadForever) {
  const auto r = run_cli("info /dev/zero");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("/dev/zero:1: a line longer than 1048576 bytes"));
}

TEST(HostileCli, ASensorMapNestedTooDeepIsRefusedWithoutACrash) {
  test::TempDir dir;
  write_text(dir.file("SENSORS.json"), "{\"format\": \"xsens-mt\", \"sensors\": " + std::string(100000, '[') + "}");
  std::filesystem::create_directory(dir.file("exports"));
  const auto r = run_cli("info --format xsens-mt --sensors " + dir.file("SENSORS.json") + " " + dir.file("exports"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("SENSORS.json: JSON nested deeper than 32 levels"));
}

}  // namespace
}  // namespace mmocap
