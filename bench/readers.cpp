// Throughput of the recording CSV reader and writer on a seven-sensor, nine-axis recording (bytes per second), of
// the HDF5 recording's reader on the same recording, and of the trajectory writer on an estimate's columns.
// Goals: CSV reading at least 200 MB/s per core (issue 2); issue 17: CSV 500 MB/s, HDF5 1 GB/s, trajectory
// written at 300 MB/s.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "mmocap/io/recording_csv.hpp"
#include "mmocap/io/recording_hdf5.hpp"
#include "mmocap/io/trajectory_csv.hpp"

namespace {

mmocap::Recording make_recording(std::size_t rows) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  mmocap::Recording rec;
  for (std::size_t i = 0; i < rows; ++i) rec.time_s.push_back(0.01 * static_cast<double>(i));
  for (mmocap::Segment seg : mmocap::kSegments) {
    mmocap::SensorSeries s{std::string(mmocap::name(seg)), true, {}};
    for (std::size_t i = 0; i < rows; ++i) {
      mmocap::ImuSample x;
      x.acc_S = {noise(rng), noise(rng), 9.81 + noise(rng)};
      x.gyr_S = {0.1 * noise(rng), 0.1 * noise(rng), 0.1 * noise(rng)};
      x.mag_S = {0.3 + 0.01 * noise(rng), 0.05, -0.9};
      s.samples.push_back(x);
    }
    rec.sensors.push_back(std::move(s));
  }
  return rec;
}

std::string temp_path(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("mmocap-bench-") + std::to_string(::getpid()) + name))
      .string();
}

void BM_ReadRecordingCsv(benchmark::State& state) {
  const std::string path = temp_path("-read.csv");
  mmocap::write_recording_csv(make_recording(static_cast<std::size_t>(state.range(0))), path, {.overwrite = true});
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  for (auto _ : state) {
    mmocap::Recording rec = mmocap::read_recording_csv(path);
    benchmark::DoNotOptimize(rec.time_s.data());
  }
  state.SetBytesProcessed(bytes * static_cast<std::int64_t>(state.iterations()));
  state.counters["rows_per_s"] =
      benchmark::Counter(static_cast<double>(state.range(0)), benchmark::Counter::kIsIterationInvariantRate);
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReadRecordingCsv)->Arg(20000)->Unit(benchmark::kMillisecond);

void BM_ReadRecordingHdf5(benchmark::State& state) {
  const std::string path = temp_path("-read.h5");
  mmocap::write_recording_hdf5(make_recording(static_cast<std::size_t>(state.range(0))), path, {.overwrite = true});
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  for (auto _ : state) {
    mmocap::Recording rec = mmocap::read_recording_hdf5(path);
    benchmark::DoNotOptimize(rec.time_s.data());
  }
  state.SetBytesProcessed(bytes * static_cast<std::int64_t>(state.iterations()));
  state.counters["rows_per_s"] =
      benchmark::Counter(static_cast<double>(state.range(0)), benchmark::Counter::kIsIterationInvariantRate);
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReadRecordingHdf5)->Arg(20000)->Unit(benchmark::kMillisecond);

// The columns `mmocap estimate` writes: time, the root, phase, support, sensors_missing.
void BM_WriteTrajectoryCsv(benchmark::State& state) {
  const std::string path = temp_path("-write.traj.csv");
  const auto rows = static_cast<std::size_t>(state.range(0));
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  mmocap::Trajectory traj;
  for (std::size_t i = 0; i < rows; ++i) {
    traj.time_s.push_back(0.01 * static_cast<double>(i));
    traj.p_W_root.emplace_back(0.013 * static_cast<double>(i), noise(rng), 0.01 * noise(rng));
    traj.phase.push_back(i % 300 < 100 ? mmocap::Phase::stand : mmocap::Phase::walk);
    traj.support.push_back(i % 100 < 50 ? mmocap::Support::left : mmocap::Support::right);
    traj.sensors_missing.push_back(0);
  }
  for (auto _ : state) mmocap::write_trajectory_csv(traj, path, {.overwrite = true});
  state.SetBytesProcessed(static_cast<std::int64_t>(std::filesystem::file_size(path)) *
                          static_cast<std::int64_t>(state.iterations()));
  std::filesystem::remove(path);
}
BENCHMARK(BM_WriteTrajectoryCsv)->Arg(20000)->Unit(benchmark::kMillisecond);

void BM_WriteRecordingCsv(benchmark::State& state) {
  const std::string path = temp_path("-write.csv");
  const mmocap::Recording rec = make_recording(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) mmocap::write_recording_csv(rec, path, {.overwrite = true});
  state.SetBytesProcessed(static_cast<std::int64_t>(std::filesystem::file_size(path)) *
                          static_cast<std::int64_t>(state.iterations()));
  std::filesystem::remove(path);
}
BENCHMARK(BM_WriteRecordingCsv)->Arg(20000)->Unit(benchmark::kMillisecond);

}  // namespace
