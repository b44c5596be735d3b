// Progress: throttled callbacks, a clock read only every so many units, silent by default.

#include "mmocap/core/progress.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

namespace mmocap {
namespace {

using ::testing::HasSubstr;

TEST(Progress, SilentByDefault) {
  Progress p;
  p.begin("x", 10);
  for (int i = 0; i < 1000; ++i) p.advance();
  p.finish();
  EXPECT_FALSE(p.active());
  EXPECT_EQ(p.clock_reads(), 0u);
}

TEST(Progress, AtMostTenUpdatesASecondAndFewClockReads) {
  double now = 0;
  std::vector<ProgressUpdate> seen;
  Progress p([&](const ProgressUpdate& u) { seen.push_back(u); }, 0.1, [&] { return now; });
  const std::size_t n = 2'000'000;
  p.begin("estimating", n);
  for (std::size_t i = 0; i < n; ++i) {
    now += 1e-6;  // each unit costs 1 us: the job takes 2 s
    p.advance();
  }
  p.finish();
  ASSERT_GE(seen.size(), 15u);
  EXPECT_LE(seen.size(), 2.0 / 0.1 + 3) << "throttled to the interval";
  for (std::size_t i = 1; i + 1 < seen.size(); ++i) EXPECT_GE(seen[i].elapsed_s - seen[i - 1].elapsed_s, 0.1 - 1e-9);
  EXPECT_LT(p.clock_reads(), 2.0 / 0.01 * 3) << "about 100 clock reads a second, not one per unit";
  EXPECT_TRUE(seen.back().finished);
  EXPECT_EQ(seen.back().done, n);
  EXPECT_EQ(seen.back().stage, "estimating");
  EXPECT_NEAR(seen.back().stage_elapsed_s, 2.0, 1e-3) << "the stage began at 0: the rate is done / 2 s";
}

TEST(Progress, SlowUnitsStillReport) {
  double now = 0;
  int calls = 0;
  Progress p([&](const ProgressUpdate&) { ++calls; }, 0.1, [&] { return now; });
  p.begin("slow", 20);
  for (int i = 0; i < 20; ++i) {
    now += 0.5;  // half a second a unit: the stride must shrink to 1
    p.advance();
  }
  EXPECT_GE(calls, 12);
}

TEST(Progress, EveryStageIsReportedAtOnce) {
  double now = 0;
  std::vector<std::string> stages;
  Progress p([&](const ProgressUpdate& u) { stages.emplace_back(u.stage); }, 0.1, [&] { return now; });
  p.begin("reading", 0);
  p.begin("estimating", 10);
  p.begin("writing", 10);
  EXPECT_EQ(stages, (std::vector<std::string>{"reading", "estimating", "writing"}));
}

TEST(Progress, Lines) {
  EXPECT_EQ(progress_line({"estimating", 42, 100, 12.34, false}), "estimating [########            ]  42%")
      << "no rate before the stage has run 0.2 s";
  // 4200 samples in 2 s: 2.1 k/s, and the 5800 left take 2.8 s at that rate.
  EXPECT_EQ(progress_line({"estimating", 4200, 10000, 12.34, false, 2.0}),
            "estimating [########            ]  42% 2.1 k/s, 2.8 s left");
  EXPECT_THAT(progress_line({"orienting", 1, 700, 1, false, 1.0}), HasSubstr("1.0/s, 11 min 39 s left"));
  EXPECT_EQ(progress_line({"reading", 1200, 0, 3.05, false}), "reading 1200 (3.0 s)");
  EXPECT_THAT(progress_line({"x", 200, 100, 1, false}), HasSubstr("100%"));
}

}  // namespace
}  // namespace mmocap
