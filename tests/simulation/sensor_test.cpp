// The simulated sensors against the exact truth: gravity at rest, gyro integration, double integration of the
// specific force, free fall in flight, the magnetic field, and the error model's statistics. Seeds are fixed.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mmocap/simulation/plan_builder.hpp"
#include "mmocap/simulation/simulate.hpp"

namespace mmocap::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Eigen::Vector3d kG_W(0.0, 0.0, -9.81);

Simulation run(Scenario s, std::uint64_t seed, double rate = 100.0, std::optional<double> duration = {},
               NoisePreset noise = NoisePreset::ideal, Sampling sampling = Sampling::mean) {
  SimulationConfig c;
  c.scenario = s;
  c.seed = seed;
  c.rate_hz = rate;
  c.options.duration_s = duration;
  c.noise = noise;
  c.sampling = sampling;
  return simulate(c);
}

Eigen::Quaterniond q_WS(const Simulation& sim, std::size_t seg, std::size_t i) {
  return sim.truth.q_WB[seg][i] * *sim.true_body.sensors[seg].q_BS;
}

TEST(Sensors, CalibrationPoseIsUprightAndStill) {
  const Simulation sim = run(Scenario::jump_vertical, 5);
  for (std::size_t i = 0; sim.truth.time_s[i] < 2.0; ++i) {
    for (std::size_t k = 0; k < kSegmentCount; ++k) {
      ASSERT_LT(sim.truth.q_WB[k][i].angularDistance(Eigen::Quaterniond::Identity()), 1e-9);
      ASSERT_LT(sim.recording.sensors[k].samples[i].gyr_S.norm(), 1e-9);
    }
    ASSERT_LT(sim.truth.p_W_root[i].norm(), 1e-12);
    ASSERT_EQ(sim.truth.phase[i], Phase::stand);
  }
}

TEST(Sensors, StillSensorReadsGravityInItsFrame) {
  // Ideal: exact. MEMS: within the noise and the drawn constant bias.
  const Simulation ideal = run(Scenario::stand, 21);
  const Simulation mems = run(Scenario::stand, 21, 100.0, {}, NoisePreset::mems);
  const SensorErrorModel m = noise_preset(NoisePreset::mems);
  const double sd = m.acc.noise_density * std::sqrt(100.0);
  for (std::size_t k = 0; k < kSegmentCount; ++k) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::size_t n = 0;
    for (std::size_t i = 0; ideal.truth.time_s[i] < 2.0; ++i, ++n) {
      const Eigen::Vector3d expected = q_WS(ideal, k, i).conjugate() * -kG_W;
      ASSERT_LT((ideal.recording.sensors[k].samples[i].acc_S - expected).norm(), 1e-6);
      mean += mems.recording.sensors[k].samples[i].acc_S - expected;
    }
    mean /= static_cast<double>(n);
    // The mean error is the bias (4 sd) plus scale and cross-axis errors on 9.81 m/s^2 plus noise/sqrt(n).
    const double tol = 4.0 * m.acc.bias_sd + 9.81 * 4.0 * (m.acc.scale_sd + 2 * m.acc.misalignment_sd) +
                       4.0 * sd / std::sqrt(static_cast<double>(n));
    EXPECT_LT(mean.norm(), tol) << name(kSegments[k]);
  }
}

TEST(Sensors, IntegratedIdealGyroReproducesOrientation) {
  // 60 s of walking at 100 Hz; second-order (coning-corrected) integration from the true start.
  const Simulation sim = run(Scenario::walk_line, 8, 100.0, 64.0);
  const auto& t = sim.recording.time_s;
  ASSERT_GT(t.back(), 60.0);
  for (std::size_t k = 0; k < kSegmentCount; ++k) {
    const auto& s = sim.recording.sensors[k].samples;
    // Fourth order: cubic (Catmull-Rom) interpolation of the rate between samples, RK4 in four sub-steps.
    auto rate_at = [&](std::size_t i, double s01) {
      const Eigen::Vector3d& p0 = s[i == 0 ? 0 : i - 1].gyr_S;
      const Eigen::Vector3d& p1 = s[i].gyr_S;
      const Eigen::Vector3d& p2 = s[i + 1].gyr_S;
      const Eigen::Vector3d& p3 = s[i + 2].gyr_S;
      const double u = s01, u2 = u * u, u3 = u2 * u;
      return Eigen::Vector3d(0.5 * ((2.0 * p1) + (-p0 + p2) * u + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * u2 +
                                    (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * u3));
    };
    auto deriv = [](const Eigen::Vector4d& q, const Eigen::Vector3d& w) {
      const Eigen::Quaterniond qq(q[0], q[1], q[2], q[3]);
      const Eigen::Quaterniond d = qq * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
      return Eigen::Vector4d(0.5 * d.w(), 0.5 * d.x(), 0.5 * d.y(), 0.5 * d.z());
    };
    const Eigen::Quaterniond q0 = q_WS(sim, k, 0);
    Eigen::Vector4d q(q0.w(), q0.x(), q0.y(), q0.z());
    std::size_t i = 0;
    for (; t[i + 1] <= 60.0 + 1e-9; ++i) {
      const double dt = t[i + 1] - t[i];
      constexpr int kSub = 4;
      for (int j = 0; j < kSub; ++j) {
        const double a = static_cast<double>(j) / kSub, h = 1.0 / kSub;
        const Eigen::Vector3d w1 = rate_at(i, a), w2 = rate_at(i, a + 0.5 * h), w3 = rate_at(i, a + h);
        const Eigen::Vector4d k1 = deriv(q, w1), k2 = deriv(q + 0.5 * h * dt * k1, w2),
                              k3 = deriv(q + 0.5 * h * dt * k2, w2), k4 = deriv(q + h * dt * k3, w3);
        q += h * dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        q.normalize();
      }
    }
    const Eigen::Quaterniond qe(q[0], q[1], q[2], q[3]);
    const double err = qe.angularDistance(q_WS(sim, k, i)) / kDeg;
    EXPECT_LT(err, 0.1) << name(kSegments[k]) << " after " << t[i] << " s";
  }
}

TEST(Sensors, DoubleIntegratedSpecificForceReproducesTheSensorPath) {
  // 1 kHz, so that the integration itself (trapezoidal) is far below the 1 mm being tested.
  for (Scenario s : {Scenario::walk_line, Scenario::jump_forward}) {
    const Simulation sim = run(s, 4, 1000.0);
    const auto& t = sim.truth.time_s;
    for (double t0 : {4.0, 5.5}) {
      const auto i0 = static_cast<std::size_t>(t0 * 1000.0);
      const auto i1 = i0 + 1000;
      for (std::size_t k = 0; k < kSegmentCount; ++k) {
        const SensorKinematics k0 = sensor_kinematics(sim.plan, sim.true_body, t[i0])[k];
        const SensorKinematics k1 = sensor_kinematics(sim.plan, sim.true_body, t[i1])[k];
        Eigen::Vector3d p = k0.p_W, v = k0.v_W;
        Eigen::Vector3d a_prev = q_WS(sim, k, i0) * sim.recording.sensors[k].samples[i0].acc_S + kG_W;
        for (std::size_t i = i0; i < i1; ++i) {
          const double dt = t[i + 1] - t[i];
          const Eigen::Vector3d a = q_WS(sim, k, i + 1) * sim.recording.sensors[k].samples[i + 1].acc_S + kG_W;
          const Eigen::Vector3d v_next = v + 0.5 * (a_prev + a) * dt;
          p += 0.5 * (v + v_next) * dt + (a_prev - a) * dt * dt / 12.0;
          v = v_next;
          a_prev = a;
        }
        EXPECT_LT((p - k1.p_W).norm(), 1e-3) << name(s) << " " << name(kSegments[k]) << " from " << t0 << " s";
      }
    }
  }
}

// The root is ballistic in flight: the pelvis sensor reads (almost) nothing; the legs still move a little. A point
// sample reads that at every flight instant. An interval mean reads it where its whole interval is in the air
// (the samples before and after are flight too); the first and last flight samples' intervals reach into the
// push-off and the landing, whose force they carry in part, as a band-limited sensor's would.
TEST(Sensors, SpecificForceVanishesInFlight) {
  for (Sampling sampling : {Sampling::mean, Sampling::point}) {
    for (Scenario s : {Scenario::jump_vertical, Scenario::jump_forward}) {
      const Simulation sim = run(s, 9, 100.0, {}, NoisePreset::ideal, sampling);
      const auto& ph = sim.truth.phase;
      std::size_t flight_samples = 0;
      double max_push = 0.0;
      for (std::size_t i = 1; i + 1 < ph.size(); ++i) {
        if (ph[i] == Phase::jump) max_push = std::max(max_push, sim.recording.sensors[0].samples[i].acc_S.norm());
        if (ph[i] != Phase::flight) continue;
        EXPECT_EQ(sim.truth.contact[0][i] + sim.truth.contact[1][i], 0);
        const bool interval_in_flight = ph[i - 1] == Phase::flight && ph[i + 1] == Phase::flight;
        if (sampling == Sampling::mean && !interval_in_flight) continue;
        ++flight_samples;
        EXPECT_LT(sim.recording.sensors[0].samples[i].acc_S.norm(), 0.3)
            << name(s) << " " << name(sampling) << " t " << sim.truth.time_s[i];
      }
      EXPECT_GT(flight_samples, 3u * 30u) << name(s) << " " << name(sampling);
      EXPECT_GT(max_push, 15.0) << "push-off above g";
    }
  }
}

TEST(Sensors, FastSquatLooksLikeAPushOff) {
  const Simulation sim = run(Scenario::squat, 2);
  double lo = 1e9, hi = 0.0;
  for (std::size_t i = 0; i < sim.truth.size(); ++i) {
    const double f = (q_WS(sim, 0, i) * sim.recording.sensors[0].samples[i].acc_S).z();
    lo = std::min(lo, f);
    hi = std::max(hi, f);
    ASSERT_EQ(sim.truth.contact[0][i] * sim.truth.contact[1][i], 1);
  }
  EXPECT_GT(hi, 15.0);  // the paper's jump detector triggers above 15 m/s^2
  EXPECT_LT(lo, 5.0);
}

TEST(Sensors, WalkCircleClosesWithTheRadius) {
  const Simulation sim = run(Scenario::walk_circle, 6);
  const auto& p = sim.truth.p_W_root;
  const Eigen::Vector2d centre(0.0, 10.0);
  double r_sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (sim.truth.phase[i] != Phase::walk) continue;
    r_sum += (p[i].head<2>() - centre).norm();
    ++n;
  }
  EXPECT_NEAR(r_sum / static_cast<double>(n), 10.0, 0.05);
  EXPECT_LT(p.back().head<2>().norm(), 0.05);
  // It went round: the heading at the end is one full turn.
  const Eigen::Quaterniond q_end = sim.truth.q_WB[0].back();
  EXPECT_LT(q_end.angularDistance(Eigen::Quaterniond::Identity()), 2.0 * kDeg);
}

TEST(Sensors, MagnetometerSeesTheFieldAndTheFloorBendsIt) {
  SimulationConfig c;
  c.scenario = Scenario::stand;
  c.seed = 3;
  const Simulation clean = simulate(c);
  c.mag_disturbance = true;
  const Simulation bent = simulate(c);
  const MagneticField earth{MagneticFieldParams{}};
  for (std::size_t k = 0; k < kSegmentCount; ++k) {
    const Eigen::Vector3d expected = q_WS(clean, k, 0).conjugate() * earth.earth();
    EXPECT_LT((clean.recording.sensors[k].samples[0].mag_S - expected).norm(), 1e-9);
    const double dev = (bent.recording.sensors[k].samples[0].mag_S - expected).norm() / earth.earth().norm();
    const Segment seg = kSegments[k];
    if (seg == Segment::foot_l || seg == Segment::foot_r) {
      EXPECT_GT(dev, 0.05) << name(seg);
    }
    if (seg == Segment::pelvis) {
      EXPECT_LT(dev, 0.05);
    }
  }
}

TEST(Sensors, NoiseHasTheDatasheetDensity) {
  const Simulation ideal = run(Scenario::stand, 14, 200.0);
  const Simulation mems = run(Scenario::stand, 14, 200.0, {}, NoisePreset::mems);
  const SensorErrorModel m = noise_preset(NoisePreset::mems);
  // The first 2 s are still: the gyro error is bias + noise (+ a negligible random walk).
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; ideal.truth.time_s[i] < 2.0; ++i, ++n) {
    const Eigen::Vector3d e = mems.recording.sensors[1].samples[i].gyr_S - ideal.recording.sensors[1].samples[i].gyr_S;
    mean += e;
    sq += e.cwiseProduct(e);
  }
  mean /= static_cast<double>(n);
  const Eigen::Vector3d var = sq / static_cast<double>(n) - mean.cwiseProduct(mean);
  const double sd = m.gyr.noise_density * std::sqrt(200.0);
  for (int ax = 0; ax < 3; ++ax) EXPECT_NEAR(std::sqrt(var[ax]), sd, 0.15 * sd);
}

TEST(Sensors, SameSeedSameNumbersOtherSeedOtherNumbers) {
  SimulationConfig c;
  c.scenario = Scenario::compound;
  c.seed = 77;
  c.noise = NoisePreset::consumer;
  c.mag_disturbance = true;
  c.drop_rate = 0.02;
  c.jitter_s = 0.001;
  const Simulation a = simulate(c), b = simulate(c);
  ASSERT_EQ(a.recording.time_s, b.recording.time_s);
  for (std::size_t k = 0; k < kSegmentCount; ++k) {
    for (std::size_t i = 0; i < a.recording.size(); ++i) {
      const ImuSample& x = a.recording.sensors[k].samples[i];
      const ImuSample& y = b.recording.sensors[k].samples[i];
      ASSERT_TRUE((x.acc_S.array() == y.acc_S.array()).all() || (!x.has_inertial() && !y.has_inertial()));
    }
  }
  c.seed = 78;
  const Simulation d = simulate(c);
  EXPECT_NE(a.recording.sensors[0].samples[100].acc_S, d.recording.sensors[0].samples[100].acc_S);
  EXPECT_NE(a.truth.p_W_root[1500], d.truth.p_W_root[1500]);  // the steps vary with the seed
  // Drops: about the rate asked for (half whole rows, half single sensors).
  const double rows_lost = 1.0 - static_cast<double>(a.recording.size()) / static_cast<double>(a.truth.size());
  EXPECT_NEAR(rows_lost, 0.01, 0.005);
}

}  // namespace
}  // namespace mmocap::sim

namespace mmocap::sim {
namespace {

TEST(Scenarios, RunHasABallisticFlightEveryStride) {
  const Simulation sim = run(Scenario::run, 12);
  std::size_t flights = 0;
  double peak = 0.0;
  for (std::size_t i = 1; i < sim.truth.size(); ++i) {
    // A flight: no foot down; the phase says run throughout (issue 12).
    auto airborne = [&](std::size_t k) { return !sim.truth.contact[0][k] && !sim.truth.contact[1][k]; };
    const bool in_flight = airborne(i);
    if (in_flight && !airborne(i - 1)) ++flights;
    if (in_flight) {
      EXPECT_EQ(sim.truth.phase[i], Phase::run);
      EXPECT_LT(sim.recording.sensors[0].samples[i].acc_S.norm(), 1.5) << "t " << sim.truth.time_s[i];
    }
    peak = std::max(peak, (q_WS(sim, 0, i) * sim.recording.sensors[0].samples[i].acc_S).z());
  }
  // 20 m at about 1.07 m a step: all steps but the first and the last two have a flight before them.
  EXPECT_GE(flights, 14u);
  EXPECT_GT(peak, 18.0);   // stance: about twice body weight
  EXPECT_LT(peak, 45.0);
  EXPECT_NEAR(sim.truth.p_W_root.back().x(), 20.0, 0.01);
}

TEST(Scenarios, DirectionsPhasesAndTheCompoundSequence) {
  // Backward: travels -X facing X; sideways: comes back to the start facing X; both with walking phases.
  const Simulation back = run(Scenario::walk_backward, 3);
  EXPECT_NEAR(back.truth.p_W_root.back().x(), -5.0, 0.01);
  EXPECT_LT(back.truth.q_WB[0].back().angularDistance(Eigen::Quaterniond::Identity()), 1e-6);
  const Simulation side = run(Scenario::side_step, 3);
  double y_max = 0.0;
  for (const auto& p : side.truth.p_W_root) y_max = std::max(y_max, p.y());
  EXPECT_NEAR(y_max, 2.0, 0.01);
  EXPECT_LT(side.truth.p_W_root.back().head<2>().norm(), 0.01);
  // Compound: squat, walk, jump (push-off, flight, landing), in that order.
  const Simulation c = run(Scenario::compound, 3);
  std::vector<Phase> order;
  for (Phase p : c.truth.phase) {
    if (order.empty() || order.back() != p) order.push_back(p);
  }
  const std::vector<Phase> expected = {Phase::stand, Phase::squat, Phase::stand,  Phase::walk,
                                       Phase::stand, Phase::jump,  Phase::flight, Phase::landing,
                                       Phase::stand, Phase::jump,  Phase::flight, Phase::landing,
                                       Phase::stand};
  EXPECT_EQ(order, expected);
  // Every sample of every scenario: support agrees with the contacts.
  for (std::size_t i = 0; i < c.truth.size(); ++i) {
    const bool l = c.truth.contact[0][i] != 0, r = c.truth.contact[1][i] != 0;
    const Support s = c.truth.support[i];
    ASSERT_EQ(s, l && r ? Support::both : (l ? Support::left : (r ? Support::right : Support::none)));
  }
}

}  // namespace
}  // namespace mmocap::sim
