// The result figure: its panels, the derived vertical force, jump events and labels, and `mmocap plot`.

#include "mmocap/report/plots.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/io/trajectory_input.hpp"
#include "mmocap/report/figure_files.hpp"
#include "report/synthetic.hpp"
#include "report/xml_check.hpp"
#include "run_cli.hpp"
#include "temp_dir.hpp"
#include "test_paths.hpp"

namespace mmocap::report {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Plots, DerivedVerticalForceIsGravityAtRestAndZeroInFlight) {
  std::vector<double> t, z_rest, z_fall;
  for (int i = 0; i < 200; ++i) {
    // Uneven stamps: the derivative must use the real steps.
    const double time = i * 0.01 + (i % 2 == 0 ? 0.0 : 0.003);
    t.push_back(time);
    z_rest.push_back(0.02);
    z_fall.push_back(1.5 * time - 0.5 * 9.81 * time * time);
  }
  const auto rest = derive_vertical_force(t, z_rest, 0.01);
  const auto fall = derive_vertical_force(t, z_fall, 0.01);
  EXPECT_TRUE(std::isnan(rest.front()));
  EXPECT_TRUE(std::isnan(rest.back()));
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    EXPECT_NEAR(rest[i], 9.81, 1e-9);
    EXPECT_NEAR(fall[i], 0.0, 1e-6);
  }
  // At 1 kHz the span reaches over 10 samples, so 1 um position steps stay small.
  std::vector<double> tk, zk;
  for (int i = 0; i < 100; ++i) {
    tk.push_back(i * 0.001);
    zk.push_back((i % 2) * 1e-6);
  }
  const auto fk = derive_vertical_force(tk, zk, 0.01);
  EXPECT_TRUE(std::isnan(fk[9]));
  EXPECT_NEAR(fk[50], 9.81, 0.1);
}

TEST(Plots, JumpsFromTheLabels) {
  const Trajectory t = test::synthetic_walk();
  const auto jumps = find_jumps(t);
  ASSERT_EQ(jumps.size(), 1u);
  EXPECT_NEAR(jumps[0].begin_s, 4.0, 1e-9);
  EXPECT_NEAR(jumps[0].end_s, 4.6, 1e-9) << "EoJ is the touch-down";
  Trajectory none = t;
  none.phase.clear();
  EXPECT_TRUE(find_jumps(none).empty());
}

TEST(Plots, AFlightWithoutALabelledPushOffIsStillAJump) {
  // The estimator may find the begin of jump only at the free fall: walk, then flight, then landing.
  Trajectory t;
  const std::vector<Phase> phases = {Phase::walk, Phase::walk, Phase::flight, Phase::flight, Phase::landing,
                                     Phase::stand, Phase::jump, Phase::flight, Phase::landing};
  for (std::size_t i = 0; i < phases.size(); ++i) {
    t.time_s.push_back(0.1 * static_cast<double>(i));
    t.p_W_root.emplace_back(0.0, 0.0, 0.0);
    t.phase.push_back(phases[i]);
  }
  const auto jumps = find_jumps(t);
  ASSERT_EQ(jumps.size(), 2u);
  EXPECT_NEAR(jumps[0].begin_s, 0.2, 1e-9);
  EXPECT_NEAR(jumps[0].end_s, 0.4, 1e-9);
  EXPECT_NEAR(jumps[1].begin_s, 0.6, 1e-9);
  EXPECT_NEAR(jumps[1].end_s, 0.8, 1e-9);
}

TEST(Plots, SupportFromContactsWhereThereIsNoSupportColumn) {
  Trajectory t;
  t.time_s = {0, 1, 2, 3};
  t.p_W_root.assign(4, Eigen::Vector3d::Zero());
  t.contact[0] = {1, 1, 0, 0};
  t.contact[1] = {1, 0, 1, 0};
  EXPECT_EQ(support_labels(t), (std::vector<Support>{Support::both, Support::left, Support::right, Support::none}));
  t.contact[1].clear();
  EXPECT_TRUE(support_labels(t).empty());
}

TEST(Plots, AxesFitTheEstimateAndTruthAndAFarCurveIsClippedWithANote) {
  // The circle of radius 2 m: x from 0 to 2, y from 0 to 4. The paper's method 0.2 m off joins the range; INT
  // 30 m off along x is clipped, and the notes say how far it went, on the panels where it went.
  const Trajectory truth = test::synthetic_walk();
  const Trajectory est = test::synthetic_walk({.offset_m = Eigen::Vector3d(0.1, 0.0, 0.0)});
  const Trajectory paper = test::synthetic_walk({.offset_m = Eigen::Vector3d(0.0, 0.2, 0.0)});
  const Trajectory integ = test::synthetic_walk({.offset_m = Eigen::Vector3d(30.0, 0.0, 0.0)});
  PlotInput in;
  in.estimate = {"estimate", &est};
  in.truth = PlotTrajectory{"truth", &truth};
  in.compare = {{"INT", &integ}, {"paper", &paper}};
  double lo = 1e9, hi = -1e9;
  for (const auto& p : integ.p_W_root) lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
  const std::string note = fmt::format("INT clipped: it reaches x {:.1f} to {:.1f} m", lo, hi);
  const svg::Chart top = make_top_view(in);
  ASSERT_TRUE(top.x.min && top.x.max && top.y.min && top.y.max);
  EXPECT_LT(*top.x.max, 2.5) << "INT's 30 m are not in the range";
  EXPECT_LE(*top.x.min, -0.8);
  EXPECT_GE(*top.y.max, 4.2) << "the paper's 0.2 m offset is";
  EXPECT_EQ(top.note, note);
  const auto axes = make_displacement_charts(in);
  EXPECT_EQ(axes[0].note, note);
  EXPECT_EQ(axes[1].note, "") << "INT is near in y";
  ASSERT_TRUE(axes[0].y.max.has_value());
  EXPECT_LE(*axes[0].y.max, 3.0) << "2.1 m widened to a nice tick, far from INT's 30 m";
  // Without the far curve nothing is clipped, and the panels are a note's line shorter.
  in.compare = {{"paper", &paper}};
  EXPECT_EQ(make_top_view(in).note, "");
  EXPECT_NEAR(axes[0].height_pt - make_displacement_charts(in)[0].height_pt, 9.5, 1e-9);
}

TEST(Plots, ResultFigureHasTheFourPanels) {
  const Trajectory truth = test::synthetic_walk();
  test::SyntheticOptions drift;
  drift.offset_m = {0.1, -0.05, 0.0};
  const Trajectory est = test::synthetic_walk(drift);
  PlotInput in;
  in.estimate = {"estimate", &est};
  in.truth = PlotTrajectory{"truth", &truth};
  const svg::Figure f = make_result_figure(in);
  ASSERT_EQ(f.charts.size(), 6u) << "top view, x, y, z, vertical force, timeline";
  EXPECT_TRUE(f.charts[0].equal_axes);
  EXPECT_EQ(f.charts[0].x.label, "x, forward at start (m)");
  EXPECT_EQ(f.charts[3].x.label, "time (s)");
  EXPECT_THAT(f.charts[4].note, HasSubstr("Derived")) << "no measured f_z: the panel says so";
  EXPECT_EQ(f.charts[4].events.size(), 2u) << "BoJ and EoJ";
  EXPECT_EQ(f.charts[5].y.categories.size(), 4u) << "phase and support of estimate and truth";
  // Every time panel on the same axis.
  for (std::size_t i = 1; i < f.charts.size(); ++i) {
    EXPECT_EQ(f.charts[i].x.min, f.charts[1].x.min);
    EXPECT_EQ(f.charts[i].x.max, f.charts[1].x.max);
  }
  const std::string svg = svg::render(f);
  EXPECT_EQ(test::xml_problem(svg), "");
  EXPECT_THAT(svg, HasSubstr(">BoJ</text>"));
  EXPECT_THAT(svg, HasSubstr(">flight</text>"));
  EXPECT_THAT(svg, HasSubstr(">left leg</text>"));

  // Every title, note and legend line fits the column.
  for (const auto& c : f.charts) {
    EXPECT_LT(svg::estimate_text_width(c.title, 9.0), svg::kColumnWidthPt - 8) << c.title;
    EXPECT_LT(svg::estimate_text_width(c.note, 8.0), svg::kColumnWidthPt - 8) << c.note;
  }

  // A measured f_z replaces the derived one.
  in.f_z_mps2.assign(est.size(), 9.81);
  const auto measured = make_vertical_force_chart(in, {});
  ASSERT_TRUE(measured.has_value());
  EXPECT_EQ(measured->note, "");
  EXPECT_EQ(measured->series[0].y, in.f_z_mps2);
}

TEST(Plots, WithoutLabelsTheTimelineIsLeftOut) {
  Trajectory t;
  for (int i = 0; i < 50; ++i) {
    t.time_s.push_back(i * 0.02);
    t.p_W_root.emplace_back(i * 0.01, 0, 0);
  }
  PlotInput in;
  in.estimate = {"est", &t};
  EXPECT_FALSE(make_timeline_chart(in).has_value());
  EXPECT_EQ(make_result_figure(in).charts.size(), 5u);
  PlotInput empty;
  EXPECT_THROW(make_result_figure(empty), std::invalid_argument);
}

class PlotCommand : public ::testing::Test {
 protected:
  test::TempDir dir;
  std::string traj = dir.file("walk.traj.csv");
  std::string truth = dir.file("walk.truth.csv");
  std::string other = dir.file("walk.int.traj.csv");
  void SetUp() override {
    test::SyntheticOptions drift;
    drift.offset_m = {0.2, 0.1, 0.0};
    write_trajectory_csv(test::synthetic_walk(), truth);
    write_trajectory_csv(test::synthetic_walk(drift), traj);
    drift.offset_m = {-0.3, 0.4, 0.05};
    write_trajectory_csv(test::synthetic_walk(drift), other);
  }
};

TEST_F(PlotCommand, WritesTheFigureAndRefusesToOverwrite) {
  const std::string out = dir.file("walk.svg");
  const auto r = test::run_cli("plot " + traj + " --truth " + truth + " --compare INT=" + other + " --compare " + other + " -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string svg = slurp(out);
  EXPECT_EQ(test::xml_problem(svg), "");
  EXPECT_THAT(svg, HasSubstr(">INT</text>"));
  EXPECT_THAT(svg, HasSubstr(">truth</text>"));
  EXPECT_THAT(svg, HasSubstr(">estimate</text>"));
  EXPECT_THAT(svg, HasSubstr(">walk.int</text>")) << "a comparison without a label is named after its file";
  EXPECT_THAT(r.output, Not(HasSubstr("\r"))) << "no progress output in a pipe";
  if (find_png_converter()) {
    const std::string png = slurp(dir.file("walk.png"));
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
  }

  const auto again = test::run_cli("plot " + traj + " -o " + out);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_THAT(again.output, HasSubstr("exists already; pass --force"));
  EXPECT_EQ(test::run_cli("plot " + traj + " -o " + out + " --force").exit_code, 0);
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(out).parent_path())) {
    EXPECT_FALSE(e.path().filename().string().starts_with(".mmocap-")) << "temporary left behind: " << e.path();
  }
}

TEST_F(PlotCommand, DrawsAPeersBvhOverARealTruthSharedData) {
  MMOCAP_NEEDS_SHARED_DATA();
  // neura-s02: Xsens MVN's export laid over Vicon's root by start+yaw, beside the same path as a trajectory CSV.
  const std::string data = test::shared_data("neura-s02");
  const std::string mvn_bvh = data + "/xsens/S02-Trial-Walk-1.bvh";
  const std::string vicon = " --truth " + data + "/vicon/S02-Trial-Walk-1.csv --truth-format vicon-csv --align start+yaw";
  const std::string mvn_csv = dir.file("mvn.traj.csv");
  write_trajectory_csv(read_trajectory_input({mvn_bvh, TrajectoryFormat::bvh, {}}), mvn_csv);
  const std::string out = dir.file("mvn.svg");
  const auto r = test::run_cli("plot " + mvn_csv + " --compare MVN=" + mvn_bvh + vicon + " --no-png -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string svg = slurp(out);
  EXPECT_EQ(test::xml_problem(svg), "");
  EXPECT_THAT(svg, HasSubstr(">MVN</text>"));
  // A trajectory that does not overlap the truth in time cannot be laid over it: refused by name.
  const auto apart = test::run_cli("plot " + traj + vicon + " --no-png -o " + dir.file("apart.svg"));
  EXPECT_EQ(apart.exit_code, 1) << apart.output;
  EXPECT_THAT(apart.output, HasSubstr("do not overlap in time"));
}

TEST_F(PlotCommand, BadInputNamesTheFile) {
  const std::string bad = dir.file("bad.traj.csv");
  {
    std::ofstream f(bad);
    f << "time,pelvis_px,pelvis_py\n0,0,0\n";
  }
  const auto r = test::run_cli("plot " + bad + " -o " + dir.file("x.svg"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("bad.traj.csv"));
  EXPECT_THAT(r.output, HasSubstr("'pelvis' has only 2 of the columns _px, _py, _pz"));
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.svg")));
  EXPECT_EQ(test::run_cli("plot " + traj).exit_code, 2) << "-o is required";
}

TEST_F(PlotCommand, ReadsAVerticalForceColumn) {
  const std::string with_f = dir.file("f.traj.csv");
  {
    std::ofstream f(with_f);
    f << "time,pelvis_px,pelvis_py,pelvis_pz,pelvis_fz\n0,0,0,0,9.81\n0.01,0,0,0,\n0.02,0,0,0,12.5\n";
  }
  const auto fz = read_vertical_force_column(with_f);
  ASSERT_EQ(fz.size(), 3u);
  EXPECT_DOUBLE_EQ(fz[2], 12.5);
  EXPECT_TRUE(std::isnan(fz[1]));
  EXPECT_TRUE(read_vertical_force_column(traj).empty());
  const std::string out = dir.file("f.svg");
  ASSERT_EQ(test::run_cli("plot " + with_f + " -o " + out + " --no-png").exit_code, 0);
  EXPECT_THAT(slurp(out), Not(HasSubstr("Derived")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("f.png")));
}

}  // namespace
}  // namespace mmocap::report
