// The feet's streamed estimate (pipeline/feet_stream.hpp) is estimate_feet()'s to the bit, whatever the chunks
// and however often the phase window is labelled: simulated walks and runs (lost samples, the rolling-rest
// updates, the swing smoother), real foot sets (gaitmap, x-io) and CMU runs driving the simulator.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mmocap/core/error.hpp"
#include "mmocap/io/recording_input.hpp"
#include "mmocap/pipeline/feet_stream.hpp"
#include "mmocap/simulation/simulate.hpp"
#include "test_paths.hpp"

namespace mmocap::pipeline {
namespace {

// The recording's foot sensors alone (and the pelvis, which the feet's estimate does not use, with_pelvis).
Recording feet_of(const Recording& rec, bool with_pelvis) {
  Recording out = rec;
  out.sensors.clear();
  for (const SensorSeries& s : rec.sensors) {
    if (s.name == "foot_l" || s.name == "foot_r" || (with_pelvis && s.name == "pelvis")) out.sensors.push_back(s);
  }
  return out;
}

Recording rows(const Recording& rec, std::size_t begin, std::size_t end) {
  Recording out = rec;
  const auto b = static_cast<std::ptrdiff_t>(begin), e = static_cast<std::ptrdiff_t>(end);
  out.time_s.assign(rec.time_s.begin() + b, rec.time_s.begin() + e);
  for (std::size_t s = 0; s < rec.sensors.size(); ++s) {
    out.sensors[s].samples.assign(rec.sensors[s].samples.begin() + b, rec.sensors[s].samples.begin() + e);
  }
  return out;
}

// One read of `rec` in chunks of `chunk_rows`: the recording as `open` gives it, each call a new read.
ReadChunk read_of(const Recording& rec, std::size_t chunk_rows) {
  auto next = std::make_shared<std::size_t>(0);
  return ReadChunk([&rec, chunk_rows, next](Recording& chunk) {
    if (*next >= rec.size()) return false;
    const std::size_t end = std::min(rec.size(), *next + chunk_rows);
    chunk = rows(rec, *next, end);
    *next = end;
    return true;
  });
}

Trajectory streamed(const Recording& rec, const Body* body, const FeetOptions& options, std::size_t chunk_rows,
                    std::size_t block_rows, StreamedFeet* summary = nullptr) {
  const OpenRecording open = [&] { return read_of(rec, chunk_rows); };
  Trajectory t;
  const WriteRows write = [&](const Trajectory& part) {
    auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
    append(t.time_s, part.time_s);
    append(t.phase, part.phase);
    append(t.support, part.support);
    for (std::size_t s = 0; s < kSegmentCount; ++s) append(t.q_WB[s], part.q_WB[s]);
    for (std::size_t f = 0; f < 2; ++f) {
      append(t.p_W_foot[f], part.p_W_foot[f]);
      append(t.contact[f], part.contact[f]);
    }
  };
  FeetStreamLimits limits;
  limits.label_block_rows = block_rows;
  const Recording header = rows(rec, 0, 0);
  EXPECT_TRUE(can_stream_feet(header, options));
  const StreamedFeet s = estimate_feet_stream(header, open, body, options, write, limits);
  if (summary != nullptr) *summary = s;
  return t;
}

void expect_same(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.support, b.support);
  for (std::size_t f = 0; f < 2; ++f) {
    EXPECT_EQ(a.p_W_foot[f], b.p_W_foot[f]);  // bit for bit
    EXPECT_EQ(a.contact[f], b.contact[f]);
  }
  for (std::size_t s = 0; s < kSegmentCount; ++s) {
    ASSERT_EQ(a.q_WB[s].size(), b.q_WB[s].size());
    for (std::size_t i = 0; i < a.q_WB[s].size(); ++i) ASSERT_EQ(a.q_WB[s][i].coeffs(), b.q_WB[s][i].coeffs());
  }
}

sim::Simulation simulated(sim::Scenario scenario, double drop_rate, std::uint64_t seed) {
  sim::SimulationConfig cfg;
  cfg.scenario = scenario;
  cfg.seed = seed;
  cfg.noise = sim::NoisePreset::mems;
  cfg.drop_rate = drop_rate;
  return sim::simulate(cfg);
}

TEST(FeetStream, IsTheWholeRecordingEstimateToTheBitOnSimulatedWalksAndRuns) {
  std::size_t runs = 0, walks = 0, contacts = 0;
  for (const auto& [scenario, drop] : std::vector<std::pair<sim::Scenario, double>>{
           {sim::Scenario::walk_line, 0.02}, {sim::Scenario::walk_circle, 0.0}, {sim::Scenario::run, 0.0}}) {
    const sim::Simulation s = simulated(scenario, drop, 5);
    for (const int variant : {0, 1, 2}) {
      const bool smoother = variant == 1;
      FeetOptions options;
      ASSERT_GT(options.foot_ins.velocity_walk_m2ps3, 0.0);  // the feet's default: the trapezoid's miss as variance
      options.swing_smoother.enabled = smoother;
      // A still test too strict for a running foot: swings over max_swing_s, closed by the rolling-rest updates.
      if (variant == 2) {
        options.foot_ins.max_acc_deviation_m_s2 = 0.01;
        options.foot_ins.max_gyro_rad_s = 0.05;
      }
      const Recording rec = feet_of(s.recording, scenario == sim::Scenario::walk_circle);
      const FeetEstimate whole = estimate_feet(rec, &s.measured_body, options);
      for (const Phase p : whole.trajectory.phase) {
        runs += p == Phase::run ? 1 : 0;
        walks += p == Phase::walk ? 1 : 0;
      }
      for (std::size_t f = 0; f < 2; ++f) {
        for (std::uint8_t c : whole.trajectory.contact[f]) contacts += c;
      }
      for (const auto& [chunk, block] : std::vector<std::pair<std::size_t, std::size_t>>{{1, 300}, {977, 4096}}) {
        SCOPED_TRACE(::testing::Message() << "scenario " << static_cast<int>(scenario) << " smoother " << smoother
                                          << " chunk " << chunk << " block " << block);
        StreamedFeet summary;
        expect_same(streamed(rec, &s.measured_body, options, chunk, block, &summary), whole.trajectory);
        EXPECT_EQ(summary.samples, rec.size());
        EXPECT_TRUE(summary.feet_apart_known);
        EXPECT_EQ(summary.p_W_end[0], whole.trajectory.p_W_foot[0].back());
      }
    }
  }
  EXPECT_GT(runs, 0u);  // the run's phases were compared where they are `run`
  EXPECT_GT(walks, 0u);
  EXPECT_GT(contacts, 0u);
}

// gaitmap's 2 x 20 m walk (both feet) and x-io's long loop (one foot, 1.1 % of its samples missing).
TEST(FeetStream, IsTheWholeRecordingEstimateOnRealFootSets) {
  MMOCAP_NEEDS_SHARED_DATA();
  for (const char* path : {"feet/gaitmap/imu_sample.csv", "feet/xio-gait-tracking/long_walk.csv"}) {
    RecordingInput in;
    in.paths = {test::shared_data(path)};
    in.format = guess_recording_format(in.paths);
    const Recording rec = read_recording_input(in);
    const FeetOptions options;
    ASSERT_GT(options.foot_ins.velocity_walk_m2ps3, 0.0);
    const FeetEstimate whole = estimate_feet(rec, nullptr, options);
    const std::size_t small = rec.size() < 10000 ? 200 : 1500;  // labelled often, on a window of a few seconds
    for (const auto& [chunk, block] : std::vector<std::pair<std::size_t, std::size_t>>{{4096, 4096}, {333, small}}) {
      SCOPED_TRACE(::testing::Message() << path << " chunk " << chunk << " block " << block);
      expect_same(streamed(rec, nullptr, options, chunk, block), whole.trajectory);
    }
  }
}

// CMU runs driving the simulator: feet that roll through their contacts, where the rolling-rest instants take
// zero-velocity updates and end strides.
TEST(FeetStream, IsTheWholeRecordingEstimateOnBvhDrivenRuns) {
  MMOCAP_NEEDS_SHARED_DATA();
  for (const char* clip : {"cmu_09_03_run", "cmu_16_35_run"}) {
    SCOPED_TRACE(clip);
    sim::SimulationConfig cfg;
    cfg.bvh_path = test::shared_data(std::string("bvh/") + clip + ".bvh");
    cfg.seed = 1;
    cfg.noise = sim::NoisePreset::mems;
    cfg.rate_hz = 200.0;
    const sim::Simulation s = sim::simulate(cfg);
    const Recording rec = feet_of(s.recording, false);
    const FeetOptions options;
    FeetEstimate whole;
    try {
      whole = estimate_feet(rec, &s.measured_body, options);
    } catch (const InputError& e) {
      EXPECT_THROW(streamed(rec, &s.measured_body, options, 1000, 512), InputError);
      continue;
    }
    expect_same(streamed(rec, &s.measured_body, options, 1000, 512), whole.trajectory);
  }
}

void expect_same(const std::vector<gait::Stride>& a, const std::vector<gait::Stride>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    SCOPED_TRACE(::testing::Message() << "stride " << k);
    EXPECT_EQ(a[k].foot, b[k].foot);
    for (const auto field : {&gait::Stride::start_s, &gait::Stride::end_s, &gait::Stride::ic_s, &gait::Stride::tc_s,
                             &gait::Stride::length_m, &gait::Stride::time_s, &gait::Stride::stance_s,
                             &gait::Stride::swing_s, &gait::Stride::cadence_spm, &gait::Stride::speed_mps,
                             &gait::Stride::clearance_m, &gait::Stride::turning_rad}) {
      EXPECT_EQ(a[k].*field, b[k].*field);  // bit for bit
    }
    EXPECT_TRUE(a[k].width_m == b[k].width_m || (std::isnan(a[k].width_m) && std::isnan(b[k].width_m)));
  }
}

// The feet's sensors turned half a turn about their Z (a physical mounting: the gyroscope's X and Y and the sagittal
// axis with them change sign), so that the axis's sign is voted the other way.
Recording turned_about_z(Recording rec) {
  for (SensorSeries& s : rec.sensors) {
    for (ImuSample& x : s.samples) {
      for (Eigen::Vector3d* v : {&x.acc_S, &x.gyr_S, &x.mag_S}) v->head<2>() = -v->head<2>();
    }
  }
  return rec;
}

// gait's stride table from the stream (find_strides_stream: the sagittal axis from a first pass, the strides on
// the phase window) is the whole trajectory's, simulated and real, with either sign of the axis.
TEST(FeetStream, FindsTheWholeTrajectorysStridesToTheBit) {
  MMOCAP_NEEDS_SHARED_DATA();
  struct Case {
    std::string what;
    Recording rec;
    const Body* body;
  };
  std::vector<Case> cases;
  const sim::Simulation walk = simulated(sim::Scenario::walk_line, 0.02, 5);
  const sim::Simulation run = simulated(sim::Scenario::run, 0.0, 5);
  cases.push_back({"walk", feet_of(walk.recording, false), &walk.measured_body});
  cases.push_back({"walk, the full suit", walk.recording, &walk.measured_body});  // the feet's sensors read alone
  cases.push_back({"run", feet_of(run.recording, false), &run.measured_body});
  for (const char* path : {"feet/gaitmap/imu_sample.csv", "feet/xio-gait-tracking/long_walk.csv"}) {
    RecordingInput in;
    in.paths = {test::shared_data(path)};
    in.format = guess_recording_format(in.paths);
    const Recording rec = read_recording_input(in);
    cases.push_back({path, rec, nullptr});
    cases.push_back({std::string(path) + " turned", turned_about_z(rec), nullptr});
  }
  std::size_t strides = 0, flipped = 0, kept = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const FeetOptions options;
    const FeetEstimate whole = estimate_feet(c.rec, c.body, options);
    FeetStreamLimits limits;
    limits.label_block_rows = 700;  // many labellings, each stride taken from one of them
    const Recording header = rows(c.rec, 0, 0);
    Trajectory traj;
    const StreamedGait s = find_strides_stream(header, [&] { return read_of(c.rec, 1111); }, c.body, options,
                                               [&](const Trajectory& part) { traj.time_s.insert(traj.time_s.end(),
                                                                                                 part.time_s.begin(),
                                                                                                 part.time_s.end()); },
                                               limits);
    EXPECT_EQ(traj.time_s, whole.trajectory.time_s);
    expect_same(s.strides, whole.strides);
    strides += whole.strides.size();
    for (Side side : kSides) {
      if (!s.feet.measured[index(side)]) continue;
      // The unsigned axis of the whole trajectory, against the signed one of the stream.
      Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
      const SensorSeries& foot_series = *c.rec.find(name(foot(side)));
      for (std::size_t i = 0; i < c.rec.size(); ++i) {
        gait::add_swing_scatter(m, whole.trajectory.contact[index(side)][i], foot_series.samples[i].gyr_S);
      }
      const Eigen::Vector3d a = gait::principal_axis(m);
      flipped += s.sagittal_axis_S[index(side)] == -a ? 1 : 0;
      kept += s.sagittal_axis_S[index(side)] == a ? 1 : 0;
    }
  }
  EXPECT_GT(strides, 100u);
  EXPECT_GT(flipped, 0u);  // both signs taken
  EXPECT_GT(kept, 0u);
}

// The foot's own acceleration taken off before its filter needs each swing's landing first: the whole recording.
TEST(FeetStream, IsNotUsedWhereTheFilterTakesTheFootsOwnAccelerationOff) {
  const Recording rec = feet_of(simulated(sim::Scenario::walk_line, 0.0, 5).recording, false);
  FeetOptions options;
  EXPECT_TRUE(can_stream_foot_sensors(rec, options));
  options.acc_compensation = 1.0;
  EXPECT_FALSE(can_stream_foot_sensors(rec, options));
}

TEST(FeetStream, ThrowsNeedsWholeRecordingWhenTheFirstStrideComesTooLate) {
  const sim::Simulation s = simulated(sim::Scenario::walk_line, 0.0, 5);
  const Recording rec = feet_of(s.recording, false);
  const OpenRecording open = [&] {
    auto done = std::make_shared<bool>(false);
    return ReadChunk([&rec, done](Recording& chunk) {
      if (*done) return false;
      chunk = rec;
      *done = true;
      return true;
    });
  };
  FeetStreamLimits limits;
  limits.max_heading_wait_s = 0.5;  // the walk's first stride ends later
  std::size_t written = 0;
  EXPECT_THROW(estimate_feet_stream(rows(rec, 0, 0), open, nullptr, FeetOptions{},
                                    [&](const Trajectory& t) { written += t.size(); }, limits),
               NeedsWholeRecording);
  EXPECT_EQ(written, 0u);
}

TEST(FeetStream, LabelsThePhasesOncePerBlockAtAnyRate) {
  // At 1 kHz the phase window's margin (~6 s) holds more rows than a block: a labelling must still come once per
  // block of new rows, not on every row once the margin's rows alone fill a block.
  sim::SimulationConfig cfg;
  cfg.scenario = sim::Scenario::walk_line;
  cfg.seed = 5;
  cfg.noise = sim::NoisePreset::mems;
  cfg.rate_hz = 1000.0;
  cfg.options.duration_s = 15.0;
  const sim::Simulation s = sim::simulate(cfg);
  const Recording rec = feet_of(s.recording, false);
  std::size_t writes = 0;
  Trajectory t;
  FeetStreamLimits limits;
  estimate_feet_stream(rows(rec, 0, 0), [&] { return read_of(rec, 1000); }, nullptr, FeetOptions{},
                       [&](const Trajectory& part) {
                         ++writes;
                         t.time_s.insert(t.time_s.end(), part.time_s.begin(), part.time_s.end());
                       },
                       limits);
  EXPECT_EQ(t.time_s, rec.time_s);
  EXPECT_LE(writes, rec.size() / limits.label_block_rows + 2);
}

TEST(FeetStream, AFootGoneSilentIsHeldNoLongerThanAnOpenSwing) {
  // foot_r's sensor stops 4 s into a 15 s walk: its rows carry the last position and wait as an open swing does,
  // so the limit applies to them too (they would otherwise pile up to the end, and foot_l's with them).
  const sim::Simulation s = simulated(sim::Scenario::walk_line, 0.0, 5);
  Recording rec = feet_of(s.recording, false);
  ASSERT_GT(rec.time_s.back(), 14.0);
  SensorSeries& right = rec.sensors[rec.sensors[0].name == "foot_r" ? 0 : 1];
  ASSERT_EQ(right.name, "foot_r");
  for (std::size_t i = 0; i < rec.size(); ++i) {
    if (rec.time_s[i] > 4.0) right.samples[i] = ImuSample{};
  }
  ASSERT_FALSE(right.samples.back().has_inertial());
  FeetStreamLimits limits;
  limits.max_open_swing_s = 5.0;
  FeetOptions options;
  options.rolling_rest.reset();  // no rolling-rest plan, whose own open-swing limit could catch it first
  EXPECT_THROW(estimate_feet_stream(rows(rec, 0, 0), [&] { return read_of(rec, 500); }, nullptr, options,
                                    [](const Trajectory&) {}, limits),
               NeedsWholeRecording);
}

TEST(FeetStream, ARecordingThatChangesBetweenItsTwoReadsIsRefused) {
  // A logger still appending to the file: the second read is longer (or shorter) than the first.
  const sim::Simulation s = simulated(sim::Scenario::run, 0.0, 5);
  const Recording rec = feet_of(s.recording, false);
  const Recording shorter = rows(rec, 0, rec.size() - 300);
  for (const auto& [first, second] : {std::pair{&shorter, &rec}, std::pair{&rec, &shorter}}) {
    auto reads = std::make_shared<int>(0);
    const OpenRecording open = [&, reads] { return read_of((*reads)++ == 0 ? *first : *second, 700); };
    try {
      estimate_feet_stream(rows(rec, 0, 0), open, nullptr, FeetOptions{}, [](const Trajectory&) {});
      ADD_FAILURE() << "not refused";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("changed between its two reads"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace mmocap::pipeline
