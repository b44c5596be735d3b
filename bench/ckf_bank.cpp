// Issue 17's bank of filters (the seven CKFs of a suit updated together, structure of arrays, SIMD across the
// sensors), measured on one stage before it is built: CkfFilter::propagate (orientation/ckf.cpp) for 7 filters,
// the quaternion step q <- renormalised(q Exp((omega - b) h)), its rotation matrix R_NS, and the covariance
// P <- F P F' + Q with F = [I, G; 0, I], G = -R_NS h, written out by blocks.
//   BM_PropagateEach:     the filter's code (rotation::exp_map, Eigen's quaternion product, rotation::renormalized,
//                         toRotationMatrix, the blocks of P), one filter after the other, as StreamingEstimator runs;
//   BM_PropagateBankSse2: the same arithmetic on the state stored as arrays over the filters, SSE2 lanes across two;
//   BM_PropagateBankAvx:  the same with AVX lanes across four (8 lanes, one spare), chosen at run time
//                         (__builtin_cpu_supports; AVX without FMA, so every rounding is the same).
// Each product and sum is formed in the order the filter's code forms it (Eigen's 3x3 lazy products: rows 0-1 as
// SSE2 packets, (t0 + t1) + t2, row 2 in scalars, t0 + (t1 + t2); the quaternion product as Eigen's SSE2 kernel,
// Eigen/src/Geometry/arch/Geometry_SIMD.h; a 4-vector's squared norm (x^2 + z^2) + (y^2 + w^2)); a lane whose step
// leaves exp_map's or renormalized's series takes the scalar code. So every filter's q and P are the Eigen path's to
// the bit: each bank benchmark replays the Eigen path over the same steps after its loop and fails (SkipWithError)
// if one entry differs. Figures: docs/PERFORMANCE.md ("Session 13"). Inputs: random rates, 100 Hz steps.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mmocap/core/rotation_math.hpp"

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
constexpr int kFilters = 7;
constexpr int kLanes = 8;     // the filters padded to a whole number of AVX lanes
constexpr int kSteps = 1024;  // input steps, cycled
constexpr double kH = 0.01;   // s
// CkfParams' defaults: gyr_noise, gyr_scale_noise, bias_noise.
constexpr double kGyrNoise = 0.005, kGyrScaleNoise = 0.006, kBiasNoise = 2e-5;

struct Filter {
  Eigen::Quaterniond q;
  Eigen::Vector3d b;
  Mat6 P;
};

// As CkfFilter::propagate for a step within max_step.
void propagate_each(Filter& f, const Eigen::Vector3d& gyr_S) {
  const Eigen::Vector3d omega_S = gyr_S - f.b;
  const double h = kH, step = kH;
  f.q = mmocap::rotation::renormalized(f.q * mmocap::rotation::exp_map(omega_S * step));
  const Eigen::Matrix3d R_NS = f.q.toRotationMatrix();
  const Eigen::Matrix3d G = R_NS * -step;
  auto A = f.P.topLeftCorner<3, 3>();
  auto B = f.P.topRightCorner<3, 3>();
  auto C = f.P.bottomRightCorner<3, 3>();
  const Eigen::Matrix3d GC = G * C;
  const Eigen::Matrix3d W = G * (B + 0.5 * GC).transpose();
  A += W + W.transpose();
  const double rate_noise = kGyrNoise * kGyrNoise + kGyrScaleNoise * kGyrScaleNoise * omega_S.squaredNorm();
  A.diagonal().array() += rate_noise * h;
  B += GC;
  f.P.bottomLeftCorner<3, 3>() = B.transpose();
  C.diagonal().array() += kBiasNoise * kBiasNoise * h;
}

struct Inputs {
  std::vector<std::array<Eigen::Vector3d, kFilters>> gyr;  // rad/s
  std::array<Filter, kFilters> start;
};

const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs x;
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    x.gyr.resize(kSteps);
    for (int t = 0; t < kSteps; ++t) {
      for (int f = 0; f < kFilters; ++f) x.gyr[t][f] = 3.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    }
    for (int f = 0; f < kFilters; ++f) {
      x.start[f].q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
      x.start[f].b = 0.01 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      const Mat6 M = Mat6::NullaryExpr([&] { return u(rng); });
      x.start[f].P = 1e-4 * M * M.transpose();
    }
    return x;
  }();
  return in;
}

// The bank's storage: each entry of every filter side by side (q as Eigen's coefficients x, y, z, w; P column-major).
struct alignas(64) Bank {
  double q[4][kLanes];
  double b[3][kLanes];
  double P[36][kLanes];
};
struct alignas(64) BankInput {
  double gyr[3][kLanes];
};

int filter_of(int lane) { return lane < kFilters ? lane : 0; }  // the spare lane repeats filter 0

std::vector<BankInput> bank_inputs() {
  std::vector<BankInput> out(kSteps);
  for (int t = 0; t < kSteps; ++t) {
    for (int l = 0; l < kLanes; ++l) {
      for (int k = 0; k < 3; ++k) out[t].gyr[k][l] = inputs().gyr[t][filter_of(l)](k);
    }
  }
  return out;
}

Bank bank_start() {
  Bank b{};
  for (int l = 0; l < kLanes; ++l) {
    const Filter& f = inputs().start[filter_of(l)];
    for (int k = 0; k < 4; ++k) b.q[k][l] = f.q.coeffs()(k);
    for (int k = 0; k < 3; ++k) b.b[k][l] = f.b(k);
    for (int k = 0; k < 36; ++k) b.P[k][l] = f.P(k);
  }
  return b;
}

// may_alias: the bank's doubles are read and written in place through these.
typedef double V2 __attribute__((vector_size(16), may_alias));
typedef double V4 __attribute__((vector_size(32), may_alias));

// One step of the lanes [l0, l0 + width of V) of the bank; V is a GCC vector of doubles. In place (no lambda
// returns a V: a function returning an AVX vector needs the AVX target itself).
template <class V>
__attribute__((always_inline)) inline void propagate_lanes(Bank& b, const BankInput& in, int l0) {
  constexpr int w = sizeof(V) / sizeof(double);
  static_assert(kLanes % w == 0);
  const auto at = [&](int i, int j) -> V& { return *reinterpret_cast<V*>(b.P[i + 6 * j] + l0); };
  const auto lane = [&](double (&x)[kLanes]) -> V& { return *reinterpret_cast<V*>(x + l0); };
  const auto lane_in = [&](const double (&x)[kLanes]) -> const V& { return *reinterpret_cast<const V*>(x + l0); };
  V& qx = lane(b.q[0]);
  V& qy = lane(b.q[1]);
  V& qz = lane(b.q[2]);
  V& qw = lane(b.q[3]);
  const V ox = lane_in(in.gyr[0]) - lane(b.b[0]);
  const V oy = lane_in(in.gyr[1]) - lane(b.b[1]);
  const V oz = lane_in(in.gyr[2]) - lane(b.b[2]);
  // exp_map(omega h): the series below 0.1 rad, as rotation::exp_map.
  const V tx = ox * kH, ty = oy * kH, tz = oz * kH;
  const V a = (tx * tx + ty * ty) + tz * tz;
  V ew = 1.0 - a * 0.125 * (1.0 - a * (1.0 / 48) * (1.0 - a * (1.0 / 120) * (1.0 - a * (1.0 / 224))));
  const V es =
      0.5 * (1.0 - a * (1.0 / 24) * (1.0 - a * (1.0 / 80) * (1.0 - a * (1.0 / 168) * (1.0 - a * (1.0 / 288)))));
  V ex = es * tx, ey = es * ty, ez = es * tz;
  for (int k = 0; k < w; ++k) {
    if (a[k] < 1e-2) continue;
    const Eigen::Quaterniond e = mmocap::rotation::exp_map(Eigen::Vector3d(tx[k], ty[k], tz[k]));
    ew[k] = e.w(), ex[k] = e.x(), ey[k] = e.y(), ez[k] = e.z();
  }
  // q * e as Eigen's SSE2 quaternion product.
  V rx = (qw * ex + qy * ez) - (qz * ey - qx * ew);
  V ry = (qw * ey + qy * ew) + (qz * ex - qx * ez);
  V rz = (qw * ez - qy * ex) + (qz * ew + qx * ey);
  V rw = (qw * ew - qy * ey) - (qz * ez + qx * ex);
  // rotation::renormalized: one Newton step near unit length.
  const V n2 = (rx * rx + rz * rz) + (ry * ry + rw * rw);
  const V f = 0.5 * (3.0 - n2);
  qx = rx * f, qy = ry * f, qz = rz * f, qw = rw * f;
  for (int k = 0; k < w; ++k) {
    if (std::abs(n2[k] - 1.0) < 1e-8) continue;
    const Eigen::Quaterniond n = Eigen::Quaterniond(rw[k], rx[k], ry[k], rz[k]).normalized();
    qx[k] = n.x(), qy[k] = n.y(), qz[k] = n.z(), qw[k] = n.w();
  }
  // Eigen's toRotationMatrix.
  const V t2x = 2.0 * qx, t2y = 2.0 * qy, t2z = 2.0 * qz;
  const V twx = t2x * qw, twy = t2y * qw, twz = t2z * qw;
  const V txx = t2x * qx, txy = t2y * qx, txz = t2z * qx;
  const V tyy = t2y * qy, tyz = t2z * qy, tzz = t2z * qz;
  const V R[9] = {1.0 - (tyy + tzz), txy + twz, txz - twy,   // column 0
                  txy - twz, 1.0 - (txx + tzz), tyz + twx,   // column 1
                  txz + twy, tyz - twx, 1.0 - (txx + tyy)};  // column 2
  V G[9];
  for (int k = 0; k < 9; ++k) G[k] = R[k] * -kH;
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
#undef MMOCAP_DOT3
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) at(i, j) += W[i + 3 * j] + W[j + 3 * i];
  }
  const V rate_noise = kGyrNoise * kGyrNoise + kGyrScaleNoise * kGyrScaleNoise * ((ox * ox + oy * oy) + oz * oz);
  const V q = rate_noise * kH;
  for (int i = 0; i < 3; ++i) at(i, i) += q;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      at(i, 3 + j) += GC[i + 3 * j];
      at(3 + j, i) = at(i, 3 + j);
    }
  }
  for (int i = 3; i < 6; ++i) at(i, i) += kBiasNoise * kBiasNoise * kH;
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
  std::array<Filter, kFilters> fs = in.start;
  for (std::size_t s = 0; s < n; ++s) {
    for (int f = 0; f < kFilters; ++f) propagate_each(fs[f], in.gyr[s % kSteps][f]);
  }
  for (int f = 0; f < kFilters; ++f) {
    for (int k = 0; k < 4; ++k) {
      if (std::memcmp(&b.q[k][f], &fs[f].q.coeffs()(k), sizeof(double)) != 0) return false;
    }
    for (int k = 0; k < 36; ++k) {
      if (std::memcmp(&b.P[k][f], &fs[f].P(k), sizeof(double)) != 0) return false;
    }
  }
  return true;
}

void BM_PropagateEach(benchmark::State& state) {
  const Inputs& in = inputs();
  std::array<Filter, kFilters> fs = in.start;
  std::size_t t = 0;
  for (auto _ : state) {
    for (int f = 0; f < kFilters; ++f) propagate_each(fs[f], in.gyr[t][f]);
    benchmark::DoNotOptimize(fs);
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
  if (!bank_equals_each(b, state.iterations())) state.SkipWithError("the bank's q or P differs from the Eigen path's");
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
