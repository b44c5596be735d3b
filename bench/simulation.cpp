// The simulator must generate a one-hour, 100 Hz compound recording faster than its CSV is written (issue 3),
// since the displacement stage and `mmocap reproduce` run many seeded trials in-process.
//   mmocap_bench_simulation --benchmark_filter=OneHour
// compares BM_SimulateCompound/3600 with BM_WriteRecordingCsv/3600 (both for the same recording), and
// OneHour/BM_GenerateThenWrite does both in one run, side by side: wall and process CPU time (all threads) of
// each and their ratios (generation / writing; below 1 means generating is faster).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>

#include "mmocap/io/recording_csv.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/simulation/simulate.hpp"

namespace {

mmocap::sim::SimulationConfig compound_config(double duration_s) {
  mmocap::sim::SimulationConfig c;
  c.scenario = mmocap::sim::Scenario::compound;
  c.seed = 1;
  c.rate_hz = 100.0;
  c.options.duration_s = duration_s;
  c.noise = mmocap::sim::NoisePreset::mems;
  return c;
}

void BM_SimulateCompound(benchmark::State& state) {
  const auto c = compound_config(static_cast<double>(state.range(0)));
  std::size_t samples = 0;
  for (auto _ : state) {
    const mmocap::sim::Simulation sim = mmocap::sim::simulate(c);
    samples = sim.recording.size();
    benchmark::DoNotOptimize(sim.recording.sensors.data());
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["samples/s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_WriteRecordingCsv(benchmark::State& state) {
  const mmocap::sim::Simulation sim = mmocap::sim::simulate(compound_config(static_cast<double>(state.range(0))));
  const std::string path =
      (std::filesystem::temp_directory_path() / ("mmocap_bench_sim_" + std::to_string(state.range(0)) + ".csv"))
          .string();
  for (auto _ : state) {
    mmocap::write_recording_csv(sim.recording, path, mmocap::WriteOptions{true});
  }
  std::filesystem::remove(path);
  state.counters["samples"] = static_cast<double>(sim.recording.size());
}

void BM_GenerateThenWrite(benchmark::State& state) {
  const auto c = compound_config(static_cast<double>(state.range(0)));
  const std::string path =
      (std::filesystem::temp_directory_path() / ("mmocap_bench_sim_gw_" + std::to_string(state.range(0)) + ".csv"))
          .string();
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  auto cpu = [] { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; };  // process: every thread
  double gen_wall = 0.0, gen_cpu = 0.0, write_wall = 0.0, write_cpu = 0.0;
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    const double c0 = cpu();
    const mmocap::sim::Simulation sim = mmocap::sim::simulate(c);
    const Clock::time_point t1 = Clock::now();
    const double c1 = cpu();
    mmocap::write_recording_csv(sim.recording, path, mmocap::WriteOptions{true});
    gen_wall += seconds(t1 - t0);
    gen_cpu += c1 - c0;
    write_wall += seconds(Clock::now() - t1);
    write_cpu += cpu() - c1;
  }
  std::filesystem::remove(path);
  const auto n = static_cast<double>(state.iterations());
  state.counters["gen_wall_s"] = gen_wall / n;
  state.counters["write_wall_s"] = write_wall / n;
  state.counters["gen_cpu_s"] = gen_cpu / n;
  state.counters["write_cpu_s"] = write_cpu / n;
  state.counters["wall_ratio"] = gen_wall / write_wall;
  state.counters["cpu_ratio"] = gen_cpu / write_cpu;
}

void BM_MotionPlanCompound(benchmark::State& state) {
  // Planning alone (no sampling): the scenario builder with its leg-reach repair.
  mmocap::sim::ScenarioOptions o;
  o.duration_s = static_cast<double>(state.range(0));
  const mmocap::Body body = mmocap::sim::default_true_body();
  for (auto _ : state) {
    auto plan = mmocap::sim::build_scenario(mmocap::sim::Scenario::compound, o, body, 1);
    benchmark::DoNotOptimize(plan.duration_s);
  }
}

}  // namespace

BENCHMARK(BM_SimulateCompound)->Name("OneHour/BM_SimulateCompound")->Arg(3600)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_WriteRecordingCsv)->Name("OneHour/BM_WriteRecordingCsv")->Arg(3600)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_GenerateThenWrite)->Name("OneHour/BM_GenerateThenWrite")->Arg(3600)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_SimulateCompound)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteRecordingCsv)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MotionPlanCompound)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MotionPlanCompound)->Arg(600)->Arg(3600)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateCompound)->Arg(600)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteRecordingCsv)->Arg(600)->Iterations(1)->Unit(benchmark::kMillisecond);
