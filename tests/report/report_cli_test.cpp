// `mmocap report` end to end, and the page it writes opened in headless Chromium: it loads with no console
// message and the screenshot shows the figures (their line and band colours are on screen), not a blank page.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "mmocap/io/recording_csv.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "report/synthetic.hpp"
#include "report/xml_check.hpp"
#include "run_cli.hpp"
#include "temp_dir.hpp"

namespace mmocap {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class ReportCommand : public ::testing::Test {
 protected:
  test::TempDir dir;
  std::string rec = dir.file("standing.csv");
  std::string body = dir.file("standing.body.json");
  std::string truth = dir.file("standing.truth.csv");
  std::string html = dir.file("standing.html");
  void SetUp() override {
    write_recording_csv(test::standing_recording(3.0, 100.0), rec);
    { std::ofstream(body) << test::kBodyWithMountings; }
    Trajectory t;
    for (int i = 0; i < 300; ++i) {
      t.time_s.push_back(i / 100.0);
      t.p_W_root.emplace_back(0.0, 0.0, 0.0);
      t.phase.push_back(Phase::stand);
      t.support.push_back(Support::both);
    }
    write_trajectory_csv(t, truth);
  }
  test::CliResult make_report() { return test::run_cli("report " + rec + " --body " + body + " --truth " + truth + " -o " + html); }
};

TEST_F(ReportCommand, WritesOneSelfContainedPage) {
  const auto r = make_report();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, Not(HasSubstr("\r"))) << "no progress line in a pipe";
  const std::string page = slurp(html);
  EXPECT_EQ(test::xml_problem(page), "");
  for (const char* part : {"id=\"recording\"", "id=\"calibration\"", "id=\"result\"", "id=\"evaluation\"",
                           "id=\"settings\"", "<svg", "standing.csv", "FNV-1a 64", ">paper</th>", ">INT</th>",
                           "params.gait.arm_acc_mps2", "still period", "pelvis sensor, vertical in W"}) {
    EXPECT_THAT(page, HasSubstr(part)) << part;
  }
  EXPECT_THAT(page, HasSubstr(std::string("mmocap ") + MMOCAP_VERSION));
  EXPECT_THAT(page, Not(HasSubstr("<script")));
  // The estimate reported first is estimate's default, zupt; the paper's method and INT follow it.
  const auto zupt = page.find(">zupt</th>"), paper = page.find(">paper</th>"), integ = page.find(">INT</th>");
  ASSERT_NE(zupt, std::string::npos);
  EXPECT_LT(zupt, paper);
  EXPECT_LT(paper, integ);

  const auto again = make_report();
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_THAT(again.output, HasSubstr("exists already"));
}

TEST_F(ReportCommand, WithoutMountingsItCalibratesAndSaysWhyItCannot) {
  { std::ofstream(body) << R"({"segments": {"pelvis": {"hip_width": 0.22},
    "thigh_l": {"length": 0.45}, "shank_l": {"length": 0.43}, "foot_l": {"ankle_height": 0.08, "length": 0.25},
    "thigh_r": {"length": 0.45}, "shank_r": {"length": 0.43}, "foot_r": {"ankle_height": 0.08, "length": 0.25}}})"; }
  // No mountings in the body file: they are calibrated from the recording, which needs walking after the
  // stance; this one only stands, and the error names it.
  const auto r = make_report();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("standing.csv"));
  EXPECT_THAT(r.output, HasSubstr("calibration needs"));
  EXPECT_FALSE(std::filesystem::exists(html));
}

// ---- headless Chromium ---------------------------------------------------------------------------------------

constexpr const char* kChromium = "/usr/bin/chromium";

// Counts of each RGB colour in a PNG (libpng's simplified API).
std::map<std::uint32_t, std::size_t> colour_counts(const std::string& path) {
  std::map<std::uint32_t, std::size_t> counts;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) return counts;
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr) == 0) return counts;
  for (std::size_t i = 0; i + 2 < pixels.size(); i += 3) {
    ++counts[(std::uint32_t{pixels[i]} << 16) | (std::uint32_t{pixels[i + 1]} << 8) | pixels[i + 2]];
  }
  return counts;
}

struct Browser {
  int exit_code = -1;
  std::string log;  // Chromium's stderr
  std::vector<std::string> console;  // console messages of the page
};

Browser open_in_chromium(const std::string& page, const std::string& screenshot, const test::TempDir& dir) {
  const std::string profile = dir.file("chromium-profile");
  const std::string log = dir.file("chromium.log");
  const std::string cmd = std::string("timeout 90 ") + kChromium +
                          " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                          " --disable-background-networking --disable-component-update --disable-sync"
                          " --user-data-dir=" + profile + " --screenshot=" + screenshot +
                          " --window-size=1200,4000 --enable-logging=stderr --v=0 file://" + page + " > " + log +
                          ".out 2> " + log;
  Browser b;
  const int status = std::system(cmd.c_str());
  b.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  b.log = slurp(log);
  std::istringstream lines(b.log);
  for (std::string line; std::getline(lines, line);) {
    if (line.find(":CONSOLE") != std::string::npos) b.console.push_back(line);
  }
  return b;
}

bool chromium_available() {
  if (std::filesystem::exists(kChromium)) return true;
  const char* ci = std::getenv("CI");
  return ci != nullptr && *ci != '\0';  // in CI it must run (scripts/install-deps.sh installs it): fail, not skip
}

TEST_F(ReportCommand, OpensInHeadlessChromiumAndShowsTheFigures) {
  if (!chromium_available()) GTEST_SKIP() << kChromium << " is not installed (scripts/install-deps.sh installs it)";
  ASSERT_EQ(make_report().exit_code, 0);
  const std::string shot = dir.file("report.png");
  const Browser b = open_in_chromium(html, shot, dir);
  ASSERT_EQ(b.exit_code, 0) << b.log;
  EXPECT_TRUE(b.console.empty()) << "console: " << ::testing::PrintToString(b.console);
  const auto counts = colour_counts(shot);
  ASSERT_FALSE(counts.empty()) << "no screenshot: " << b.log;
  EXPECT_GT(counts.size(), 20u) << "a blank page has one colour";
  // The figure's own colours are on screen (the page's CSS uses none of them): the estimate's vermillion and
  // INT's blue lines (thin and dashed: some pixels of the exact colour), the timeline's bands for standing and
  // double support (areas: many pixels).
  const std::vector<std::pair<std::uint32_t, std::size_t>> expected = {
      {0xD55E00u, 20}, {0x0072B2u, 20}, {0xCCCCCCu, 500}, {0x777777u, 500}};
  for (const auto& [colour, least] : expected) {
    const auto it = counts.find(colour);
    EXPECT_TRUE(it != counts.end() && it->second >= least)
        << std::hex << "colour #" << colour << std::dec << ": " << (it == counts.end() ? 0 : it->second) << " pixels";
  }
}

TEST(Chromium, ConsoleMessagesAreCaught) {
  // The check above is worth something only if a page's complaint reaches us: a page that tries to load an
  // image from outside is refused by its own policy, and that refusal must show as a console message.
  if (!chromium_available()) GTEST_SKIP() << kChromium << " is not installed";
  test::TempDir dir;
  const std::string page = dir.file("bad.html");
  { std::ofstream(page) << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"/><meta http-equiv=\"Content-Security-Policy\" "
                          "content=\"default-src 'none'; img-src data:\"/><link rel=\"icon\" href=\"data:,\"/></head>"
                          "<body><p>x</p><img src=\"http://example.invalid/x.png\"/></body></html>"; }
  const Browser b = open_in_chromium(page, dir.file("bad.png"), dir);
  ASSERT_EQ(b.exit_code, 0) << b.log;
  EXPECT_FALSE(b.console.empty()) << b.log;
}

}  // namespace
}  // namespace mmocap
