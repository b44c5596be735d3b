// Issue 17's bank of filters (the seven CKFs of a suit updated together, structure of arrays, SIMD across the
// sensors), measured on one stage before it is built: the covariance propagation of CkfFilter::propagate
// (orientation/ckf.cpp; P <- F P F' + Q with F = [I, G; 0, I], G = -R_NS h, written out by blocks), for 7 filters.
//   BM_PropagateEach:     the filter's Eigen code, one filter after the other (what StreamingEstimator does now);
//   BM_PropagateBankSse2: the same arithmetic on P stored as arrays over the filters, SSE2 lanes across two;
//   BM_PropagateBankAvx:  the same with AVX lanes across four (8 lanes, one spare), chosen at run time
//                         (__builtin_cpu_supports; AVX without FMA, so every rounding is the same).
// Each sum is formed in the order Eigen's 3x3 lazy products form it (rows 0-1 as SSE2 packets, (t0 + t1) + t2;
// row 2 in scalars, t0 + (t1 + t2)), so every filter's P is the Eigen path's to the bit: each bank benchmark
// replays the Eigen path over the same steps after its loop and fails (SkipWithError) if one entry differs.
// Figures: docs/PERFORMANCE.md ("Session 13"). Inputs: random rotations and rate noises, 100 Hz steps.

#include <benchmark/benchmark.h>

#include <array>
#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
constexpr int kFilters = 7;
constexpr int kLanes = 8;     // the filters padded to a whole number of AVX lanes
constexpr int kSteps = 1024;  // input steps, cycled
constexpr double kH = 0.01;   // s
constexpr double kBiasQ = 4e-10;

// As CkfFilter::propagate: the covariance part, given R_NS after the step.
void propagate_each(Mat6& P, const Eigen::Matrix3d& R_NS, double step, double h, double rate_noise) {
  const Eigen::Matrix3d G = R_NS * -step;
  auto A = P.topLeftCorner<3, 3>();
  auto B = P.topRightCorner<3, 3>();
  auto C = P.bottomRightCorner<3, 3>();
  const Eigen::Matrix3d GC = G * C;
  const Eigen::Matrix3d W = G * (B + 0.5 * GC).transpose();
  A += W + W.transpose();
  A.diagonal().array() += rate_noise * h;
  B += GC;
  P.bottomLeftCorner<3, 3>() = B.transpose();
  C.diagonal().array() += kBiasQ * h;
}

struct Inputs {
  std::vector<std::array<Eigen::Matrix3d, kFilters>> R;
  std::vector<std::array<double, kFilters>> rate_noise;
  std::array<Mat6, kFilters> P0;
};

const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs x;
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    x.R.resize(kSteps);
    x.rate_noise.resize(kSteps);
    for (int t = 0; t < kSteps; ++t) {
      for (int f = 0; f < kFilters; ++f) {
        x.R[t][f] = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
        x.rate_noise[t][f] = 2.5e-5 * (1.0 + 0.5 * u(rng));
      }
    }
    for (int f = 0; f < kFilters; ++f) {
      const Mat6 M = Mat6::NullaryExpr([&] { return u(rng); });
      x.P0[f] = 1e-4 * M * M.transpose();
    }
    return x;
  }();
  return in;
}

// The bank's storage: entry k (column-major) of every filter side by side, and the inputs the same way.
struct alignas(64) Bank {
  double P[36][kLanes];
};
struct alignas(64) BankInput {
  double R[9][kLanes];
  double rate_noise[kLanes];
};

std::vector<BankInput> bank_inputs() {
  const Inputs& in = inputs();
  std::vector<BankInput> out(kSteps);
  for (int t = 0; t < kSteps; ++t) {
    for (int l = 0; l < kLanes; ++l) {
      const int f = l < kFilters ? l : 0;  // the spare lane repeats filter 0
      for (int k = 0; k < 9; ++k) out[t].R[k][l] = in.R[t][f](k);
      out[t].rate_noise[l] = in.rate_noise[t][f];
    }
  }
  return out;
}

Bank bank_start() {
  Bank b{};
  for (int l = 0; l < kLanes; ++l) {
    for (int k = 0; k < 36; ++k) b.P[k][l] = inputs().P0[l < kFilters ? l : 0](k);
  }
  return b;
}

// may_alias: the bank's doubles are read and written in place through these.
typedef double V2 __attribute__((vector_size(16), may_alias));
typedef double V4 __attribute__((vector_size(32), may_alias));

// One step of the lanes [l0, l0 + width of V) of the bank; V is a GCC vector of doubles.
template <class V>
__attribute__((always_inline)) inline void propagate_lanes(Bank& b, const BankInput& in, int l0) {
  constexpr int w = sizeof(V) / sizeof(double);
  // In place (no lambda returns a V: a function returning an AVX vector needs the AVX target itself).
  static_assert(kLanes % w == 0);
  const auto at = [&](int i, int j) -> V& { return *reinterpret_cast<V*>(b.P[i + 6 * j] + l0); };
  const auto R = [&](int k) -> const V& { return *reinterpret_cast<const V*>(in.R[k] + l0); };
  V G[9];
  for (int k = 0; k < 9; ++k) G[k] = R(k) * -kH;
  // As Eigen's 3x3 lazy products sum: rows 0-1 in SSE2 packets, row 2 in scalars.
#define MMOCAP_DOT3(row, a0, b0, a1, b1, a2, b2) \
  ((row) < 2 ? ((a0) * (b0) + (a1) * (b1)) + (a2) * (b2) : (a0) * (b0) + ((a1) * (b1) + (a2) * (b2)))
  V GC[9];
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      GC[i + 3 * j] = MMOCAP_DOT3(i, G[i], at(3, 3 + j), G[i + 3], at(4, 3 + j), G[i + 6], at(5, 3 + j));
    }
  }
  V X[9];  // B + GC / 2
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) X[i + 3 * j] = at(i, 3 + j) + 0.5 * GC[i + 3 * j];
  }
  V W[9];  // G X'
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) W[i + 3 * j] = MMOCAP_DOT3(i, G[i], X[j], G[i + 3], X[j + 3], G[i + 6], X[j + 6]);
  }
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) at(i, j) += W[i + 3 * j] + W[j + 3 * i];
  }
  const V q = *reinterpret_cast<const V*>(in.rate_noise + l0) * kH;
  for (int i = 0; i < 3; ++i) at(i, i) += q;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      at(i, 3 + j) += GC[i + 3 * j];
      at(3 + j, i) = at(i, 3 + j);
    }
  }
  for (int i = 3; i < 6; ++i) at(i, i) += kBiasQ * kH;
#undef MMOCAP_DOT3
}

__attribute__((noinline)) void propagate_bank_sse2(Bank& b, const BankInput& in) {
  for (int l0 = 0; l0 < kLanes; l0 += 2) propagate_lanes<V2>(b, in, l0);
}
__attribute__((noinline, target("avx"))) void propagate_bank_avx(Bank& b, const BankInput& in) {
  for (int l0 = 0; l0 < kLanes; l0 += 4) propagate_lanes<V4>(b, in, l0);
}

// The Eigen path over the first n steps from the start: the reference the bank must equal to the bit.
bool bank_equals_each(const Bank& b, std::size_t n) {
  const Inputs& in = inputs();
  std::array<Mat6, kFilters> P = in.P0;
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t t = s % kSteps;
    for (int f = 0; f < kFilters; ++f) propagate_each(P[f], in.R[t][f], kH, kH, in.rate_noise[t][f]);
  }
  for (int f = 0; f < kFilters; ++f) {
    for (int k = 0; k < 36; ++k) {
      if (std::memcmp(&b.P[k][f], &P[f](k), sizeof(double)) != 0) return false;
    }
  }
  return true;
}

void BM_PropagateEach(benchmark::State& state) {
  const Inputs& in = inputs();
  std::array<Mat6, kFilters> P = in.P0;
  std::size_t t = 0;
  for (auto _ : state) {
    for (int f = 0; f < kFilters; ++f) propagate_each(P[f], in.R[t][f], kH, kH, in.rate_noise[t][f]);
    benchmark::DoNotOptimize(P);
    t = (t + 1) % kSteps;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kFilters);  // per filter step
}

template <void (*Step)(Bank&, const BankInput&)>
void run_bank(benchmark::State& state) {
  const std::vector<BankInput> in = bank_inputs();
  Bank b = bank_start();
  std::size_t t = 0;
  for (auto _ : state) {
    Step(b, in[t]);
    benchmark::DoNotOptimize(b);
    t = (t + 1) % kSteps;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kFilters);
  if (!bank_equals_each(b, state.iterations())) state.SkipWithError("the bank's P differs from the Eigen path's");
}

void BM_PropagateBankSse2(benchmark::State& state) { run_bank<propagate_bank_sse2>(state); }
void BM_PropagateBankAvx(benchmark::State& state) {
  if (!__builtin_cpu_supports("avx")) {
    state.SkipWithError("no AVX on this CPU");
    return;
  }
  run_bank<propagate_bank_avx>(state);
}

BENCHMARK(BM_PropagateEach);
BENCHMARK(BM_PropagateBankSse2);
BENCHMARK(BM_PropagateBankAvx);

}  // namespace
