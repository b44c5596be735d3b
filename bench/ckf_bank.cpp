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
// if one entry differs. BM_Inclination*: CkfFilter::update_inclination the same three ways, a stage with branches
// per filter (below). Figures: docs/PERFORMANCE.md ("Session 13"). Inputs: random rates, 100 Hz steps.

#include <benchmark/benchmark.h>
#include <immintrin.h>

#include <algorithm>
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

// --- The inclination (CkfFilter::update_inclination): a stage with branches per filter. ---
// The filter's code with its state (the low-passed specific force, the lag's top rows) and this sample's
// correction; P, R_NS and the specific force are inputs here (P held, as if no other stage changed it). The tilt's
// series or atan2 and the skip of a vanishing force are taken per lane by the scalar code; the gate by a select.
constexpr double kAccNoise = 0.002;  // CkfParams' 0.02 divided by 10, so that the gate is taken now and then
constexpr double kAccDevScale = 0.5, kAccGate = 3.0, kGravity = 9.80665;
const double kAccGain = 1.0 - std::exp(-kH / 3.0);  // rotation::lowpass_gain(tau_acc, h)

struct Incl {
  Eigen::Vector3d f_lp_N;
  Eigen::Matrix<double, 2, 3> D2;  // lag_D's top rows
  Eigen::Matrix<double, 6, 1> dx;
  Eigen::Matrix<double, 6, 2> K, PHt;
};
struct InclInput {
  Mat6 P;
  Eigen::Matrix3d R_NS;
  Eigen::Vector3d acc_S;
};

void inclination_each(Incl& st, const InclInput& in) {
  const Mat6& P = in.P;
  const Eigen::Vector3d f_N = in.R_NS * in.acc_S;
  if (st.f_lp_N.squaredNorm() == 0.0) st.f_lp_N = f_N;
  const double k = kAccGain, h = kH;
  st.f_lp_N += k * (f_N - st.f_lp_N);
  st.D2 = (1.0 - k) * (st.D2 + in.R_NS.topRows<2>() * h);
  const Eigen::Vector3d& f = st.f_lp_N;
  const double n2 = f.squaredNorm();
  const double s2 = f.x() * f.x() + f.y() * f.y();
  if (!(n2 > 1e-12) || !(s2 > 1e-24 * n2)) return;
  const Eigen::Vector2d axis(f.y(), -f.x());
  const double t2 = s2 / (f.z() * f.z());
  Eigen::Vector2d y;
  if (f.z() > 0 && t2 < 0.01) {
    y = (1.0 - t2 * (1.0 / 3.0 - t2 * (1.0 / 5.0 - t2 * (1.0 / 7.0)))) / f.z() * axis;
  } else {
    const double sq = std::sqrt(s2);
    y = std::atan2(sq, f.z()) / sq * axis;
  }
  const double n = std::sqrt(n2);
  const auto D2 = st.D2;
  y -= st.dx.head<2>() + D2 * st.dx.tail<3>();
  const Eigen::Matrix<double, 6, 2> PHt = P.leftCols<2>() + P.rightCols<3>() * D2.transpose();
  const double dev = (n - kGravity) / kAccDevScale;
  double r = kAccNoise * kAccNoise / h * (1.0 + dev * dev);
  const Eigen::Matrix2d P00 = PHt.topRows<2>() + D2 * PHt.bottomRows<3>();
  Eigen::Matrix2d S = P00;
  S.diagonal().array() += r;
  Eigen::Matrix2d S_inv = S.inverse();
  const double d2 = y.dot(S_inv * y);
  const double gate2 = kAccGate * kAccGate;
  if (d2 > gate2) {
    const double trace_p = 0.5 * P00.trace();
    r = std::max(r, (d2 / gate2) * (r + trace_p) - trace_p);
    S = P00;
    S.diagonal().array() += r;
    S_inv = S.inverse();
  }
  st.K = PHt * S_inv;
  st.dx += st.K * y;
  st.PHt = PHt;
}

struct InclInputs {
  std::vector<std::array<InclInput, kFilters>> in;
  std::array<Incl, kFilters> start;
};

const InclInputs& incl_inputs() {
  static const InclInputs x = [] {
    InclInputs v;
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    v.in.resize(kSteps);
    for (int t = 0; t < kSteps; ++t) {
      for (int f = 0; f < kFilters; ++f) {
        InclInput& i = v.in[t][f];
        const Mat6 M = Mat6::NullaryExpr([&] { return u(rng); });
        i.P = 1e-5 * M * M.transpose();
        i.R_NS = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
        // Gravity plus a walk's accelerations, in S.
        const Eigen::Vector3d a_N = 3.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        i.acc_S = i.R_NS.transpose() * (Eigen::Vector3d(0.0, 0.0, kGravity) + a_N);
      }
    }
    for (int f = 0; f < kFilters; ++f) {
      Incl& st = v.start[f];
      // Filters 3 and 5 start tilted by 0.2 and 0.1 rad (the atan2 and the series near its bound), the rest level.
      const double tilt = f == 3 ? 0.2 : f == 5 ? 0.1 : 0.01 * u(rng);
      st.f_lp_N = kGravity * Eigen::Vector3d(std::sin(tilt), 0.0, std::cos(tilt));
      st.D2.setZero();
      st.dx = 1e-4 * Eigen::Matrix<double, 6, 1>(u(rng), u(rng), u(rng), u(rng), u(rng), u(rng));
      st.K.setZero();
      st.PHt.setZero();
    }
    return v;
  }();
  return x;
}

struct alignas(64) InclBank {
  double f[3][kLanes], D2[6][kLanes], dx[6][kLanes], K[12][kLanes], PHt[12][kLanes];
};
struct alignas(64) InclBankInput {
  double P[36][kLanes], R[9][kLanes], acc[3][kLanes];
};

std::vector<InclBankInput> incl_bank_inputs() {
  std::vector<InclBankInput> out(kSteps);
  for (int t = 0; t < kSteps; ++t) {
    for (int l = 0; l < kLanes; ++l) {
      const InclInput& i = incl_inputs().in[t][filter_of(l)];
      for (int k = 0; k < 36; ++k) out[t].P[k][l] = i.P(k);
      for (int k = 0; k < 9; ++k) out[t].R[k][l] = i.R_NS(k);
      for (int k = 0; k < 3; ++k) out[t].acc[k][l] = i.acc_S(k);
    }
  }
  return out;
}

InclBank incl_bank_start() {
  InclBank b{};
  for (int l = 0; l < kLanes; ++l) {
    const Incl& st = incl_inputs().start[filter_of(l)];
    for (int k = 0; k < 3; ++k) b.f[k][l] = st.f_lp_N(k);
    for (int k = 0; k < 6; ++k) b.D2[k][l] = st.D2(k), b.dx[k][l] = st.dx(k);
    for (int k = 0; k < 12; ++k) b.K[k][l] = st.K(k), b.PHt[k][l] = st.PHt(k);
  }
  return b;
}

// Square roots of each lane (correctly rounded, as std::sqrt).
// (Through references: an AVX vector passed or returned by value needs the AVX target at the call.)
inline void vsqrt(const V2& x, V2& out) { out = _mm_sqrt_pd(x); }
__attribute__((target("avx"))) inline void vsqrt(const V4& x, V4& out) { out = _mm256_sqrt_pd(x); }

template <class V>
__attribute__((always_inline)) inline void inclination_lanes(InclBank& b, const InclBankInput& in, int l0) {
  constexpr int w = sizeof(V) / sizeof(double);
  const auto lane = [&](double (&x)[kLanes]) -> V& { return *reinterpret_cast<V*>(x + l0); };
  const auto lane_in = [&](const double (&x)[kLanes]) -> const V& { return *reinterpret_cast<const V*>(x + l0); };
  const auto P = [&](int i, int j) -> const V& { return lane_in(in.P[i + 6 * j]); };
  const auto R = [&](int i, int j) -> const V& { return lane_in(in.R[i + 3 * j]); };
  const auto D = [&](int i, int j) -> V& { return lane(b.D2[i + 2 * j]); };
  const V a0 = lane_in(in.acc[0]), a1 = lane_in(in.acc[1]), a2 = lane_in(in.acc[2]);
  // R_NS acc_S as Eigen's 3x3 product sums.
  const V fN0 = (R(0, 0) * a0 + R(0, 1) * a1) + R(0, 2) * a2;
  const V fN1 = (R(1, 0) * a0 + R(1, 1) * a1) + R(1, 2) * a2;
  const V fN2 = R(2, 0) * a0 + (R(2, 1) * a1 + R(2, 2) * a2);
  V& fx = lane(b.f[0]);
  V& fy = lane(b.f[1]);
  V& fz = lane(b.f[2]);
  const auto unset = (fx * fx + fy * fy) + fz * fz == 0.0;  // a reversed pass starts here (selects are exact)
  fx = unset ? fN0 : fx;
  fy = unset ? fN1 : fy;
  fz = unset ? fN2 : fz;
  fx += kAccGain * (fN0 - fx);
  fy += kAccGain * (fN1 - fy);
  fz += kAccGain * (fN2 - fz);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 2; ++i) D(i, j) = (1.0 - kAccGain) * (D(i, j) + R(i, j) * kH);
  }
  const V n2 = (fx * fx + fy * fy) + fz * fz;
  const V s2 = fx * fx + fy * fy;
  const V t2 = s2 / (fz * fz);
  // atan(t) / t / f_z by the series, the scalar code's atan2 where the tilt is not small.
  V c = (1.0 - t2 * (1.0 / 3.0 - t2 * (1.0 / 5.0 - t2 * (1.0 / 7.0)))) / fz;
  const auto usable = (n2 > 1e-12) & (s2 > 1e-24 * n2);
  const auto small = usable & (fz > 0.0) & (t2 < 0.01);
  bool any_skip = false, all_small = true;
  for (int k = 0; k < w; ++k) any_skip = any_skip || !usable[k], all_small = all_small && small[k];
  if (!all_small) {
    for (int k = 0; k < w; ++k) {
      if (!usable[k] || small[k]) continue;
      const double sq = std::sqrt(s2[k]);
      c[k] = std::atan2(sq, fz[k]) / sq;
    }
  }
  V y0 = c * fy, y1 = c * -fx;
  V n;
  vsqrt(n2, n);
  V dx[6];
  for (int i = 0; i < 6; ++i) dx[i] = lane(b.dx[i]);
  y0 -= dx[0] + ((D(0, 0) * dx[3] + D(0, 1) * dx[4]) + D(0, 2) * dx[5]);
  y1 -= dx[1] + ((D(1, 0) * dx[3] + D(1, 1) * dx[4]) + D(1, 2) * dx[5]);
  V H[12];  // P H' (6x2, column-major)
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 6; ++i) H[i + 6 * j] = P(i, j) + ((P(i, 3) * D(j, 0) + P(i, 4) * D(j, 1)) + P(i, 5) * D(j, 2));
  }
  const V dev = (n - kGravity) / kAccDevScale;
  V r = kAccNoise * kAccNoise / kH * (1.0 + dev * dev);
  V P00[4];  // H P H' (2x2, column-major)
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      P00[i + 2 * j] = H[i + 6 * j] + ((D(i, 0) * H[3 + 6 * j] + D(i, 1) * H[4 + 6 * j]) + D(i, 2) * H[5 + 6 * j]);
    }
  }
  // S = P00 + r I and its inverse, as Eigen's 2x2 inverse.
  const auto inverse = [&](const V& rr, V (&Si)[4]) {
    const V s00 = P00[0] + rr, s10 = P00[1], s01 = P00[2], s11 = P00[3] + rr;
    const V invdet = 1.0 / (s00 * s11 - s10 * s01);
    Si[0] = s11 * invdet, Si[1] = -s10 * invdet, Si[2] = -s01 * invdet, Si[3] = s00 * invdet;
  };
  V Si[4];
  inverse(r, Si);
  const V v0 = Si[0] * y0 + Si[2] * y1, v1 = Si[1] * y0 + Si[3] * y1;
  const V d2 = y0 * v0 + y1 * v1;
  constexpr double gate2 = kAccGate * kAccGate;
  const auto gated = d2 > gate2;
  bool any_gated = false;
  for (int k = 0; k < w; ++k) any_gated = any_gated || gated[k];
  if (any_gated) {
    const V trace_p = 0.5 * (P00[0] + P00[3]);
    const V r_gate = (d2 / gate2) * (r + trace_p) - trace_p;
    const V r2 = gated ? (r < r_gate ? r_gate : r) : r;
    V Sg[4];
    inverse(r2, Sg);
    for (int i = 0; i < 4; ++i) Si[i] = gated ? Sg[i] : Si[i];
  }
  V K[12];
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 6; ++i) K[i + 6 * j] = H[i] * Si[2 * j] + H[i + 6] * Si[1 + 2 * j];
  }
  for (int i = 0; i < 6; ++i) dx[i] += K[i] * y0 + K[i + 6] * y1;
  if (!any_skip) {
    for (int i = 0; i < 6; ++i) lane(b.dx[i]) = dx[i];
    for (int i = 0; i < 12; ++i) lane(b.K[i]) = K[i], lane(b.PHt[i]) = H[i];
    return;
  }
  for (int k = 0; k < w; ++k) {
    if (!usable[k]) continue;  // a vanishing force: no correction, as the scalar code's return
    for (int i = 0; i < 6; ++i) lane(b.dx[i])[k] = dx[i][k];
    for (int i = 0; i < 12; ++i) lane(b.K[i])[k] = K[i][k], lane(b.PHt[i])[k] = H[i][k];
  }
}

__attribute__((noinline)) void inclination_bank_sse2(InclBank& b, const InclBankInput& in) {
  for (int l0 = 0; l0 < kLanes; l0 += 2) inclination_lanes<V2>(b, in, l0);
}
__attribute__((noinline, target("avx"))) void inclination_bank_avx(InclBank& b, const InclBankInput& in) {
  for (int l0 = 0; l0 < kLanes; l0 += 4) inclination_lanes<V4>(b, in, l0);
}

bool incl_bank_equals_each(const InclBank& b, std::size_t n) {
  std::array<Incl, kFilters> st = incl_inputs().start;
  for (std::size_t s = 0; s < n; ++s) {
    for (int f = 0; f < kFilters; ++f) inclination_each(st[f], incl_inputs().in[s % kSteps][f]);
  }
  const auto same = [](const double& x, const double& y) { return std::memcmp(&x, &y, sizeof(double)) == 0; };
  for (int f = 0; f < kFilters; ++f) {
    for (int k = 0; k < 3; ++k) if (!same(b.f[k][f], st[f].f_lp_N(k))) return false;
    for (int k = 0; k < 6; ++k) if (!same(b.D2[k][f], st[f].D2(k)) || !same(b.dx[k][f], st[f].dx(k))) return false;
    for (int k = 0; k < 12; ++k) if (!same(b.K[k][f], st[f].K(k)) || !same(b.PHt[k][f], st[f].PHt(k))) return false;
  }
  return true;
}

void BM_InclinationEach(benchmark::State& state) {
  std::array<Incl, kFilters> st = incl_inputs().start;
  std::size_t t = 0;
  for (auto _ : state) {
    for (int f = 0; f < kFilters; ++f) inclination_each(st[f], incl_inputs().in[t][f]);
    benchmark::DoNotOptimize(st);
    t = (t + 1) % kSteps;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kFilters);
}

// One benchmark of a bank's stage: Step over the cycled inputs, then the replay of the one-by-one code, which the
// bank must equal to the bit. AVX only where the CPU has it.
template <class B, class In, void (*Step)(B&, const In&), B (*Start)(), std::vector<In> (*Inputs)(),
          bool (*Equals)(const B&, std::size_t)>
void run_bank(benchmark::State& state, bool avx) {
  if (avx && !__builtin_cpu_supports("avx")) {
    state.SkipWithError("no AVX on this CPU");
    return;
  }
  const std::vector<In> in = Inputs();
  B b = Start();
  std::size_t t = 0;
  for (auto _ : state) {
    Step(b, in[t]);
    benchmark::DoNotOptimize(b);
    t = (t + 1) % kSteps;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kFilters);
  if (!Equals(b, state.iterations())) state.SkipWithError("the bank differs from the one-by-one code");
}

void BM_PropagateBankSse2(benchmark::State& state) {
  run_bank<Bank, BankInput, propagate_bank_sse2, bank_start, bank_inputs, bank_equals_each>(state, false);
}
void BM_PropagateBankAvx(benchmark::State& state) {
  run_bank<Bank, BankInput, propagate_bank_avx, bank_start, bank_inputs, bank_equals_each>(state, true);
}
void BM_InclinationBankSse2(benchmark::State& state) {
  run_bank<InclBank, InclBankInput, inclination_bank_sse2, incl_bank_start, incl_bank_inputs,
           incl_bank_equals_each>(state, false);
}
void BM_InclinationBankAvx(benchmark::State& state) {
  run_bank<InclBank, InclBankInput, inclination_bank_avx, incl_bank_start, incl_bank_inputs,
           incl_bank_equals_each>(state, true);
}

BENCHMARK(BM_PropagateEach);
BENCHMARK(BM_PropagateBankSse2);
BENCHMARK(BM_PropagateBankAvx);
BENCHMARK(BM_InclinationEach);
BENCHMARK(BM_InclinationBankSse2);
BENCHMARK(BM_InclinationBankAvx);

}  // namespace
