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
  // The title says which recording, how long and at what rate; the figure says how the truth was aligned.
  EXPECT_THAT(page, HasSubstr("<h1>standing.csv: 3.0 s at 100 Hz</h1>"));
  EXPECT_THAT(page, HasSubstr("Alignment start+yaw, as in the evaluation table"));
  // The playback's scripts are inline: nothing is loaded, and the policy allows inline scripts only.
  EXPECT_THAT(page, HasSubstr("id=\"mmocap-playback\""));
  EXPECT_THAT(page, HasSubstr("script-src 'unsafe-inline'"));
  EXPECT_THAT(page, Not(::testing::ContainsRegex("<script[^>]*src=")));
  EXPECT_THAT(page, HasSubstr("class=\"mmocap-cursor\""));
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

TEST_F(ReportCommand, FeetOnlyNeedsNoBodyAndShowsTheStrides) {
  // A simulated walk with its foot sensors alone: the report holds the stride summary and table, no root.
  const std::string sim = dir.file("walk");
  ASSERT_EQ(test::run_cli("simulate walk-line --seed 1 --rate 100 -o " + sim).exit_code, 0);
  Recording walk = read_recording_csv(sim + ".csv");
  std::erase_if(walk.sensors, [](const SensorSeries& s) { return s.name != "foot_l" && s.name != "foot_r"; });
  const std::string feet = dir.file("feet.csv");
  write_recording_csv(walk, feet);
  const auto r = test::run_cli("report " + feet + " -o " + html);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string page = slurp(html);
  EXPECT_EQ(test::xml_problem(page), "");
  for (const char* part : {"id=\"strides\"", "strides (", "left, ", "stride_length_m", "asym. %", "both feet"}) {
    EXPECT_THAT(page, HasSubstr(part)) << part;
  }
  EXPECT_THAT(page, Not(HasSubstr("id=\"result\"")));
  // The full suit still needs its body file, and says so.
  const auto suit = test::run_cli("report " + rec + " -o " + dir.file("suit.html"));
  EXPECT_EQ(suit.exit_code, 1);
  EXPECT_THAT(suit.output, HasSubstr("--body is needed"));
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

// Opens `page` (with `fragment`, "#..." or "") and takes a screenshot after `budget_ms` of virtual time. WebGL
// runs on SwiftShader, Chromium's software renderer (no GPU in CI).
Browser open_in_chromium(const std::string& page, const std::string& screenshot, const test::TempDir& dir,
                         const std::string& fragment = "", int budget_ms = 0) {
  const std::string profile = dir.file("chromium-profile");
  const std::string log = dir.file("chromium.log");
  const std::string cmd = std::string("timeout 90 ") + kChromium +
                          " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                          " --disable-background-networking --disable-component-update --disable-sync"
                          " --enable-unsafe-swiftshader --use-angle=swiftshader"
                          " --user-data-dir=" + profile + " --screenshot=" + screenshot +
                          (budget_ms > 0 ? " --virtual-time-budget=" + std::to_string(budget_ms) : std::string()) +
                          " --window-size=1200,4000 --enable-logging=stderr --v=0 'file://" + page + fragment +
                          "' > " + log + ".out 2> " + log;
  Browser b;
  const int status = std::system(cmd.c_str());
  b.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  b.log = slurp(log);
  std::istringstream lines(b.log);
  for (std::string line; std::getline(lines, line);) {
    // SwiftShader's own performance remark on reading the canvas back for the screenshot is the driver's, not
    // the page's: the one console line let through.
    if (line.find(":CONSOLE") != std::string::npos && line.find("GL Driver Message (OpenGL, Performance") == std::string::npos) {
      b.console.push_back(line);
    }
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

// RGB pixels of a PNG with its size (libpng's simplified API); empty when it cannot be read.
struct Pixels {
  std::uint32_t width = 0, height = 0;
  std::vector<png_byte> rgb;
  std::uint32_t at(std::uint32_t x, std::uint32_t y) const {
    const std::size_t i = (std::size_t{y} * width + x) * 3;
    return (std::uint32_t{rgb[i]} << 16) | (std::uint32_t{rgb[i + 1]} << 8) | rgb[i + 2];
  }
};
Pixels read_png(const std::string& path) {
  Pixels p;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) return p;
  image.format = PNG_FORMAT_RGB;
  p.rgb.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, p.rgb.data(), 0, nullptr) == 0) return {};
  p.width = image.width;
  p.height = image.height;
  return p;
}

class PlaybackInChromium : public ::testing::Test {
 protected:
  test::TempDir dir;
  std::string prefix = dir.file("walk");
  std::string html = dir.file("walk.html");
  test::CliResult make_walk_report(double duration_s) {
    const auto sim = test::run_cli("simulate walk-line --duration " + std::to_string(duration_s) + " -o " + prefix);
    if (sim.exit_code != 0) return sim;
    return test::run_cli("report " + prefix + ".csv --body " + prefix + ".body.json --truth " + prefix +
                         ".truth.csv -o " + html);
  }
};

TEST_F(PlaybackInChromium, TheBodyWalksWithNoConsoleMessage) {
  if (!chromium_available()) GTEST_SKIP() << kChromium << " is not installed (scripts/install-deps.sh installs it)";
  const auto r = make_walk_report(8.0);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The first frame, held, and the page after playing for a while at 4x: the player's view (its frame is drawn
  // in #B0B0B0, a grey no other part of the page uses) must differ between the two.
  const std::string still = dir.file("still.png"), played = dir.file("played.png");
  const Browser a = open_in_chromium(html, still, dir, "#paused", 500);
  ASSERT_EQ(a.exit_code, 0) << a.log;
  EXPECT_TRUE(a.console.empty()) << "console: " << ::testing::PrintToString(a.console);
  const Browser b = open_in_chromium(html, played, dir, "#speed=4", 4000);
  ASSERT_EQ(b.exit_code, 0) << b.log;
  EXPECT_TRUE(b.console.empty()) << "console: " << ::testing::PrintToString(b.console);
  const Pixels pa = read_png(still), pb = read_png(played);
  ASSERT_GT(pa.width, 0u) << a.log;
  ASSERT_EQ(pa.width, pb.width);
  ASSERT_EQ(pa.height, pb.height);
  std::uint32_t x0 = pa.width, x1 = 0, y0 = pa.height, y1 = 0;
  for (std::uint32_t y = 0; y < pa.height; ++y) {
    for (std::uint32_t x = 0; x < pa.width; ++x) {
      if (pa.at(x, y) == 0xB0B0B0u) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    }
  }
  ASSERT_LT(x0 + 100, x1) << "the player's frame is not on screen";
  ASSERT_LT(y0 + 100, y1);
  std::size_t differ = 0, drawn = 0;
  for (std::uint32_t y = y0 + 1; y < y1; ++y) {
    for (std::uint32_t x = x0 + 1; x < x1; ++x) {
      differ += pa.at(x, y) != pb.at(x, y) ? 1 : 0;
      drawn += pa.at(x, y) == 0x0072B2u || pa.at(x, y) == 0xD55E00u ? 1 : 0;  // left leg, pelvis and path
    }
  }
  EXPECT_GT(drawn, 30u) << "the body is drawn in the first frame";
  EXPECT_GT(differ, 200u) << "the frames advance: the body has moved";
}

TEST_F(PlaybackInChromium, AOneMinuteReportStaysUnderFiveMegabytes) {
  const auto r = make_walk_report(60.0);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto bytes = std::filesystem::file_size(html);
  EXPECT_LT(bytes, 5u * 1000u * 1000u) << "three.js is about 0.9 MB, the animation at 25 frames/s about 0.3 MB/min";
  EXPECT_THAT(slurp(html), HasSubstr("truth_body")) << "the simulation's truth has segment orientations: its body is drawn";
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
