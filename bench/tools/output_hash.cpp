// Not a benchmark: a fingerprint of the estimator's outputs, to show that a change meant to be faster leaves them
// identical to the bit (docs/PERFORMANCE.md). Prints FNV-1a hashes of the bytes of
//   - CkfFilter's q_NS, P, b_S and its rest and disturbance flags after every sample of every BROAD trial, forward
//     and then reversed (start_reversed), in four configurations: default, 6-axis, body-worn, and with dropped
//     gyroscope samples, NaN fields and accelerometers and 0.5 s gaps;
//   - StreamingEstimator's roots (pattern, INT, zupt), phase, support, anchor and q_WB at every frame of two
//     simulated 30 s walks (line, circle; mems noise), one sensor dropped every 503rd frame.
// Usage: mmocap_output_hash [ckf|stream] (default both); run it from two builds and compare the lines.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "mmocap/io/broad_hdf5.hpp"
#include "mmocap/orientation/ckf.hpp"
#include "mmocap/pipeline/estimate.hpp"
#include "mmocap/pipeline/streaming_estimator.hpp"
#include "mmocap/simulation/simulate.hpp"

namespace {

using namespace mmocap;

struct Fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 1099511628211ull;
    }
  }
  void value(double x) { bytes(&x, sizeof x); }
  void value(int x) { bytes(&x, sizeof x); }
  void quaternion(const Eigen::Quaterniond& q) { bytes(q.coeffs().data(), 4 * sizeof(double)); }
};

void add_filter(Fnv1a& h, const CkfFilter& f) {
  const CkfState& st = f.state();
  h.quaternion(st.q_NS);
  h.bytes(st.P.data(), 36 * sizeof(double));
  h.bytes(st.b_S.data(), 3 * sizeof(double));
  h.value(static_cast<int>(st.rest) + 2 * static_cast<int>(st.mag_disturbed));
}

std::uint64_t hash_ckf(int config) {
  std::vector<std::string> files;
  const std::string folder = std::string(MMOCAP_SHARED_DATA) + "/broad";
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    if (e.path().extension() == ".hdf5") files.push_back(e.path().string());
  }
  // Two builds without the data would otherwise print the same (empty) hash and seem to agree.
  if (files.empty()) throw std::runtime_error(folder + ": no BROAD trials (*.hdf5) to hash");
  std::sort(files.begin(), files.end());
  Fnv1a h;
  for (const std::string& file : files) {
    BroadTrial t = read_broad_hdf5(file);
    if (config == 3) {  // dropped gyroscope samples, NaN fields and accelerometers
      for (std::size_t i = 0; i < t.samples.size(); ++i) {
        if (i % 997 < 3) t.samples[i].gyr_S.x() = kNaN;
        if (i % 1499 < 5) t.samples[i].mag_S.y() = kNaN;
        if (i % 3001 < 2) t.samples[i].acc_S.z() = kNaN;
      }
    }
    const CkfParams p = config == 2 ? body_worn_ckf_params() : CkfParams{};
    const bool use_mag = config != 1;
    CkfFilter f(p, EarthFrame::nwu, use_mag);
    const double dt = 1.0 / t.rate_hz;
    for (std::size_t i = 0; i < t.samples.size(); ++i) {
      double step = i == 0 ? 0.0 : dt;
      if (config == 3 && i % 20011 == 5000) step = 0.5;  // a gap longer than max_step
      f.update(t.samples[i], step);
      add_filter(h, f);
    }
    CkfFilter r(p, EarthFrame::nwu, use_mag);
    r.start_reversed(f);
    for (std::size_t i = t.samples.size(); i-- > 0;) {
      ImuSample s = t.samples[i];
      s.gyr_S = -s.gyr_S;
      r.update(s, dt);
      add_filter(h, r);
    }
  }
  return h.h;
}

std::uint64_t hash_stream(sim::Scenario scenario) {
  sim::SimulationConfig cfg;
  cfg.scenario = scenario;
  cfg.noise = sim::NoisePreset::mems;
  cfg.sampling = sim::Sampling::mean;  // pinned: a change of the simulator's default is no change of the estimator
  cfg.options.duration_s = 30.0;
  const sim::Simulation s = sim::simulate(cfg);
  const auto series = require_body_sensors(s.recording);
  const pipeline::EstimateOptions o;
  pipeline::StreamingEstimator est(s.measured_body, pipeline::require_mountings(s.measured_body, "body"), o.params,
                                   o.orientation.ckf, o.orientation.use_mag);
  std::array<const ImuSample*, kSegmentCount> imu{};
  Fnv1a h;
  for (std::size_t i = 0; i < s.recording.size(); ++i) {
    for (std::size_t k = 0; k < kSegmentCount; ++k) {
      imu[k] = (i % 503 == 7 && k == 3) ? nullptr : &series[k]->samples[i];  // one sensor dropped now and then
    }
    const pipeline::FrameOutput* f = est.update(s.recording.time_s[i], imu);
    if (!f) continue;
    for (const Eigen::Vector3d* v : {&f->p_W_root, &f->p_W_root_int, &f->p_W_root_zupt}) {
      h.bytes(v->data(), 3 * sizeof(double));
    }
    h.value(static_cast<int>(f->phase));
    h.value(static_cast<int>(f->support));
    h.value(static_cast<int>(f->anchor));
    for (const Eigen::Quaterniond& q : est.q_WB()) h.quaternion(q);
  }
  return h.h;
}

}  // namespace

int main(int argc, char** argv) try {
  const std::string what = argc > 1 ? argv[1] : "";
  if (what != "stream") {
    for (int config = 0; config < 4; ++config) {
      std::printf("ckf config %d: %016llx\n", config, static_cast<unsigned long long>(hash_ckf(config)));
    }
  }
  if (what != "ckf") {
    std::printf("stream walk_line: %016llx\n", static_cast<unsigned long long>(hash_stream(sim::Scenario::walk_line)));
    std::printf("stream walk_circle: %016llx\n",
                static_cast<unsigned long long>(hash_stream(sim::Scenario::walk_circle)));
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "mmocap_output_hash: %s\n", e.what());
  return 1;
}
