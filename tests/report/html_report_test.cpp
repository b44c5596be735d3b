// The HTML report: escaping, well-formed, self-contained (nothing to fetch), sections, settings, checksums.

#include "mmocap/report/html_report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "mmocap/core/error.hpp"
#include "mmocap/report/plots.hpp"
#include "mmocap/report/result_report.hpp"
#include "report/synthetic.hpp"
#include "report/xml_check.hpp"
#include "temp_dir.hpp"

namespace mmocap::report {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// Every way a page could ask for something outside itself.
void expect_self_contained(const std::string& page) {
  EXPECT_THAT(page, Not(HasSubstr("<script")));
  EXPECT_THAT(page, Not(HasSubstr(" src=")));
  EXPECT_THAT(page, Not(HasSubstr("@import")));
  EXPECT_THAT(page, Not(HasSubstr("<iframe")));
  for (std::size_t p = page.find("href=\""); p != std::string::npos; p = page.find("href=\"", p + 1)) {
    EXPECT_EQ(page.compare(p + 6, 5, "data:"), 0) << page.substr(p, 40);
  }
  for (std::size_t p = page.find("url("); p != std::string::npos; p = page.find("url(", p + 1)) {
    EXPECT_EQ(page[p + 4], '#') << "only references inside the page: " << page.substr(p, 40);
  }
  // "http" appears only as the SVG namespace name (never fetched) and in the policy's http-equiv.
  std::string rest = page;
  for (const std::string allowed : {"http://www.w3.org/2000/svg", "http-equiv"}) {
    for (std::size_t p = rest.find(allowed); p != std::string::npos; p = rest.find(allowed)) rest.erase(p, allowed.size());
  }
  const std::size_t http = rest.find("http");
  EXPECT_EQ(http, std::string::npos) << rest.substr(http == std::string::npos ? 0 : http, 80);
}

TEST(HtmlReport, EscapesEverythingAndIsWellFormed) {
  HtmlReport page("Report <of> \"this\" & that");
  page.section("A <b>section</b>", "sec");
  page.paragraph("5 < 6 & 7 > 3");
  page.key_values({{"k<", "1.25", "m"}, {"name", "O'Brien", ""}});
  page.table({"cap & cap", {"a", "b"}, {{"row <1>", "2.5"}}, "note <x>"});
  page.code("mmocap report 'a b.csv' --body x.json");
  page.footer("made & done");
  const std::string html = page.render();
  EXPECT_EQ(test::xml_problem(html), "");
  EXPECT_THAT(html, HasSubstr("<title>Report &lt;of&gt; &quot;this&quot; &amp; that</title>"));
  EXPECT_THAT(html, HasSubstr("<h2>A &lt;b&gt;section&lt;/b&gt;</h2>"));
  EXPECT_THAT(html, HasSubstr("5 &lt; 6 &amp; 7 &gt; 3"));
  EXPECT_THAT(html, HasSubstr("O&#39;Brien"));
  EXPECT_THAT(html, HasSubstr(R"(<td class="num">1.25</td>)"));
  EXPECT_THAT(html, HasSubstr("<!DOCTYPE html>"));
  EXPECT_THAT(html, HasSubstr("Content-Security-Policy")) << "the browser itself refuses to fetch anything";
  expect_self_contained(html);
}

TEST(HtmlReport, ScriptsAreInlineAtTheEndAndThePolicyAllowsOnlyThem) {
  HtmlReport page("p");
  page.section("s");
  page.markup("<div id=\"x\"></div>");
  EXPECT_THAT(page.render(), Not(HasSubstr("script-src"))) << "no script, no permission";
  page.script("var a = 1;");
  page.paragraph("after");
  const std::string html = page.render();
  EXPECT_THAT(html, HasSubstr("script-src 'unsafe-inline'"));
  EXPECT_THAT(html, Not(HasSubstr(" src=")));
  EXPECT_LT(html.find("after"), html.find("<script>var a = 1;</script>")) << "scripts run once the page is there";
  EXPECT_EQ(test::xml_problem(html), "");
  EXPECT_THROW(page.script("x = '</script>';"), std::invalid_argument);
}

TEST(HtmlReport, ResultReportHasEverySection) {
  const Trajectory truth = test::synthetic_walk();
  test::SyntheticOptions o;
  o.offset_m = {0.1, 0.0, 0.0};
  const Trajectory est = test::synthetic_walk(o);
  PlotInput in;
  in.estimate = {"estimate", &est};
  in.truth = PlotTrajectory{"truth", &truth};
  PlotOptions popt;
  popt.id = "result";

  ResultReport r;
  r.title = "mmocap report: walk.csv";
  r.version = MMOCAP_VERSION;
  r.command_line = "mmocap report walk.csv --body walk.body.json -o walk.html";
  r.inputs = {{"recording", "walk.csv", "12 bytes"}};
  RecordingSummary s;
  s.source = "walk.csv";
  s.samples = 1001;
  s.duration_s = 10;
  s.start_s = 0;
  s.rate_hz = 100;
  s.sensors.push_back({"pelvis", 3, {}});
  r.recording = s;
  r.calibration = calibration_rows(Body{}, "walk.body.json");
  r.figures.push_back(make_result_figure(in, popt));
  r.figure_captions.push_back("The figure");
  evaluation::Metrics m;
  m.rmse_m = {0.1, 0.02, 0.003};
  m.phase_agreement = 0.95;
  r.evaluation = evaluation_table({{"paper", m}, {"INT", m}});
  r.settings = settings_rows(pipeline::EstimateOptions{});
  r.strides = Table{"Strides", {"stride", "length (m)"}, {{"1", "1.25"}}, ""};
  const std::string html = make_result_report(r);
  EXPECT_EQ(test::xml_problem(html), "");
  expect_self_contained(html);
  for (const char* part : {"id=\"inputs\"", "id=\"recording\"", "id=\"calibration\"", "id=\"result\"",
                           "id=\"evaluation\"", "id=\"settings\"", "<svg", "The figure", "dropped, pelvis",
                           "still period", "mmocap report walk.csv", "RMSE x (m)", "95.0 %", "0.100",
                           "params.gait.arm_acc_mps2", "orientation.ckf.gyr_noise"}) {
    EXPECT_THAT(html, HasSubstr(part)) << part;
  }
  EXPECT_THAT(html, HasSubstr(std::string("mmocap ") + MMOCAP_VERSION));
  // Sections in the order a reader wants them: the figures first, then how good, then what went in.
  EXPECT_LT(html.find("id=\"result\""), html.find("id=\"evaluation\""));
  EXPECT_LT(html.find("id=\"evaluation\""), html.find("id=\"strides\""));
  EXPECT_LT(html.find("id=\"strides\""), html.find("id=\"recording\""));
  EXPECT_LT(html.find("id=\"recording\""), html.find("id=\"settings\""));
}

TEST(HtmlReport, SettingsNameEveryParameterOnce) {
  const auto rows = settings_rows(pipeline::EstimateOptions{});
  std::set<std::string> keys;
  for (const auto& r : rows) {
    EXPECT_TRUE(keys.insert(r.key).second) << "duplicate " << r.key;
    EXPECT_FALSE(r.value.empty()) << r.key;
  }
  EXPECT_GT(rows.size(), 60u);
  auto value_of = [&](const std::string& k) {
    for (const auto& r : rows) {
      if (r.key == k) return r.value;
    }
    return std::string("absent");
  };
  EXPECT_EQ(value_of("params.gait.arm_acc_mps2"), "15") << "the paper's 15 m/s^2";
  EXPECT_EQ(value_of("method"), "paper");
  EXPECT_EQ(value_of("orientation.use_mag"), "true");
}

TEST(HtmlReport, FingerprintIsFnv1a64) {
  test::TempDir dir;
  const std::string path = dir.file("a.txt");
  { std::ofstream(path) << "a"; }
  const auto fp = fingerprint_file(path);
  EXPECT_EQ(fp.bytes, 1u);
  EXPECT_EQ(fp.fnv1a64, "af63dc4c8601ec8c");
  EXPECT_THROW(fingerprint_file(dir.file("absent")), InputError);
}

}  // namespace
}  // namespace mmocap::report
