#include "mmocap/simulation/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <random>
#include <stdexcept>
#include <thread>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "mmocap/core/physics.hpp"
#include "mmocap/simulation/bvh_motion.hpp"
#include "mmocap/simulation/plan_builder.hpp"

namespace mmocap::sim {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Stream numbers for stream_seed(): one per independent random process.
enum Stream : std::uint64_t {
  kMountings = 1,
  kMotion = 2,
  kField = 3,
  kDrops = 4,
  kJitter = 5,
  kTape = 6,
  kChannelConstants = 100,  // + 3 * segment + channel
  kChannelNoise = 200,      // + 3 * segment + channel
};

// An hour's recording and truth are a few hundred megabytes, written once, sample by sample; with 4 KiB pages the
// first touch of them costs tens of thousands of page faults (a fifth of the generation time on a virtual
// machine). On Linux, transparent huge pages for their storage make that a few hundred. A hint only: where it is
// refused or unavailable nothing changes.
template <class T>
void advise_huge_pages(const std::vector<T>& v) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(v.data());
  std::uintptr_t end = begin + v.capacity() * sizeof(T);
  begin = (begin + kHuge - 1) & ~(kHuge - 1);
  end &= ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)v;
#endif
}

Eigen::Quaterniond from_axes(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z) {
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return Eigen::Quaterniond(R);
}

}  // namespace

Body default_true_body() {
  Body b;
  for (Segment seg : kSegments) {
    b.sensor(seg).q_BS = Eigen::Quaterniond::Identity();
    b.sensor(seg).p_B_sensor = default_sensor_position(b, seg);
  }
  return b;
}

void draw_mountings(Body& body, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  auto tilt = [&](double sd_deg) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(sd_deg * kDeg * n(rng), X) * Eigen::AngleAxisd(sd_deg * kDeg * n(rng), Y));
  };
  auto jitter = [&](double sd_m) { return Eigen::Vector3d(sd_m * n(rng), sd_m * n(rng), sd_m * n(rng)); };
  for (Segment seg : kSegments) {
    SensorMounting& m = body.sensor(seg);
    Eigen::Quaterniond base = Eigen::Quaterniond::Identity();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    switch (seg) {
      case Segment::pelvis:
        // On the sacrum: sensor x up, z pointing backward out of the body.
        base = from_axes(Z, Y, -X);
        m.q_BS = Eigen::Quaterniond(Eigen::AngleAxisd(6.0 * kDeg * n(rng), Z)) * tilt(5.0) * base;
        p = Eigen::Vector3d(-0.10, 0.0, 0.05) + jitter(0.01);
        break;
      case Segment::thigh_l:
      case Segment::thigh_r:
      case Segment::shank_l:
      case Segment::shank_r: {
        // On the outer side: sensor x up along the segment, z pointing outward.
        const bool left = seg == Segment::thigh_l || seg == Segment::shank_l;
        const bool is_thigh = seg == Segment::thigh_l || seg == Segment::thigh_r;
        base = left ? from_axes(Z, X, Y) : from_axes(Z, -X, -Y);
        m.q_BS = Eigen::Quaterniond(Eigen::AngleAxisd(30.0 * kDeg * u(rng), Z)) * tilt(4.0) * base;
        const Leg& leg = body.leg(left ? Side::left : Side::right);
        const double len = is_thigh ? leg.thigh_length_m : leg.shank_length_m;
        p = Eigen::Vector3d(0.0, (left ? 1.0 : -1.0) * (is_thigh ? 0.08 : 0.05), -(is_thigh ? 0.5 : 0.4) * len) +
            jitter(0.01);
        break;
      }
      case Segment::foot_l:
      case Segment::foot_r:
        // On the instep: sensor z up, x forward, turned a little about the vertical.
        m.q_BS = Eigen::Quaterniond(Eigen::AngleAxisd(8.0 * kDeg * n(rng), Z)) * tilt(4.0);
        p = Eigen::Vector3d(0.07, 0.0, -0.02) + jitter(0.005);
        break;
    }
    m.q_BS = m.q_BS->normalized();
    m.p_B_sensor = p;
  }
}

std::array<SensorKinematics, kSegmentCount> sensor_kinematics(const MotionPlan& plan, const Body& body, double t,
                                                              BodyState* state_out, double window_s) {
  // +-1 ms: truncation (h^2/12 of the fourth derivative) and rounding (1e-16 |p| / h^2) both stay far below
  // 1e-3 m/s^2 for any motion the planner makes, even kilometres from the origin.
  constexpr double h = 1e-3;
  const BodyState sm = evaluate(plan, body, t - h);
  const BodyState s0 = evaluate(plan, body, t);
  const BodyState sp = evaluate(plan, body, t + h);
  // window_s > 0: the interval's means, the velocity change across it over its length and the orientation change
  // across it as a rotation vector over its length. Turning them into S at t drops terms of order (omega w)^2 / 24
  // (0.1 % at 18 rad/s over 10 ms). The edge velocities by central differences over +-he, well inside the interval.
  const double w = window_s, he = std::min(h, 0.25 * w);
  std::array<BodyState, 4> edge;  // at t - w/2 - he, t - w/2 + he, t + w/2 - he, t + w/2 + he
  if (w > 0.0) {
    edge = {evaluate(plan, body, t - 0.5 * w - he), evaluate(plan, body, t - 0.5 * w + he),
            evaluate(plan, body, t + 0.5 * w - he), evaluate(plan, body, t + 0.5 * w + he)};
  }
  std::array<SensorKinematics, kSegmentCount> out;
  for (Segment seg : kSegments) {
    const std::size_t i = index(seg);
    const Eigen::Vector3d p_B = sensor_position(body, seg);
    const Eigen::Quaterniond q_BS = body.sensor(seg).q_BS.value_or(Eigen::Quaterniond::Identity());
    auto at = [&](const BodyState& s) { return Eigen::Vector3d(s.p_W_origin[i] + s.q_WB[i] * p_B); };
    const Eigen::Vector3d pm = at(sm), p0 = at(s0), pp = at(sp);
    SensorKinematics& k = out[i];
    k.p_W = p0;
    k.v_W = (pp - pm) / (2.0 * h);
    k.a_W = (pp - 2.0 * p0 + pm) / (h * h);
    k.q_WS = s0.q_WB[i] * q_BS;
    if (w > 0.0) {
      auto mid = [&](const BodyState& x, const BodyState& y) {  // the orientation halfway between two +-he poses
        Eigen::Quaterniond q2 = y.q_WB[i];
        if (x.q_WB[i].coeffs().dot(q2.coeffs()) < 0.0) q2.coeffs() = -q2.coeffs();
        return Eigen::Quaterniond(x.q_WB[i].coeffs() + q2.coeffs()).normalized();
      };
      const Eigen::Vector3d v_start = (at(edge[1]) - at(edge[0])) / (2.0 * he);
      const Eigen::Vector3d v_end = (at(edge[3]) - at(edge[2])) / (2.0 * he);
      k.f_S = k.q_WS.conjugate() * ((v_end - v_start) / w - kGravity_W);
      const Eigen::AngleAxisd inc(mid(edge[0], edge[1]).conjugate() * mid(edge[2], edge[3]));
      k.omega_S = q_BS.conjugate() * (inc.angle() * inc.axis() / w);
    } else {
      const Eigen::AngleAxisd inc(sm.q_WB[i].conjugate() * sp.q_WB[i]);
      const Eigen::Vector3d omega_B = inc.angle() * inc.axis() / (2.0 * h);
      k.omega_S = q_BS.conjugate() * omega_B;
      k.f_S = k.q_WS.conjugate() * (k.a_W - kGravity_W);
    }
  }
  if (state_out != nullptr) *state_out = s0;
  return out;
}

Simulation simulate(const SimulationConfig& cfg) {
  if (!(cfg.rate_hz > 0.0)) throw std::invalid_argument("simulate: rate_hz must be > 0");
  if (!(cfg.drop_rate >= 0.0 && cfg.drop_rate < 1.0)) throw std::invalid_argument("simulate: drop_rate in [0, 1)");
  if (!(cfg.jitter_s >= 0.0)) throw std::invalid_argument("simulate: jitter_s must be >= 0");
  if (!(cfg.length_error_sd_m >= 0.0)) throw std::invalid_argument("simulate: length_error_sd_m must be >= 0");
  Simulation sim;
  sim.true_body = default_true_body();
  if (cfg.random_mountings) draw_mountings(sim.true_body, stream_seed(cfg.seed, kMountings));

  if (!cfg.bvh_path.empty()) {
    sim.plan = bvh_motion_plan(cfg.bvh_path, sim.true_body, cfg.options.duration_s, cfg.bvh);
  } else {
    sim.plan = build_scenario(cfg.scenario, cfg.options, sim.true_body, stream_seed(cfg.seed, kMotion));
  }
  double duration = sim.plan.duration_s;
  if (cfg.options.duration_s) duration = std::min(duration, *cfg.options.duration_s);
  const auto n = static_cast<std::size_t>(std::floor(duration * cfg.rate_hz + 1e-9)) + 1;
  std::vector<double> t_true(n);
  for (std::size_t i = 0; i < n; ++i) t_true[i] = static_cast<double>(i) / cfg.rate_hz;

  // Truth and ideal signals.
  const Eigen::Vector3d root0 = evaluate(sim.plan, sim.true_body, 0.0).p_W_root;
  Trajectory& tr = sim.truth;
  tr.time_s = t_true;
  tr.p_W_root.resize(n);
  tr.phase.resize(n);
  tr.support.resize(n);
  for (auto& c : tr.contact) c.resize(n);
  for (auto& p : tr.p_W_foot) p.resize(n);
  for (auto& q : tr.q_WB) {
    q.resize(n);
    advise_huge_pages(q);
  }
  advise_huge_pages(tr.p_W_root);
  MagneticFieldParams fp = cfg.field;
  fp.floor_disturbance = cfg.mag_disturbance;
  fp.seed = stream_seed(cfg.seed, kField);
  const MagneticField field(fp);
  // Sensors with their errors, each channel with its own streams.
  const SensorErrorModel model = cfg.errors.value_or(noise_preset(cfg.noise));
  std::vector<SensorChannel> channels;
  channels.reserve(3 * kSegmentCount);
  for (std::size_t k = 0; k < kSegmentCount; ++k) {
    for (std::size_t c = 0; c < 3; ++c) {
      const ChannelErrors& e = c == 0 ? model.acc : (c == 1 ? model.gyr : model.mag);
      channels.emplace_back(e, stream_seed(cfg.seed, kChannelConstants + 3 * k + c),
                            stream_seed(cfg.seed, kChannelNoise + 3 * k + c));
    }
  }
  Recording& rec = sim.recording;
  rec.source = "mmocap simulate";
  rec.metadata.push_back(fmt::format("rate_hz={}", cfg.rate_hz));
  rec.metadata.push_back(fmt::format("device=mmocap simulator ({} noise)", name(cfg.noise)));
  rec.metadata.push_back(cfg.bvh_path.empty() ? fmt::format("scenario={}", name(cfg.scenario))
                                              : fmt::format("bvh={}", cfg.bvh_path));
  rec.metadata.push_back(fmt::format("seed={}", cfg.seed));
  rec.metadata.push_back(fmt::format("sampling={}", name(cfg.sampling)));
  rec.metadata.push_back("mag_unit=uT");
  rec.time_s.reserve(n);
  for (Segment seg : kSegments) {
    rec.sensors.push_back({std::string(name(seg)), true, {}});
    rec.sensors.back().samples.reserve(n);
    advise_huge_pages(rec.sensors.back().samples);
  }
  std::mt19937_64 rj(stream_seed(cfg.seed, kJitter));
  std::mt19937_64 rd(stream_seed(cfg.seed, kDrops));
  std::normal_distribution<double> nj(0.0, 1.0);
  std::uniform_real_distribution<double> ud(0.0, 1.0);
  const double dt_nominal = 1.0 / cfg.rate_hz;
  const double window_s = cfg.sampling == Sampling::mean ? dt_nominal : 0.0;

  // The kinematics are a pure function of time: blocks of samples are evaluated on several threads, then
  // consumed in order (the random streams advance sequentially, so the output does not depend on the threads).
  // Sensor kinematics and readings are kept by segment, then sample: each channel's pass over a block reads and
  // writes one contiguous run (by sample first, the pass strode 2 KiB a sample and the noise phase took as long
  // as the poses).
  constexpr std::size_t kBlock = 2048;
  const std::size_t n_threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 8);
  const std::size_t block_size = std::min(kBlock, n);
  std::vector<BodyState> block_state(block_size);
  std::array<std::vector<SensorKinematics>, kSegmentCount> block_sensors;
  std::array<std::vector<ImuSample>, kSegmentCount> block_reading;
  for (auto& v : block_sensors) v.resize(block_size);
  for (auto& v : block_reading) v.resize(block_size);
  auto in_parallel = [n_threads](std::size_t count, const auto& work) {
    std::vector<std::thread> pool;
    const std::size_t per = (count + n_threads - 1) / n_threads;
    for (std::size_t w = 1; w < n_threads && w * per < count; ++w) {
      pool.emplace_back(work, w * per, std::min(count, (w + 1) * per));
    }
    work(std::size_t{0}, std::min(count, per));
    for (auto& th : pool) th.join();
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (i % kBlock == 0) {
      const std::size_t count = std::min(kBlock, n - i);
      // Poses by sample, then the 21 channels' readings by channel: each channel's streams advance in time order
      // whichever thread runs it.
      in_parallel(count, [&](std::size_t first, std::size_t last) {
        for (std::size_t j = first; j < last; ++j) {
          const auto kin = sensor_kinematics(sim.plan, sim.true_body, t_true[i + j], &block_state[j], window_s);
          for (std::size_t k = 0; k < kSegmentCount; ++k) block_sensors[k][j] = kin[k];
        }
      });
      in_parallel(channels.size(), [&](std::size_t first, std::size_t last) {
        for (std::size_t c = first; c < last; ++c) {
          const std::size_t k = c / 3, kind = c % 3;
          for (std::size_t j = 0; j < count; ++j) {
            const std::size_t ii = i + j;
            const double dt = ii == 0 ? dt_nominal : t_true[ii] - t_true[ii - 1];
            const SensorKinematics& kin = block_sensors[k][j];
            ImuSample& out = block_reading[k][j];
            if (kind == 0) out.acc_S = channels[c].read(kin.f_S, dt);
            if (kind == 1) out.gyr_S = channels[c].read(kin.omega_S, dt);
            if (kind == 2) out.mag_S = channels[c].read(kin.q_WS.conjugate() * field.at(kin.p_W), dt);
          }
        }
      });
    }
    const double t = t_true[i];
    const BodyState& st = block_state[i % kBlock];
    tr.p_W_root[i] = st.p_W_root - root0;
    tr.phase[i] = st.phase;
    const bool l = st.contact[0], r = st.contact[1];
    tr.contact[0][i] = l ? 1 : 0;
    tr.contact[1][i] = r ? 1 : 0;
    for (Side side : kSides) tr.p_W_foot[index(side)][i] = block_sensors[index(foot(side))][i % kBlock].p_W - root0;
    tr.support[i] = support_of(l, r);
    for (std::size_t k = 0; k < kSegmentCount; ++k) {
      Eigen::Quaterniond q = st.q_WB[k];
      if (i > 0 && q.coeffs().dot(tr.q_WB[k][i - 1].coeffs()) < 0.0) q.coeffs() = -q.coeffs();
      tr.q_WB[k][i] = q;
    }
    // Every channel read every sample (its noise stream advanced), also those that are lost on the way.
    double stamp = t;
    if (cfg.jitter_s > 0.0) {
      const double e = std::clamp(cfg.jitter_s * nj(rj), -0.45 * dt_nominal, 0.45 * dt_nominal);
      if (i > 0) stamp += e;  // the first stamp stays at 0
    }
    bool row_lost = false;
    std::array<bool, kSegmentCount> lost{};
    if (cfg.drop_rate > 0.0) {
      row_lost = ud(rd) < 0.5 * cfg.drop_rate && i > 0;
      for (auto& x : lost) x = ud(rd) < 0.5 * cfg.drop_rate;
    }
    if (row_lost) continue;
    rec.time_s.push_back(stamp);
    for (std::size_t k = 0; k < kSegmentCount; ++k) {
      rec.sensors[k].samples.push_back(lost[k] ? ImuSample{} : block_reading[k][i % kBlock]);
    }
  }

  // The body file: lengths as a tape measure gives them.
  Body& mb = sim.measured_body;
  mb = sim.true_body;
  std::mt19937_64 rt(stream_seed(cfg.seed, kTape));
  std::normal_distribution<double> nt(0.0, cfg.length_error_sd_m);
  auto measure = [&](double v) { return cfg.length_error_sd_m > 0.0 ? std::max(0.01, v + nt(rt)) : v; };
  mb.hip_width_m = measure(mb.hip_width_m);
  for (Leg& leg : mb.legs) {
    leg.thigh_length_m = measure(leg.thigh_length_m);
    leg.shank_length_m = measure(leg.shank_length_m);
    leg.foot.ankle_height_m = measure(leg.foot.ankle_height_m);
    leg.foot.length_m = measure(leg.foot.length_m);
    leg.foot.heel_to_ankle_m = measure(leg.foot.heel_to_ankle_m);
  }
  if (!cfg.mountings_in_body_file) {
    for (auto& m : mb.sensors) m = SensorMounting{};
  }
  return sim;
}

}  // namespace mmocap::sim
