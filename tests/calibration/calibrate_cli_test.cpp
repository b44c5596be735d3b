// mmocap calibrate as a user runs it on neura-s02: writes the body file with every mounting, never replaces a
// file without --force, and says what is wrong with a bad call.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mmocap/io/body_json.hpp"
#include "run_cli.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace mmocap {
namespace {

using ::testing::HasSubstr;

const std::string kExamples = test::examples("neura-s02");
const std::string kRaw = test::shared_data("neura-s02/rawimu-mt");

std::string calibrate_args(const std::string& out) {
  return "calibrate " + kRaw + " --format xsens-mt --sensors " + kExamples + "/SENSORS.json --body " + kExamples +
         "/BODY.json -o " + out;
}

TEST(CalibrateCliSharedData, WritesTheMountingsIntoTheBody) {
  MMOCAP_NEEDS_SHARED_DATA();
  test::TempDir dir;
  const auto out = dir.file("s02.body.json");
  const auto r = test::run_cli(calibrate_args(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("still stance  10.95 s"));
  const Body body = read_body_json(out);
  EXPECT_TRUE(body.has_all_mountings());
  EXPECT_DOUBLE_EQ(body.hip_width_m, 0.185);  // the lengths are the input's
  EXPECT_DOUBLE_EQ(body.leg(Side::left).thigh_length_m, 0.417);

  // An existing file stays as it is without --force.
  std::ofstream(out, std::ios::trunc) << "keep";
  const auto again = test::run_cli(calibrate_args(out));
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_THAT(again.output, HasSubstr("exists already; pass --force to replace it"));
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "keep");
  EXPECT_EQ(test::run_cli(calibrate_args(out) + " --force").exit_code, 0);
  EXPECT_TRUE(read_body_json(out).has_all_mountings());
}

TEST(CalibrateCliSharedData, BadCalls) {
  MMOCAP_NEEDS_SHARED_DATA();
  test::TempDir dir;
  const auto no_map = test::run_cli("calibrate " + kRaw + " --format xsens-mt --body " + kExamples +
                                    "/BODY.json -o " + dir.file("a.json"));
  EXPECT_EQ(no_map.exit_code, 1);
  EXPECT_THAT(no_map.output, HasSubstr("--format xsens-mt needs --sensors SENSORS.json"));
  const auto folder_as_csv = test::run_cli("calibrate " + kRaw + " --format csv --body " + kExamples +
                                           "/BODY.json -o " + dir.file("b.json"));
  EXPECT_EQ(folder_as_csv.exit_code, 1);
  EXPECT_THAT(folder_as_csv.output, HasSubstr("is a folder, not a csv recording"));
  // Without --format a folder is taken for Xsens exports, which need their sensor map.
  const auto folder_auto =
      test::run_cli("calibrate " + kRaw + " --body " + kExamples + "/BODY.json -o " + dir.file("b.json"));
  EXPECT_EQ(folder_auto.exit_code, 1);
  EXPECT_THAT(folder_auto.output, HasSubstr("--format xsens-mt needs --sensors SENSORS.json"));
  EXPECT_EQ(test::run_cli("calibrate " + kRaw + " --format xsens -o x.json --body y.json").exit_code, 2);
  const auto no_body = test::run_cli("calibrate " + kRaw + " --format xsens-mt --sensors " + kExamples +
                                     "/SENSORS.json --body " + dir.file("none.json") + " -o " + dir.file("b.json"));
  EXPECT_EQ(no_body.exit_code, 1);
  EXPECT_THAT(no_body.output, HasSubstr(dir.file("none.json") + ": cannot open"));
  EXPECT_EQ(test::run_cli("calibrate " + kRaw).exit_code, 2);  // --body and -o are required
  EXPECT_FALSE(std::filesystem::exists(dir.file("a.json")));
}

}  // namespace
}  // namespace mmocap
