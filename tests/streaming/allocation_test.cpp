// StreamingEstimator::update allocates nothing (docs/STYLE.md: per-sample work without heap allocation): this
// program replaces the global operator new with one that counts while a flag is up.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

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

}  // namespace
}  // namespace mmocap::pipeline
