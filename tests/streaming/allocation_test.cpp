// StreamingEstimator::update allocates nothing (docs/STYLE.md: per-sample work without heap allocation): this
// program replaces the global operator new with one that counts while a flag is up.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <vector>

#include "mmocap/pipeline/feet_stream.hpp"
#include "streaming/frames.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<std::size_t> g_allocations{0};
}  // namespace

// The replacements pair malloc with free; GCC's -Wmismatched-new-delete, seeing gtest's `new TestClass` inlined
// into our operator delete at -O1 (the sanitizer build), takes them for mismatched.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace mmocap::pipeline {
namespace {

TEST(StreamingEstimatorAllocation, UpdateAllocatesNothingOnAWalkWithDroppedSamples) {
  const sim::Simulation s = test::simulated_walk(0.02);
  std::vector<std::array<const ImuSample*, kSegmentCount>> frames;
  for (std::size_t i = 0; i < s.recording.size(); ++i) frames.push_back(test::frame(s.recording, i));
  StreamingEstimator est = test::estimator_for(s.measured_body);
  std::size_t outputs = 0;
  g_allocations = 0;
  g_counting = true;
  for (std::size_t i = 0; i < frames.size(); ++i) outputs += est.update(s.recording.time_s[i], frames[i]) ? 1 : 0;
  g_counting = false;
  EXPECT_GT(outputs, frames.size() / 2);  // the estimate ran (allocations after initialisation count too)
  EXPECT_EQ(g_allocations.load(), 0u);
  // The counter counts: a vector's growth is seen.
  g_counting = true;
  std::vector<int> v(1000);
  g_counting = false;
  EXPECT_GT(g_allocations.load(), 0u);
  EXPECT_EQ(v.size(), 1000u);
}


// The feet's stream (pipeline/feet_stream.hpp) allocates per chunk, per labelling of the phase window and while
// its buffers grow to their working size, not per sample: four minutes of walking allocate hardly more than two.
std::size_t feet_stream_allocations(double duration_s) {
  sim::SimulationConfig cfg;
  cfg.scenario = sim::Scenario::walk_line;
  cfg.seed = 3;
  cfg.noise = sim::NoisePreset::mems;
  cfg.options.duration_s = duration_s;
  cfg.drop_rate = 0.02;
  const sim::Simulation s = sim::simulate(cfg);
  Recording rec = s.recording;
  std::erase_if(rec.sensors, [](const SensorSeries& x) { return x.name != "foot_l" && x.name != "foot_r"; });
  Recording header = rec;
  header.time_s.clear();
  for (auto& x : header.sensors) x.samples.clear();
  const std::size_t chunk_rows = 4096;
  std::vector<Recording> chunks;  // made before counting
  for (std::size_t b = 0; b < rec.size(); b += chunk_rows) {
    const auto from = static_cast<std::ptrdiff_t>(b), to = static_cast<std::ptrdiff_t>(std::min(rec.size(), b + chunk_rows));
    Recording c = header;
    c.time_s.assign(rec.time_s.begin() + from, rec.time_s.begin() + to);
    for (std::size_t k = 0; k < rec.sensors.size(); ++k) {
      c.sensors[k].samples.assign(rec.sensors[k].samples.begin() + from, rec.sensors[k].samples.begin() + to);
    }
    chunks.push_back(std::move(c));
  }
  const OpenRecording open = [&] {
    return ReadChunk([&chunks, next = std::size_t{0}](Recording& chunk) mutable {
      if (next == chunks.size()) return false;
      chunk.time_s = chunks[next].time_s;
      for (std::size_t k = 0; k < chunk.sensors.size(); ++k) chunk.sensors[k].samples = chunks[next].sensors[k].samples;
      ++next;
      return true;
    });
  };
  std::size_t rows = 0;
  g_allocations = 0;
  g_counting = true;
  estimate_feet_stream(header, open, &s.measured_body, FeetOptions{}, [&](const Trajectory& t) { rows += t.size(); });
  g_counting = false;
  EXPECT_EQ(rows, rec.size());
  return g_allocations.load();
}

TEST(FeetStreamAllocation, AllocatesPerChunkAndBlockNotPerSample) {
  const std::size_t two = feet_stream_allocations(120.0), four = feet_stream_allocations(240.0);
  std::printf("feet stream: %zu allocations for 2 minutes, %zu for 4\n", two, four);
  EXPECT_GT(two, 0u);
  EXPECT_LT(four - std::min(four, two), 24000u / 100);  // the second two minutes: 24,000 samples
}

}  // namespace
}  // namespace mmocap::pipeline
