// The streamed estimate (pipeline/estimate_stream.hpp) is the whole-recording estimate to the bit, whatever the
// chunks and however often it cuts; the chunked readers and writer are their whole-file versions.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "mmocap/core/error.hpp"
#include "mmocap/io/data_quality.hpp"
#include "mmocap/io/recording_csv.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/pipeline/estimate_recording.hpp"
#include "mmocap/pipeline/estimate_stream.hpp"
#include "mmocap/simulation/simulate.hpp"
#include "temp_dir.hpp"

namespace mmocap::pipeline {
namespace {

sim::Simulation simulated(sim::Scenario scenario, double drop_rate, std::uint64_t seed) {
  sim::SimulationConfig cfg;
  cfg.scenario = scenario;
  cfg.seed = seed;
  cfg.noise = sim::NoisePreset::mems;
  cfg.drop_rate = drop_rate;
  return sim::simulate(cfg);
}

// Rows [begin, end) of a recording, as a chunk holds them.
Recording rows(const Recording& rec, std::size_t begin, std::size_t end) {
  Recording out = rec;
  const auto b = static_cast<std::ptrdiff_t>(begin), e = static_cast<std::ptrdiff_t>(end);
  out.time_s.assign(rec.time_s.begin() + b, rec.time_s.begin() + e);
  for (std::size_t s = 0; s < rec.sensors.size(); ++s) {
    out.sensors[s].samples.assign(rec.sensors[s].samples.begin() + b, rec.sensors[s].samples.begin() + e);
  }
  for (auto& x : out.extra) x.values.clear();
  return out;
}

struct Streamed {
  Trajectory traj;
  StreamedEstimate summary;
  std::size_t writes = 0;
};

Streamed stream(const Recording& rec, const Body& body, const EstimateOptions& options, std::size_t chunk_rows,
                std::size_t cut_every) {
  Recording header = rows(rec, 0, 0);
  std::size_t next = 0;
  const ReadChunk read = [&](Recording& chunk) {
    if (next >= rec.size()) return false;
    const std::size_t end = std::min(rec.size(), next + chunk_rows);
    chunk = rows(rec, next, end);
    next = end;
    return true;
  };
  Streamed out;
  const WriteRows write = [&](const Trajectory& part) {
    ++out.writes;
    auto& t = out.traj;
    t.time_s.insert(t.time_s.end(), part.time_s.begin(), part.time_s.end());
    t.p_W_root.insert(t.p_W_root.end(), part.p_W_root.begin(), part.p_W_root.end());
    t.phase.insert(t.phase.end(), part.phase.begin(), part.phase.end());
    t.support.insert(t.support.end(), part.support.begin(), part.support.end());
    t.sensors_missing.insert(t.sensors_missing.end(), part.sensors_missing.begin(), part.sensors_missing.end());
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      t.q_WB[s].insert(t.q_WB[s].end(), part.q_WB[s].begin(), part.q_WB[s].end());
    }
  };
  EXPECT_TRUE(can_stream(header, &body, options));
  out.summary = estimate_stream(header, read, body, options, write, cut_every);
  return out;
}

void expect_same(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.p_W_root, b.p_W_root);  // bit for bit
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.support, b.support);
  EXPECT_EQ(a.sensors_missing, b.sensors_missing);
  for (std::size_t s = 0; s < kSegmentCount; ++s) {
    ASSERT_EQ(a.q_WB[s].size(), b.q_WB[s].size());
    for (std::size_t i = 0; i < a.q_WB[s].size(); ++i) ASSERT_EQ(a.q_WB[s][i].coeffs(), b.q_WB[s][i].coeffs());
  }
}

std::size_t count_flights(const Trajectory& t) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) n += t.phase[i] == Phase::flight && (i == 0 || t.phase[i - 1] != Phase::flight);
  return n;
}

// Jumps, squats, jump rope and a walk with lost samples: the offline relabelling (short flights, squats,
// countermovements) is where a cut could go wrong.
TEST(EstimateStream, IsTheWholeRecordingEstimateToTheBitForAnyChunkAndCut) {
  const std::vector<std::pair<sim::Scenario, double>> cases = {{sim::Scenario::walk_line, 0.02},
                                                               {sim::Scenario::jump_vertical, 0.0},
                                                               {sim::Scenario::squat, 0.0},
                                                               {sim::Scenario::jump_rope, 0.0},
                                                               {sim::Scenario::compound, 0.01}};
  for (const auto& [scenario, drop] : cases) {
    const sim::Simulation s = simulated(scenario, drop, 4);
    for (const Method method : {Method::zupt, Method::paper}) {
      EstimateOptions options;
      options.method = method;
      options.write_orientations = method == Method::paper;
      const RecordingEstimate whole = estimate_recording(s.recording, &s.measured_body, options);
      ASSERT_FALSE(whole.trajectory.phase.empty());
      std::size_t cuts_seen = 0;
      for (const auto& [chunk, cut] : std::vector<std::pair<std::size_t, std::size_t>>{{1, 1}, {97, 200}, {100000, 4096}}) {
        SCOPED_TRACE(::testing::Message() << "scenario " << static_cast<int>(scenario) << " chunk " << chunk << " cut " << cut);
        const Streamed st = stream(s.recording, s.measured_body, options, chunk, cut);
        expect_same(st.traj, whole.trajectory);
        EXPECT_EQ(st.summary.samples, s.recording.size());
        EXPECT_EQ(st.summary.flights, count_flights(whole.trajectory));
        EXPECT_EQ(st.summary.p_W_root_end, whole.trajectory.p_W_root.back());
        cuts_seen = std::max(cuts_seen, st.writes);
      }
      EXPECT_GT(cuts_seen, 10u);  // the small cut intervals did cut: the test tests cuts
    }
  }
}

TEST(EstimateStream, WhatNeedsTheWholeRecordingIsNotStreamed) {
  const sim::Simulation s = simulated(sim::Scenario::walk_line, 0.0, 4);
  const Recording header = rows(s.recording, 0, 0);
  EstimateOptions options;
  EXPECT_TRUE(can_stream(header, &s.measured_body, options));
  EXPECT_FALSE(can_stream(header, nullptr, options));
  Body no_mountings = s.measured_body;
  no_mountings.sensor(Segment::shank_l).q_BS.reset();
  EXPECT_FALSE(can_stream(header, &no_mountings, options));
  EstimateOptions smooth = options;
  smooth.smooth_orientation = true;
  EXPECT_FALSE(can_stream(header, &s.measured_body, smooth));
  EstimateOptions madgwick = options;
  madgwick.orientation.filter = FilterKind::madgwick;
  EXPECT_FALSE(can_stream(header, &s.measured_body, madgwick));
  EstimateOptions pelvis = options;
  pelvis.params.heading = kinematics::HeadingReference::pelvis;
  EXPECT_FALSE(can_stream(header, &s.measured_body, pelvis));
  Recording feet = header;
  feet.sensors.erase(feet.sensors.begin());  // the pelvis
  EXPECT_FALSE(can_stream(feet, &s.measured_body, options));
}

TEST(EstimateStream, ARecordingWithoutAnOrientationIsRefusedAsWhole) {
  const sim::Simulation s = simulated(sim::Scenario::walk_line, 0.0, 4);
  Recording rec = rows(s.recording, 0, 50);
  for (auto& x : rec.sensors[2].samples) x = ImuSample{};  // one sensor never gives a sample
  EXPECT_THROW(estimate_recording(rec, &s.measured_body, {}), InputError);
  EXPECT_THROW(stream(rec, s.measured_body, {}, 10, 10), InputError);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(EstimateStream, ChunkedReaderScreenAndWriterAreTheWholeFileOnes) {
  test::TempDir dir;
  sim::Simulation s = simulated(sim::Scenario::walk_line, 0.03, 5);
  s.recording.sensors[3].samples[500].acc_S.x() = 1e4;  // beyond the plausible range: screened out
  const std::string csv = dir.file("rec.csv");
  write_recording_csv(s.recording, csv);
  Recording whole = read_recording_csv(csv);
  const auto warnings = quality_warnings(screen_recording(whole));
  ASSERT_FALSE(warnings.empty());  // the lost samples and the outlier are worth a warning

  RecordingCsvStream in(csv);
  RecordingScreen screen(in.header());
  Recording chunk;
  Recording joined = in.header();
  while (in.next(chunk, 333)) {
    screen.screen(chunk);
    joined.time_s.insert(joined.time_s.end(), chunk.time_s.begin(), chunk.time_s.end());
    for (std::size_t k = 0; k < chunk.sensors.size(); ++k) {
      auto& to = joined.sensors[k].samples;
      to.insert(to.end(), chunk.sensors[k].samples.begin(), chunk.sensors[k].samples.end());
    }
  }
  EXPECT_TRUE(chunk.time_s.empty());
  EXPECT_EQ(joined.time_s, whole.time_s);
  for (std::size_t k = 0; k < whole.sensors.size(); ++k) {
    for (std::size_t i = 0; i < whole.size(); ++i) {
      const ImuSample& a = joined.sensors[k].samples[i];
      const ImuSample& b = whole.sensors[k].samples[i];
      ASSERT_TRUE(a.acc_S.cwiseEqual(b.acc_S).all() || (a.acc_S.hasNaN() && b.acc_S.hasNaN())) << k << " " << i;
      ASSERT_TRUE(a.gyr_S.cwiseEqual(b.gyr_S).all() || (a.gyr_S.hasNaN() && b.gyr_S.hasNaN())) << k << " " << i;
    }
  }
  EXPECT_EQ(quality_warnings(screen.quality()), warnings);

  // The trajectory in three pieces and whole: the same bytes.
  const Trajectory& t = s.truth;
  write_trajectory_csv(t, dir.file("whole.csv"));
  TrajectoryCsvWriter writer(dir.file("parts.csv"), TrajectoryColumns::of(t));
  for (const auto& [b, e] : std::vector<std::pair<std::size_t, std::size_t>>{{0, 1}, {1, 700}, {700, t.size()}}) {
    Trajectory part;
    const auto slice = [&](const auto& from, auto& to) {
      if (!from.empty()) to.assign(from.begin() + static_cast<std::ptrdiff_t>(b), from.begin() + static_cast<std::ptrdiff_t>(e));
    };
    slice(t.time_s, part.time_s);
    slice(t.p_W_root, part.p_W_root);
    slice(t.phase, part.phase);
    slice(t.support, part.support);
    slice(t.sensors_missing, part.sensors_missing);
    for (std::size_t k = 0; k < 2; ++k) slice(t.contact[k], part.contact[k]);
    for (std::size_t k = 0; k < kSegmentCount; ++k) slice(t.q_WB[k], part.q_WB[k]);
    for (std::size_t k = 0; k < 2; ++k) slice(t.p_W_foot[k], part.p_W_foot[k]);
    writer.write(part);
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("parts.csv")));  // nothing before commit
  writer.commit();
  EXPECT_EQ(slurp(dir.file("parts.csv")), slurp(dir.file("whole.csv")));
  EXPECT_GT(slurp(dir.file("whole.csv")).size(), 10000u);
}

}  // namespace
}  // namespace mmocap::pipeline
