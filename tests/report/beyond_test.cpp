// reproduce's table "beyond the paper" (issue 12): a row per motion class with the targets beside.

#include <gtest/gtest.h>

#include <string>

#include "mmocap/report/reproduce.hpp"
#include "test_paths.hpp"

namespace mmocap::report {
namespace {

TEST(Beyond, TargetsFollowTheIssue) {
  EXPECT_DOUBLE_EQ(beyond_target_horizontal_m(MotionClass::jump, 3.0), 0.10);
  EXPECT_DOUBLE_EQ(beyond_target_horizontal_m(MotionClass::walk, 8.0), 0.15);
  EXPECT_DOUBLE_EQ(beyond_target_horizontal_m(MotionClass::walk, 20.0), 0.30);  // 1.5 % beyond 10 m
}

// One trial of the scenario rows and the shared clips: every row runs, and INT is worse than Est+ZUPT on the
// walks that the estimator handles today.
TEST(BeyondSharedData, EveryRowRunsAndPrintsItsTarget) {
  MMOCAP_NEEDS_SHARED_DATA();
  ReproduceOptions o;
  o.trials = 1;
  const auto rows = run_beyond(o, test::shared_data("bvh"));
  ASSERT_EQ(rows.size(), 16u);
  for (const BeyondRow& r : rows) {
    EXPECT_TRUE(r.skipped.empty()) << r.motion << ": " << r.skipped;
    EXPECT_EQ(r.trials.size(), 1u) << r.motion;
  }
  EXPECT_EQ(rows[0].motion, "walk-backward (scenario)");
  EXPECT_GT(rows[0].trials[0].integration.rmse_horizontal_m, 5.0 * rows[0].trials[0].zupt.rmse_horizontal_m);
  const std::string text = format_beyond(rows, o);
  for (const char* s : {"Beyond the paper", "ZUPT X / Y / Z", "INT X / Y / Z", "target", "run 09_03 (CMU)",
                        "hop 83_45 (CMU)", "jump-rope (scenario)"}) {
    EXPECT_NE(text.find(s), std::string::npos) << s;
  }
  // --motion: only the rows whose name contains the text.
  o.beyond_only = "(CMU)";
  const auto clips = run_beyond(o, test::shared_data("bvh"));
  EXPECT_EQ(clips.size(), 6u);
  for (const BeyondRow& r : clips) EXPECT_NE(r.motion.find("(CMU)"), std::string::npos) << r.motion;
  o.beyond_only.clear();
  // A folder without the clips: their rows say so.
  const auto none = run_beyond(o, "/nonexistent");
  EXPECT_NE(none.back().skipped.find("no such file"), std::string::npos);
}

}  // namespace
}  // namespace mmocap::report
