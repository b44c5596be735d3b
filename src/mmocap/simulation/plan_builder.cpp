#include "mmocap/simulation/plan_builder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>

#include "mmocap/simulation/leg_ik.hpp"

namespace mmocap::sim {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double deg(double d) { return d * kPi / 180.0; }

// Spacing of the knots into which a movement's pelvis motion is sampled. The quintic between two knots that carry
// exact value, rate and acceleration differs from the sampled function by far less than a micrometre here.
constexpr double kKnotStep = 0.05;  // s

// Knee flexion in the ready stance (between movements) and at the gait events (normal walking, Perry's ranges).
constexpr double kReadyKnee = deg(8.0);


// The dents by which walk_impl lowers the root where a leg could not reach (see there): smooth bumps
// depth * (1 - u^2)^3, u = (t - centre) / half_width, summed. They are kept in time bins as wide as the widest
// dent, so that a sum looks at the dents of the neighbouring bins only: the repair scans a 5 ms grid over the whole
// walk up to 60 times, and an hour's walk makes thousands of dents (a loop over all of them made simulating
// quadratic in the duration). The sum adds the dents in the order they were made, as that loop did.
class Dents {
 public:
  explicit Dents(double t0_s) : t0_s_(t0_s) {}

  void add(double t_s, double half_width_s, double depth_m) {
    if (!(half_width_s <= kBin_s)) throw std::logic_error("a dent wider than its bins");
    const std::size_t b = bin(t_s);
    if (b >= bins_.size()) bins_.resize(b + 1);
    bins_[b].push_back(dents_.size());
    dents_.push_back({t_s, half_width_s, depth_m});
  }

  double sum(double t_s) const {
    const std::size_t b = bin(t_s);
    scratch_.clear();
    for (std::size_t k = b == 0 ? 0 : b - 1; k <= b + 1 && k < bins_.size(); ++k) {
      scratch_.insert(scratch_.end(), bins_[k].begin(), bins_[k].end());
    }
    std::sort(scratch_.begin(), scratch_.end());
    double d = 0.0;
    for (std::size_t i : scratch_) {
      const Dent& dn = dents_[i];
      const double u = (t_s - dn.t) / dn.half_width;
      if (u > -1.0 && u < 1.0) {
        const double w = 1.0 - u * u;
        d += dn.depth * w * w * w;
      }
    }
    return d;
  }

 private:
  static constexpr double kBin_s = 0.15;  // the widest dent walk_impl makes
  struct Dent {
    double t, half_width, depth;
  };
  std::size_t bin(double t_s) const {
    const double b = std::floor((t_s - t0_s_) / kBin_s);
    return b > 0.0 ? static_cast<std::size_t>(b) : 0;
  }
  double t0_s_;
  std::vector<Dent> dents_;
  std::vector<std::vector<std::size_t>> bins_;  // indices into dents_, per bin, in the order made
  mutable std::vector<std::size_t> scratch_;
};

Eigen::Quaterniond rpy(double yaw, double pitch, double roll) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

// Value, rate and acceleration of a smooth function by five-point central differences.
template <class F>
Knot sample_knot(const F& f, double t) {
  constexpr double h = 1e-4;
  const double fm2 = f(t - 2 * h), fm1 = f(t - h), f0 = f(t), fp1 = f(t + h), fp2 = f(t + 2 * h);
  Knot k;
  k.t_s = t;
  k.x = f0;
  k.v = (fm2 - 8 * fm1 + 8 * fp1 - fp2) / (12 * h);
  k.a = (-fm2 + 16 * fm1 - 30 * f0 + 16 * fp1 - fp2) / (12 * h * h);
  return k;
}

// Kinematics of an ankle on the ground at t: position, velocity and acceleration (the roll track continues
// smoothly past the stance's ends, so the differences are taken from the stance formula itself).
struct AnkleKinematics {
  Eigen::Vector3d p, v, a;
};
AnkleKinematics stance_ankle(const FootInterval& iv, const SoleProfile& sole, double t) {
  constexpr double h = 1e-4;
  auto p = [&](double tt) { return foot_on_ground(iv.footprint, iv.roll.value(tt), sole).p_W_ankle; };
  const Eigen::Vector3d pm2 = p(t - 2 * h), pm1 = p(t - h), p0 = p(t), pp1 = p(t + h), pp2 = p(t + 2 * h);
  return {p0, (pm2 - 8 * pm1 + 8 * pp1 - pp2) / (12 * h), (-pm2 + 16 * pm1 - 30 * p0 + 16 * pp1 - pp2) / (12 * h * h)};
}

FootInterval stance_interval(double t_begin, const Footprint& fp) {
  FootInterval iv;
  iv.t_begin_s = t_begin;
  iv.mode = FootInterval::Mode::stance;
  iv.footprint = fp;
  return iv;
}

// A rock of the foot from flat (rest) to `delta` in T seconds, ending at rate `want`, overshoots (rolls the
// wrong way first, switching between heel and forefoot with a jump in the ankle's velocity) once
// |want| T > 2.5 |delta|; the rate is limited to stay below that.
double monotone_rate(double delta, double T, double want) {
  const double limit = 2.4 * std::abs(delta) / T;
  return std::abs(want) <= limit ? want : (want < 0.0 ? -limit : limit);
}

void add_if_after(Track& track, const Knot& k) {
  if (track.empty() || k.t_s > track.back().t_s) track.add(k);
}

}  // namespace

PlanBuilder::PlanBuilder(const Body& true_body, std::uint64_t seed) : body_(true_body), rng_(seed) {
  plan_.root_z = Track(upright_root_height(body_));
  for (Side side : kSides) {
    footprint_[index(side)].ground_W = hip_in_pelvis(body_, side).head<2>();
    footprint_[index(side)].heading_rad = 0.0;
    plan_.feet[index(side)].push_back(stance_interval(0.0, footprint_[index(side)]));
  }
  plan_.phases.push_back({0.0, Phase::stand});
}

void PlanBuilder::add_phase(double t, Phase p) {
  if (!plan_.phases.empty() && plan_.phases.back().phase == p) return;
  if (!plan_.phases.empty() && plan_.phases.back().t_begin_s >= t) {
    plan_.phases.back().phase = p;
    return;
  }
  plan_.phases.push_back({t, p});
}

void PlanBuilder::add_rest_knots(double t) {
  for (Track* tr : {&plan_.root_x, &plan_.root_y, &plan_.root_z, &plan_.pelvis_yaw, &plan_.pelvis_pitch,
                    &plan_.pelvis_roll}) {
    const Knot k = tr->back();
    add_if_after(*tr, {t, k.x, 0.0, 0.0});
  }
}

double PlanBuilder::hip_height_for_knee(Side side, const Eigen::Vector3d& p_W_ankle, const Eigen::Vector2d& root_xy,
                                        const Eigen::Quaterniond& q_W_pelvis, double knee_flexion_rad) const {
  const Eigen::Vector3d off = q_W_pelvis * hip_in_pelvis(body_, side);
  const Eigen::Vector2d hip_xy = root_xy + off.head<2>();
  const double horiz2 = (hip_xy - p_W_ankle.head<2>()).squaredNorm();
  const Leg& leg = body_.leg(side);
  const double span = leg_span(leg.thigh_length_m, leg.shank_length_m, knee_flexion_rad);
  return p_W_ankle.z() + std::sqrt(std::max(span * span - horiz2, 1e-4)) - off.z();
}

double PlanBuilder::ready_height() const {
  const Eigen::Quaterniond q = rpy(heading_, 0.0, 0.0);
  const SoleProfile sole_l = make_sole(body_.leg(Side::left).foot);
  const SoleProfile sole_r = make_sole(body_.leg(Side::right).foot);
  const double zl = hip_height_for_knee(Side::left, foot_on_ground(footprint_[0], 0.0, sole_l).p_W_ankle,
                                        root_xy_, q, settled_ ? kReadyKnee : 0.0);
  const double zr = hip_height_for_knee(Side::right, foot_on_ground(footprint_[1], 0.0, sole_r).p_W_ankle,
                                        root_xy_, q, settled_ ? kReadyKnee : 0.0);
  if (lifted_) return *lifted_ == Side::left ? zr : zl;
  return std::min(zl, zr);
}

void PlanBuilder::stand(double duration_s) {
  add_phase(t_, Phase::stand);
  t_ += duration_s;
  add_rest_knots(t_);
}

void PlanBuilder::settle(double duration_s) {
  if (settled_) return;
  const double upright = ready_height();
  settled_ = true;
  const double ready = ready_height();
  plan_.settle_begin_s = t_;
  plan_.settle_end_s = t_ + duration_s;
  plan_.settle_drop_m = upright - ready;
  add_phase(t_, Phase::stand);
  t_ += duration_s;
  add_rest_knots(t_);
}

void PlanBuilder::stand_with_sway(double duration_s) {
  add_phase(t_, Phase::stand);
  add_rest_knots(t_);
  std::normal_distribution<double> n(0.0, 0.003);
  const Eigen::Vector2d c = root_xy_;
  std::vector<Knot> kx{{t_, c.x()}}, ky{{t_, c.y()}};
  const int n_knots = static_cast<int>(duration_s / 0.8);
  for (int i = 1; i < n_knots; ++i) {
    kx.push_back({t_ + 0.8 * i, c.x() + n(rng_)});
    ky.push_back({t_ + 0.8 * i, c.y() + n(rng_)});
  }
  kx.push_back({t_ + duration_s, c.x()});
  ky.push_back({t_ + duration_s, c.y()});
  for (const Knot& k : fill_derivatives(kx)) add_if_after(plan_.root_x, k);
  for (const Knot& k : fill_derivatives(ky)) add_if_after(plan_.root_y, k);
  t_ += duration_s;
  add_rest_knots(t_);
}

void PlanBuilder::walk_straight(double distance_m, const WalkParams& params) {
  double dir = 0.0;
  switch (params.direction) {
    case WalkDirection::forward: dir = 0.0; break;
    case WalkDirection::backward: dir = kPi; break;
    case WalkDirection::left: dir = 0.5 * kPi; break;
    case WalkDirection::right: dir = -0.5 * kPi; break;
  }
  Path path(root_xy_, heading_ + dir);
  path.line(distance_m);
  walk(path, params);
}

void PlanBuilder::walk(const Path& path, const WalkParams& P) { walk_impl(path, P, false, RunParams{}); }

void PlanBuilder::run_straight(double distance_m, const RunParams& R) {
  Path path(root_xy_, heading_);
  path.line(distance_m);
  WalkParams P;
  P.cadence_steps_per_s = R.cadence_steps_per_s;
  P.step_length_m = R.speed_mps / R.cadence_steps_per_s;
  P.heel_strike_deg = 8.0;
  P.toe_off_deg = 35.0;
  P.clearance_m = 0.22;
  P.sway_m = 0.0;
  walk_impl(path, P, true, R);
}

void PlanBuilder::walk_impl(const Path& path, const WalkParams& P, bool running, const RunParams& R) {
  if (!settled_) settle();
  add_rest_knots(t_);
  const double L = path.length();
  if (!(L > 0.0)) throw std::invalid_argument("walk: the path must be longer than 0 m");
  const bool sideways = P.direction == WalkDirection::left || P.direction == WalkDirection::right;
  const bool backward = P.direction == WalkDirection::backward;
  double dir_angle = 0.0;
  if (backward) dir_angle = kPi;
  if (P.direction == WalkDirection::left) dir_angle = 0.5 * kPi;
  if (P.direction == WalkDirection::right) dir_angle = -0.5 * kPi;
  auto body_heading = [&](double u) { return path.heading(u) - dir_angle; };
  auto body_left = [&](double u) {
    const double h = body_heading(u);
    return Eigen::Vector2d(-std::sin(h), std::cos(h));
  };
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double s_nom = P.step_length_m;
  const double tau_nom = 1.0 / P.cadence_steps_per_s;

  // --- Steps: which foot, where along the path, when. ---
  struct Step {
    Side side;
    double u;     // footprint position along the path
    double t_hs;  // heel strike
    double tau;   // duration until the next step's heel strike
  };
  std::vector<Step> steps;
  Side first = Side::left;
  if (sideways) {
    first = P.direction == WalkDirection::left ? Side::left : Side::right;
  } else {
    first = std::bernoulli_distribution(0.5)(rng_) ? Side::left : Side::right;
  }
  std::vector<double> us;
  if (sideways) {
    const int m = std::max(1, static_cast<int>(std::lround(L / s_nom)));
    std::vector<double> inc(static_cast<std::size_t>(m));
    double sum = 0.0;
    for (double& x : inc) sum += (x = std::max(0.3, 1.0 + P.step_length_sd * gauss(rng_)));
    double u = 0.0;
    for (double x : inc) {
      u += x * L / sum;
      us.push_back(u);  // lead foot steps out
      us.push_back(u);  // trailing foot closes
    }
    us.back() = L;
    us[us.size() - 2] = L;
  } else {
    const double u1 = std::min(0.6 * s_nom, L);
    us.push_back(u1);
    // Running: the steps that speed up and slow down (below) are 2.45 steps short in all; more steps keep the
    // others at the nominal length, so the run keeps its speed once under way.
    const int n = static_cast<int>(std::lround((L - u1) / s_nom + (running ? 2.45 : 0.0)));
    if (n > 0) {
      std::vector<double> inc(static_cast<std::size_t>(n));
      double sum = 0.0;
      for (std::size_t j = 0; j < inc.size(); ++j) {
        double x = std::max(0.3, 1.0 + P.step_length_sd * gauss(rng_));
        if (running) {  // accelerate over a few steps, and slow down over a few at the end
          const double from_end = static_cast<double>(inc.size() - 1 - j);
          x *= std::min({1.0, 0.45 + 0.2 * static_cast<double>(j), 0.35 + 0.2 * from_end});
        }
        sum += (inc[j] = x);
      }
      double u = u1;
      for (double x : inc) us.push_back(u += x * (L - u1) / sum);
      us.back() = L;
    } else {
      us.back() = L;
    }
    us.push_back(L);  // the closing step: the other foot beside
  }
  const std::size_t N = us.size();
  const double duty = running ? R.duty : 0.62;  // stance fraction of a stride
  const double ds = 2.0 * duty - 1.0;           // double support after a heel strike, in step durations (< 0: flight)
  // Running: a (ballistic) flight before every heel strike but the first, the last and the one before it, which
  // keep a short double support (starting from and coming to a stand). The speed changes only in stance.
  auto flight_step = [&](std::size_t k) { return running && k >= 1 && k + 2 < N; };
  auto ds_of = [&](std::size_t k) { return running && !flight_step(k) ? 0.1 : ds; };
  const double t_w = t_;
  const double first_to = t_w + 0.35;
  const double swing_nom = (2.0 - 2.0 * duty) * tau_nom;
  double t = first_to + swing_nom;
  for (std::size_t k = 0; k < N; ++k) {
    const Side side = (k % 2 == 0) ? first : other(first);
    double tau = tau_nom * std::clamp(1.0 + P.step_time_sd * gauss(rng_), 0.8, 1.2);
    steps.push_back({side, us[k], t, tau});
    t += tau;
  }
  const double t_end = steps.back().t_hs + 0.9;

  // --- The root along the path, the gait phase and the oscillations of the pelvis. ---
  const double c_lead = (sideways || backward) ? 0.0 : 0.05 * s_nom;
  std::vector<Knot> ku{{t_w, 0.0}};
  double u_prev_fp = 0.0;
  for (std::size_t k = 0; k < N; ++k) {
    double u = 0.5 * (steps[k].u + u_prev_fp) + c_lead;
    // Running: the foot lands about 0.3 m ahead of the root and is below it at mid-stance.
    if (running && k >= 1) u = std::max(u, steps[k].u - 0.2);
    if (k + 1 == N) u = L - 0.12 * s_nom;
    u_prev_fp = steps[k].u;
    ku.push_back({steps[k].t_hs, u});
  }
  ku.push_back({t_end, L});
  Track U;
  if (running) {
    // Constant speed through the flight phases: the root is ballistic there.
    const std::vector<Knot> filled = fill_derivatives(ku);
    for (std::size_t i = 0; i < filled.size(); ++i) {
      Knot k = filled[i];
      if (i >= 1 && i <= N) {
        const Step& st = steps[i - 1];
        k.a = 0.0;
        if (flight_step(i - 1)) {
          const double t_flight = -ds_of(i - 1) * st.tau;
          U.add(st.t_hs - t_flight, k.x - k.v * t_flight, k.v, 0.0);
        }
      }
      U.add(k);
    }
  } else {
    for (const Knot& k : fill_derivatives(ku)) U.add(k);
  }
  std::vector<Knot> kphi;
  for (std::size_t k = 0; k < N; ++k) kphi.push_back({steps[k].t_hs, static_cast<double>(k + 1)});
  Track Phi;
  for (const Knot& k : fill_derivatives(kphi, 1.0 / steps.front().tau, 0.0, 1.0 / steps.back().tau, 0.0)) Phi.add(k);
  const double env_in_end = steps[std::min<std::size_t>(1, N - 1)].t_hs;
  const double env_out_begin = steps[N >= 2 ? N - 2 : 0].t_hs;
  auto env = [&](double tt) {
    return smoothstep5((tt - t_w) / (env_in_end - t_w)) * (1.0 - smoothstep5((tt - env_out_begin) / (t_end - env_out_begin)));
  };
  const double s_first = first == Side::left ? 1.0 : -1.0;
  auto root_xy = [&](double tt) {
    const double u = U.value(tt);
    const double phi = Phi.value(tt);
    const double sway = P.sway_m * s_first * std::cos(kPi * (phi - 1.62));
    return Eigen::Vector2d(path.point(u) + env(tt) * sway * body_left(u));
  };
  auto yaw = [&](double tt) {
    const double phi = Phi.value(tt);
    return body_heading(U.value(tt)) - env(tt) * deg(P.pelvis_rotation_deg) * s_first * std::cos(kPi * (phi - 1.0));
  };
  auto pitch = [&](double tt) {
    return env(tt) * deg(P.pelvis_tilt_deg) * std::cos(2.0 * kPi * (Phi.value(tt) - 1.0));
  };
  auto roll = [&](double tt) {
    return env(tt) * deg(P.pelvis_obliquity_deg) * s_first * std::cos(kPi * (Phi.value(tt) - 1.62));
  };

  // --- Footprints and the feet's time lines. ---
  auto footprint_at = [&](double u, Side side) {
    Footprint fp;
    const double sgn = side == Side::left ? 1.0 : -1.0;
    fp.ground_W = path.point(u) + body_left(u) * (sgn * 0.5 * body_.hip_width_m);
    fp.heading_rad = body_heading(u);
    return fp;
  };
  const double a_hs = deg(backward ? -15.0 : (sideways ? 5.0 : P.heel_strike_deg));  // roll at initial contact
  const double a_to = deg(backward ? 15.0 : (sideways ? -15.0 : -P.toe_off_deg));    // roll at toe off
  const double w_hs = backward ? 2.0 : -2.0;  // roll rate at initial contact, rad/s
  const double w_to = backward ? 2.0 : (running ? -8.0 : -4.0);  // roll rate at toe off, rad/s
  // Running: the push-off still accelerates the plantar flexion at toe off, so the foot is whipped upward.
  const double dw_to = running ? -150.0 : 0.0;  // rad/s^2
  // The standing feet: the leg that steps first lifts first.
  std::array<double, 2> to_time{}, ho_time{};
  to_time[index(first)] = first_to;
  ho_time[index(first)] = first_to - 0.25;
  to_time[index(other(first))] = steps[0].t_hs + ds_of(0) * steps[0].tau;
  ho_time[index(other(first))] = steps[0].t_hs - 0.4 * steps[0].tau;
  if (running) ho_time[index(other(first))] = to_time[index(other(first))] - 0.3 * steps[0].tau;
  for (Side side : kSides) {
    FootInterval& iv = plan_.feet[index(side)].back();
    add_if_after(iv.roll, {ho_time[index(side)], 0.0, 0.0, 0.0});
    const double scale = side == first ? 0.7 : 1.0;
    const double T = to_time[index(side)] - ho_time[index(side)];
    iv.roll.add(to_time[index(side)], scale * a_to, monotone_rate(scale * a_to, T, w_to),
                side == first ? 0.0 : dw_to);
  }
  for (std::size_t k = 0; k < N; ++k) {
    const Step& st = steps[k];
    FootInterval iv = stance_interval(st.t_hs, footprint_at(st.u, st.side));
    const double ff = st.t_hs + (running ? 0.1 : 0.2) * st.tau;
    iv.roll.add(st.t_hs, a_hs, monotone_rate(a_hs, ff - st.t_hs, w_hs), 0.0);
    iv.roll.add(ff, 0.0, 0.0, 0.0);
    iv.flat_begin_s = ff;
    iv.flat_end_s = ff;
    if (k + 2 < N) {
      const double to = steps[k + 1].t_hs + ds_of(k + 1) * steps[k + 1].tau;
      const double ho = running ? to - 0.3 * st.tau : steps[k + 1].t_hs - 0.4 * st.tau;
      iv.roll.add(ho, 0.0, 0.0, 0.0);
      iv.roll.add(to, a_to, monotone_rate(a_to, to - ho, w_to), dw_to);
      iv.flat_end_s = ho;
      to_time[index(st.side)] = to;
    }
    // The swing that leads to this stance, from the previous stance of the same foot.
    auto& line = plan_.feet[index(st.side)];
    const FootInterval prev = line.back();
    const SoleProfile sole = make_sole(body_.leg(st.side).foot);
    const double t_to = prev.roll.back().t_s;  // the previous stance's toe off
    const AnkleKinematics a0 = stance_ankle(prev, sole, t_to);
    const AnkleKinematics a1 = stance_ankle(iv, sole, st.t_hs);
    FootInterval sw;
    sw.t_begin_s = t_to;
    sw.mode = FootInterval::Mode::free;
    // Running: the foot is kicked up behind and passes below the hip, twice as fast as the body, with the knee
    // flexed to about 100 degrees.
    const double t_mid = t_to + 0.45 * (st.t_hs - t_to);
    const double u_mid = U.value(t_mid);
    const Eigen::Vector2d fwd(std::cos(body_heading(u_mid)), std::sin(body_heading(u_mid)));
    const Eigen::Vector2d p_mid = root_xy(t_mid) + body_left(u_mid) * ((st.side == Side::left ? 0.5 : -0.5) *
                                                                       body_.hip_width_m) - 0.05 * fwd;
    const Eigen::Vector2d v_mid = 2.0 * U.state(t_mid).v * fwd;
    for (int ax = 0; ax < 3; ++ax) {
      Track& tr = ax == 0 ? sw.x : (ax == 1 ? sw.y : sw.z);
      tr.add(t_to, a0.p[ax], a0.v[ax], a0.a[ax]);
      if (running) tr.add(t_mid, ax < 2 ? p_mid[ax] : 0.32, ax < 2 ? v_mid[ax] : 0.0, 0.0);
      tr.add(st.t_hs, a1.p[ax], a1.v[ax], a1.a[ax]);
    }
    double h0 = prev.footprint.heading_rad, h1 = iv.footprint.heading_rad;
    sw.heading.add(t_to, h0, 0.0, 0.0);
    sw.heading.add(st.t_hs, h1, 0.0, 0.0);
    const Knot r0 = prev.roll.state(t_to), r1 = iv.roll.state(st.t_hs);
    sw.pitch.add(t_to, r0.x, r0.v, r0.a);
    sw.pitch.add(st.t_hs, r1.x, r1.v, r1.a);
    sw.clearance_m = running ? 0.0 : P.clearance_m * (k + 1 == N ? 0.6 : 1.0);
    sw.bump_end_s = st.t_hs;
    sw.bump_early = running;
    line.push_back(sw);
    line.push_back(iv);
  }

  // --- The root height from the knee angles at the gait events. ---
  plan_.duration_s = std::max(plan_.duration_s, t_end);
  auto foot_now = [&](Side side, double tt) { return foot_state(plan_, body_, side, tt); };
  auto height_for = [&](double tt, Side lead, double lead_knee) {
    const Eigen::Vector2d rxy = root_xy(tt);
    const Eigen::Quaterniond q = rpy(yaw(tt), pitch(tt), roll(tt));
    double z = 1e9;
    for (Side side : kSides) {
      const FootState f = foot_now(side, tt);
      const double knee = side == lead ? lead_knee : deg(6.0);
      z = std::min(z, hip_height_for_knee(side, f.p_W_ankle, rxy, q, knee));
    }
    return z;
  };
  const double settle_offset = settled_ ? plan_.settle_drop_m : 0.0;
  const double z_start = plan_.root_z.back().x - settle_offset;
  std::vector<Knot> kz{{t_w, z_start}};
  Track Zrun;
  if (!running) {
    for (std::size_t k = 0; k < N; ++k) {
      const Step& st = steps[k];
      kz.push_back({st.t_hs, height_for(st.t_hs, st.side, deg(6.0))});
      if (k + 1 < N) {
        kz.push_back({st.t_hs + 0.3 * st.tau, height_for(st.t_hs + 0.3 * st.tau, st.side, deg(16.0))});
        kz.push_back({st.t_hs + 0.75 * st.tau, height_for(st.t_hs + 0.75 * st.tau, st.side, deg(8.0))});
      }
    }
  }
  // The end: the ready stance over the final footprints.
  {
    std::array<Footprint, 2> last{};
    for (const Step& st : steps) last[index(st.side)] = footprint_at(st.u, st.side);
    const Eigen::Vector2d end_xy = path.point(L);
    const Eigen::Quaterniond q = rpy(body_heading(L), 0.0, 0.0);
    double z = 1e9;
    for (Side side : kSides) {
      const SoleProfile sole = make_sole(body_.leg(side).foot);
      z = std::min(z, hip_height_for_knee(side, foot_on_ground(last[index(side)], 0.0, sole).p_W_ankle, end_xy, q,
                                          kReadyKnee));
    }
    kz.push_back({t_end, z});
    footprint_ = last;
  }
  // Flight knots (acceleration exactly -g) keep their derivatives; the others get theirs from their neighbours.
  auto is_flight = [](const Knot& k) { return k.a == -kGravity_mps2; };
  std::vector<std::size_t> flight_steps;  // the step whose heel strike ends each flight
  auto fill_z = [&](const std::vector<Knot>& kk) {
    std::vector<Knot> filled = fill_derivatives(kk);
    for (std::size_t i = 1; i + 1 < kk.size(); ++i) {
      if (is_flight(kk[i])) filled[i] = kk[i];
    }
    return filled;
  };
  if (running) {
    // Ballistic flight between toe off and the next heel strike; lowest at mid-stance.
    std::vector<Knot> kr{{t_w, z_start, 0.0, 0.0}};
    for (std::size_t k = 0; k + 1 < N; ++k) {
      const Step& st = steps[k];
      const double to_prev = st.t_hs + ds_of(k) * st.tau;  // the previous foot's toe off (before this strike)
      const double t_flight = -ds_of(k) * st.tau;
      const double z_hs = height_for(st.t_hs, st.side, deg(26.0));
      const double z_mid = height_for(st.t_hs + 0.35 * st.tau, st.side, deg(45.0));
      if (flight_step(k) && to_prev > kr.back().t_s + 0.02) {
        const double v_up = 0.5 * kGravity_mps2 * t_flight;
        kr.push_back({to_prev, z_hs, v_up, -kGravity_mps2});
        kr.push_back({st.t_hs, z_hs, -v_up, -kGravity_mps2});
        flight_steps.push_back(k);
      } else {
        kr.push_back({st.t_hs, z_hs, 0.0, 0.0});
      }
      kr.push_back({st.t_hs + 0.35 * st.tau, z_mid, 0.0, 0.0});
    }
    kr.push_back({steps.back().t_hs, height_for(steps.back().t_hs, steps.back().side, deg(10.0)), 0.0, 0.0});
    kr.push_back(kz.back());
    kz = kr;
  }
  // The flight windows (kz[i], kz[i + 1]): in time order, and fixed from here on (only their heights change).
  struct FlightWindow {
    std::size_t i;
    double begin_s, end_s;
  };
  std::vector<FlightWindow> windows;
  for (std::size_t i = 0; i + 1 < kz.size(); ++i) {
    if (is_flight(kz[i]) && is_flight(kz[i + 1])) windows.push_back({i, kz[i].t_s, kz[i + 1].t_s});
  }
  // Running: the body is lowest at mid-stance (the legs absorb, then push): each stance knot between two flights
  // stays 4 cm below them (again whenever a flight is lowered). Lowering never over-stretches a leg.
  // Consecutive flights also differ by at most 3 cm in height (a runner does not bob by more from step to step).
  auto lowest_at_mid_stance = [&] {
    if (!running) return;
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t j = 0; j < windows.size(); ++j) {
        double cap = 1e9;
        if (j > 0) cap = std::min(cap, kz[windows[j - 1].i].x + 0.03);
        if (j + 1 < windows.size()) cap = std::min(cap, kz[windows[j + 1].i].x + 0.03);
        const std::size_t f = windows[j].i;
        if (kz[f].x > cap) {
          kz[f].x = cap;
          kz[f + 1].x = cap;
        }
      }
    }
    for (std::size_t i = 1; i + 1 < kz.size(); ++i) {
      if (is_flight(kz[i])) continue;
      if (is_flight(kz[i - 1]) && is_flight(kz[i + 1])) {
        kz[i].x = std::min(kz[i].x, std::min(kz[i - 1].x, kz[i + 1].x) - 0.04);
      } else if (!windows.empty()) {
        // Starting and stopping steps: no higher than the nearest flight allows.
        double nearest = 1e9, z_near = 0.0;
        for (const FlightWindow& w : windows) {
          const std::size_t f = w.i;
          const double d = std::min(std::abs(kz[f].t_s - kz[i].t_s), std::abs(kz[f + 1].t_s - kz[i].t_s));
          if (d < nearest) {
            nearest = d;
            z_near = kz[f].x;
          }
        }
        kz[i].x = std::min(kz[i].x, z_near + 0.03);
      }
    }
  };
  lowest_at_mid_stance();
  {
    // The knots keep the stance knee at its targets; between them the spline may still straighten a leg past
    // what it can reach (terminal swing, the first push-off). There the root is lowered by smooth dents
    // (1 - u^2)^3 of up to 0.15 s half-width: C2, and gentle (a centimetre's dent accelerates by ~2 m/s^2). A
    // flight is lowered as a whole instead, and no dent reaches into one, so flights stay ballistic.
    auto z_max = [&](double tt) {
      const Eigen::Vector2d rxy = root_xy(tt);
      const Eigen::Quaterniond q = rpy(yaw(tt), pitch(tt), roll(tt));
      double z = 1e9;
      for (Side side : kSides) {
        z = std::min(z, hip_height_for_knee(side, foot_now(side, tt).p_W_ankle, rxy, q, deg(4.0)));
      }
      return z;
    };
    Dents dents(t_w);
    // The window with begin - margin <= tt <= end + margin (strict: < and <), if any: the first that ends at or
    // after tt - margin, where it has begun (no later one has).
    auto window_near = [&](double tt, double margin, bool strict) -> const FlightWindow* {
      const auto it = std::partition_point(windows.begin(), windows.end(), [&](const FlightWindow& w) {
        return strict ? !(tt < w.end_s + margin) : !(tt <= w.end_s + margin);
      });
      if (it == windows.end()) return nullptr;
      return (strict ? tt > it->begin_s - margin : tt >= it->begin_s - margin) ? &*it : nullptr;
    };
    // The room a dent at tt has before a flight or the ends.
    auto room = [&](double tt) {
      double r = std::min(tt - t_w, t_end - tt);
      const auto after = std::partition_point(windows.begin(), windows.end(),
                                              [&](const FlightWindow& w) { return !(tt < w.begin_s); });
      if (after != windows.end()) r = std::min(r, after->begin_s - tt);
      const auto before = std::partition_point(windows.begin(), windows.end(),
                                               [&](const FlightWindow& w) { return tt > w.end_s; });
      if (before != windows.begin()) r = std::min(r, tt - std::prev(before)->end_s);
      return r;
    };
    auto flight_at = [&](double tt) -> std::optional<std::size_t> {
      if (const FlightWindow* w = window_near(tt, 0.03, false)) return w->i;
      return std::nullopt;
    };
    Track Z;
    auto rebuild = [&] {
      Z = Track();
      for (const Knot& k : fill_z(kz)) Z.add(k);
    };
    rebuild();
    // The reach limit depends on the feet and the root's horizontal path and turn only, which the repair leaves
    // alone: evaluated once on the scan's grid (the dearest part of planning), not once per iteration.
    std::vector<std::pair<double, double>> grid;  // (t, z_max(t))
    for (double tt = t_w; tt <= t_end; tt += 0.005) grid.emplace_back(tt, z_max(tt));
    for (int iter = 0; iter < 60; ++iter) {
      std::vector<std::pair<double, double>> fixes;  // (time, violation) of the worst point of each region
      double worst = 0.0, t_worst = 0.0;
      for (const auto& [tt, z_limit] : grid) {
        const double v = Z.value(tt) - dents.sum(tt) - z_limit;
        if (v > 0.0) {
          if (v > worst) {
            worst = v;
            t_worst = tt;
          }
        } else if (worst > 0.0) {
          fixes.emplace_back(t_worst, worst);
          worst = 0.0;
        }
      }
      if (worst > 0.0) fixes.emplace_back(t_worst, worst);
      if (fixes.empty()) break;
      bool knots_changed = false;
      for (const auto& [tf, viol] : fixes) {
        const auto fl = flight_at(tf);
        const double r = room(tf);
        if (fl || r < 0.04) {
          // In or next to a flight: lower the flight itself (it stays a parabola of the same duration).
          std::size_t i = fl ? *fl : 0;
          if (!fl) {
            double best = 1e9;
            for (const FlightWindow& w : windows) {
              const double d = std::min(std::abs(tf - w.begin_s), std::abs(tf - w.end_s));
              if (d < best) {
                best = d;
                i = w.i;
              }
            }
            if (best > 0.1) {
              dents.add(tf, std::max(0.02, r), viol + 0.002);  // at the walk's ends: a narrow dent
              continue;
            }
          }
          kz[i].x -= viol + 0.002;
          kz[i + 1].x -= viol + 0.002;
          knots_changed = true;
        } else {
          dents.add(tf, std::min(0.15, r), viol + 0.002);
        }
      }
      if (knots_changed) {
        lowest_at_mid_stance();
        rebuild();
      }
    }
    kz = fill_z(kz);
    // Into the plan: samples of spline minus dents, and every flight by its two exact end knots.
    auto z_total = [&](double tt) { return Z.value(tt) - dents.sum(tt) + settle_offset; };
    std::vector<Knot> out;
    for (double tt = t_w + kKnotStep; tt < t_end - 0.5 * kKnotStep; tt += kKnotStep) {
      if (!window_near(tt, 0.01, true)) out.push_back(sample_knot(z_total, tt));
    }
    for (const Knot& k : kz) {
      if (is_flight(k)) out.push_back({k.t_s, k.x + settle_offset, k.v, k.a});
    }
    std::sort(out.begin(), out.end(), [](const Knot& x, const Knot& y) { return x.t_s < y.t_s; });
    for (const Knot& k : out) add_if_after(plan_.root_z, k);
    plan_.root_z.add(kz.back().t_s, kz.back().x + settle_offset, 0.0, 0.0);
  }
  for (double tt = t_w + kKnotStep; tt < t_end - 0.5 * kKnotStep; tt += kKnotStep) {
    add_if_after(plan_.root_x, sample_knot([&](double x) { return root_xy(x).x(); }, tt));
    add_if_after(plan_.root_y, sample_knot([&](double x) { return root_xy(x).y(); }, tt));
    add_if_after(plan_.pelvis_yaw, sample_knot(yaw, tt));
    add_if_after(plan_.pelvis_pitch, sample_knot(pitch, tt));
    add_if_after(plan_.pelvis_roll, sample_knot(roll, tt));
  }
  const Eigen::Vector2d end_xy = path.point(L);
  plan_.root_x.add(t_end, end_xy.x(), 0.0, 0.0);
  plan_.root_y.add(t_end, end_xy.y(), 0.0, 0.0);
  plan_.pelvis_yaw.add(t_end, body_heading(L), 0.0, 0.0);
  plan_.pelvis_pitch.add(t_end, 0.0, 0.0, 0.0);
  plan_.pelvis_roll.add(t_end, 0.0, 0.0, 0.0);

  add_phase(t_w, Phase::walk);
  if (!flight_steps.empty()) {
    // Running from the heel strike before the first flight to the one after the stance that follows the last:
    // single supports alternating with flights. The first and last steps (double supports) are walking.
    add_phase(steps[flight_steps.front() - 1].t_hs, Phase::run);
    add_phase(steps[std::min(flight_steps.back() + 1, N - 1)].t_hs, Phase::walk);
  }
  add_phase(t_end, Phase::stand);
  t_ = t_end;
  root_xy_ = end_xy;
  heading_ = body_heading(L);
}

void PlanBuilder::jump(const JumpParams& J) {
  if (!settled_) settle();
  add_rest_knots(t_);
  const double g = kGravity_mps2;
  const Eigen::Vector2d f(std::cos(heading_), std::sin(heading_));
  const Eigen::Quaterniond q_level = rpy(heading_, 0.0, 0.0);
  const double vh = J.forward_speed_mps, vz = J.takeoff_speed_mps;
  const double z_r = ready_height();
  const Eigen::Vector2d x0 = root_xy_;
  const double t0 = t_;
  const double t1 = t0 + J.countermovement_s;
  constexpr double w_to = -8.0;  // plantar flexion rate at take-off, rad/s
  const double roll_to = deg(-35.0), roll_td = deg(-25.0);
  // Heel off late enough that the roll reaches take-off monotonically (see monotone_rate).
  const double t_ho_offset = 2.3 * std::abs(roll_to / w_to);
  const double lean = vh > 0 ? -1.0 : (vh < 0 ? 1.0 : 0.0);
  const double o1 = 0.05 * lean * std::min(1.0, std::abs(vh));
  const double o2 = 0.12 * vh;

  std::array<SoleProfile, 2> sole{make_sole(body_.leg(Side::left).foot), make_sole(body_.leg(Side::right).foot)};
  double z_to = 1e9;
  for (Side side : kSides) {
    if (side == lifted_) continue;
    const Eigen::Vector3d ankle = foot_on_ground(footprint_[index(side)], roll_to, sole[index(side)]).p_W_ankle;
    z_to = std::min(z_to, hip_height_for_knee(side, ankle, x0 + o2 * f, q_level, deg(35.0)));
  }
  const double z1 = z_r - J.countermovement_m;
  const double t2 = t1 + std::max(0.18, 1.9 * (z_to - z1) / vz);
  // Landing: the feet touch down ahead of the root by `ahead` (forward jumps reach out with the legs).
  const double z_bottom = z_r - J.landing_depth_m;
  double ahead = 0.15 * vh;
  double z_td = 0.0, t_abs = 0.2;
  // Each foot's landing footprint relative to its take-off one: d_land along the heading, feet_apart_m outward.
  const Eigen::Vector2d left_dir(-f.y(), f.x());
  auto apart = [&](Side side) { return (side == Side::left ? 1.0 : -1.0) * J.feet_apart_m * left_dir; };
  for (int iter = 0; iter < 3; ++iter) {
    z_td = 1e9;
    for (Side side : kSides) {
      if (side == lifted_) continue;
      Footprint fp = footprint_[index(side)];  // translation along the heading does not change the geometry
      fp.ground_W += apart(side);
      const Eigen::Vector3d ankle = foot_on_ground(fp, roll_td, sole[index(side)]).p_W_ankle;
      z_td = std::min(z_td, hip_height_for_knee(side, ankle, x0 - ahead * f, q_level, deg(45.0)));
    }
    const double tf_guess = (vz + std::sqrt(vz * vz + 2.0 * g * (z_to - z_td))) / g;
    const double v_td = vz - g * tf_guess;
    t_abs = std::max(0.15, 1.8 * (z_td - z_bottom) / std::abs(v_td));
    ahead = 0.6 * vh * t_abs + 0.03 * vh;
  }
  const double tau_f = (vz + std::sqrt(vz * vz + 2.0 * g * (z_to - z_td))) / g;
  const double v_td = vz - g * tau_f;
  const double t3 = t2 + tau_f;
  const double t4 = t3 + t_abs;
  const double t5 = t4 + J.recovery_s;
  const double x_td = o2 + vh * tau_f;
  const double d_land = x_td + ahead;
  // The ready stance over the landing footprints (lower than before when the feet land further apart).
  double z_end = z_r;
  if (J.feet_apart_m != 0.0) {
    const auto saved_fp = footprint_;
    const Eigen::Vector2d saved_xy = root_xy_;
    for (Side side : kSides) footprint_[index(side)].ground_W += d_land * f + apart(side);  // (not one-legged)
    root_xy_ = x0 + d_land * f;
    z_end = ready_height();
    footprint_ = saved_fp;
    root_xy_ = saved_xy;
  }

  // Root.
  auto add_xy = [&](double tt, double along, double v_along, double a_along) {
    const Eigen::Vector2d p = x0 + along * f;
    plan_.root_x.add(tt, p.x(), v_along * f.x(), a_along * f.x());
    plan_.root_y.add(tt, p.y(), v_along * f.y(), a_along * f.y());
  };
  add_xy(t1, o1, 0.0, 0.0);
  add_xy(t2, o2, vh, 0.0);
  add_xy(t3, x_td, vh, 0.0);
  add_xy(t4, x_td + 0.55 * vh * t_abs, 0.1 * vh, 0.0);
  add_xy(t5, d_land, 0.0, 0.0);
  const double so = settled_ ? plan_.settle_drop_m : 0.0;
  plan_.root_z.add(t1, z1 + so, 0.0, 12.0);
  plan_.root_z.add(t2, z_to + so, vz, -g);
  plan_.root_z.add(t3, z_td + so, v_td, -g);
  plan_.root_z.add(t4, z_bottom + so, 0.0, 6.0);
  plan_.root_z.add(t5, z_end + so, 0.0, 0.0);
  plan_.pelvis_pitch.add(t1, 0.30, 0.0, 0.0);
  plan_.pelvis_pitch.add(t2, 0.02, 0.0, 0.0);
  plan_.pelvis_pitch.add(t3, 0.02, 0.0, 0.0);
  plan_.pelvis_pitch.add(t4, 0.25, 0.0, 0.0);
  plan_.pelvis_pitch.add(t5, 0.0, 0.0, 0.0);
  add_rest_knots(t5);

  // Feet: push off onto the forefoot, fly relative to the root, land forefoot first. At take-off and touch-down
  // the foot's roll rate is chosen so that the hip-ankle distance is momentarily constant (the leg has finished
  // extending, the foot is whipped off the ground by the plantar flexion) and its roll acceleration so that the
  // leg starts to shorten: a C2 hand-over to the flight that never over-stretches the leg.
  const Eigen::Vector3d a_root(0.0, 0.0, -g);
  const Eigen::Vector3d root_to(x0.x() + o2 * f.x(), x0.y() + o2 * f.y(), z_to);
  const Eigen::Vector3d root_td(x0.x() + x_td * f.x(), x0.y() + x_td * f.y(), z_td);
  const Eigen::Vector3d v_root_to(vh * f.x(), vh * f.y(), vz), v_root_td(vh * f.x(), vh * f.y(), v_td);
  for (Side side : kSides) {
    auto& line = plan_.feet[index(side)];
    if (side == lifted_) {  // held up, relative to the root: it comes along
      footprint_[index(side)].ground_W += d_land * f;
      continue;
    }
    FootInterval& takeoff = line.back();
    Footprint fp_land = footprint_[index(side)];
    fp_land.ground_W += d_land * f + apart(side);
    const Eigen::Vector3d off = q_level * hip_in_pelvis(body_, side);
    const SoleProfile& so_ = sole[index(side)];
    add_if_after(takeoff.roll, {t2 - t_ho_offset, 0.0, 0.0, 0.0});
    takeoff.roll.add(t2, roll_to, w_to, 0.0);
    const FootInterval to_iv = takeoff;
    // Touch-down on the forefoot, the heel dropping at 7 rad/s.
    FootInterval land = stance_interval(t3, fp_land);
    constexpr double w_td = 7.0;
    land.roll.add(t3, roll_td, w_td, 0.0);
    land.roll.add(t3 + 2.2 * std::abs(roll_td) / w_td, 0.0, 0.0, 0.0);
    const AnkleKinematics a_to = stance_ankle(to_iv, so_, t2);
    const AnkleKinematics a_td = stance_ankle(land, so_, t3);
    const Eigen::Vector3d rel_to = a_to.p - root_to, rel_td = a_td.p - root_td;
    const Eigen::Vector3d relv_to = a_to.v - v_root_to, relv_td = a_td.v - v_root_td;
    // A zero-velocity touch-down means the feet are pulled up (the legs shorten) just before it, while the body
    // still falls; the legs come from nearly straight (8 degrees) into that, over the time the shortening at
    // touch-down speed needs.
    const Eigen::Vector3d hip_td = root_td + off;
    const Eigen::Vector3d u_leg = (a_td.p - hip_td).normalized();
    const double shorten = std::min(-0.3, relv_td.dot(u_leg));  // m/s, < 0
    const Leg& leg = body_.leg(side);
    const double room = leg_span(leg.thigh_length_m, leg.shank_length_m, deg(8.0)) - (a_td.p - hip_td).norm();
    const double t_pre = std::clamp(2.0 * room / -shorten, 0.02, 0.3 * tau_f);
    const Eigen::Vector3d rel_pre = rel_td - 0.5 * t_pre * relv_td;
    // At take-off the leg is still extending; it straightens (to 6 degrees) and stops within the room left,
    // yanking the foot off the ground: the take-off spike of real foot sensors.
    const Eigen::Vector3d hip_to = root_to + off;
    const Eigen::Vector3d u_to = (a_to.p - hip_to).normalized();
    const double extend = std::max(0.3, relv_to.dot(u_to));  // m/s, > 0
    const double room_to = leg_span(leg.thigh_length_m, leg.shank_length_m, deg(6.0)) - (a_to.p - hip_to).norm();
    const double t_ext = std::clamp(2.0 * room_to / extend, 0.015, 0.2 * tau_f);
    const Eigen::Vector3d rel_ext = rel_to + 0.5 * t_ext * relv_to;
    Eigen::Vector3d rel_mid = 0.5 * (rel_ext + rel_pre);
    rel_mid.z() += 0.06;
    const double tm0 = t2 + t_ext, tm3 = t3 - t_pre;
    double tm1 = tm0 + 0.25 * tau_f, tm2 = tm3 - 0.25 * tau_f;
    if (tm2 - tm1 < 0.01 * tau_f) {  // short flights: the extension and the pull-up take half of it
      tm1 = tm0 + (tm3 - tm0) / 3.0;
      tm2 = tm3 - (tm3 - tm0) / 3.0;
    }
    FootInterval fl;
    fl.t_begin_s = t2;
    fl.mode = FootInterval::Mode::free;
    fl.relative_to_root = true;
    for (int ax = 0; ax < 3; ++ax) {
      Track& tr = ax == 0 ? fl.x : (ax == 1 ? fl.y : fl.z);
      tr.add(t2, rel_to[ax], relv_to[ax], (a_to.a - a_root)[ax]);
      tr.add(tm0, rel_ext[ax], 0.0, 0.0);
      tr.add(tm1, rel_mid[ax], 0.0, 0.0);
      tr.add(tm2, rel_mid[ax], 0.0, 0.0);
      tr.add(tm3, rel_pre[ax], 0.0, 0.0);
      tr.add(t3, rel_td[ax], relv_td[ax], (a_td.a - a_root)[ax]);
    }
    fl.heading = Track(footprint_[index(side)].heading_rad);
    const Knot r0 = to_iv.roll.state(t2), r1 = land.roll.state(t3);
    (void)r1;
    fl.pitch.add(t2, r0.x, r0.v, r0.a);
    fl.pitch.add(tm0, r0.x + 0.5 * t_ext * r0.v, 0.0, 0.0);
    fl.pitch.add(tm1, deg(-20.0), 0.0, 0.0);
    fl.pitch.add(tm2, deg(-20.0), 0.0, 0.0);
    fl.pitch.add(tm3, r1.x, 0.0, 0.0);
    fl.pitch.add(t3, r1.x, r1.v, r1.a);
    line.push_back(fl);
    line.push_back(land);
    footprint_[index(side)] = fp_land;
  }
  add_phase(t0, Phase::jump);
  add_phase(t2, Phase::flight);
  add_phase(t3, Phase::landing);
  add_phase(t5, Phase::stand);
  plan_.duration_s = std::max(plan_.duration_s, t5);
  t_ = t5;
  root_xy_ = x0 + d_land * f;
}

void PlanBuilder::squat(double depth_m, double down_s, double up_s) {
  if (!settled_) settle();
  add_rest_knots(t_);
  const double t0 = t_, t1 = t0 + down_s, t2 = t1 + up_s;
  const Eigen::Vector2d f(std::cos(heading_), std::sin(heading_));
  const double so = settled_ ? plan_.settle_drop_m : 0.0;
  const double z_r = ready_height();
  const double back = -0.3 * depth_m;
  plan_.root_x.add(t1, root_xy_.x() + back * f.x(), 0.0, 0.0);
  plan_.root_y.add(t1, root_xy_.y() + back * f.y(), 0.0, 0.0);
  // A quick turn at the bottom: the upward acceleration there is what makes a squat look like a push-off.
  plan_.root_z.add(t1, z_r - depth_m + so, 0.0, 9.0);
  plan_.pelvis_pitch.add(t1, 0.55, 0.0, 0.0);
  plan_.root_x.add(t2, root_xy_.x(), 0.0, 0.0);
  plan_.root_y.add(t2, root_xy_.y(), 0.0, 0.0);
  plan_.root_z.add(t2, z_r + so, 0.0, 0.0);
  plan_.pelvis_pitch.add(t2, 0.0, 0.0, 0.0);
  add_rest_knots(t2);
  add_phase(t0, Phase::squat);
  add_phase(t2, Phase::stand);
  plan_.duration_s = std::max(plan_.duration_s, t2);
  t_ = t2;
}

void PlanBuilder::shift_over(std::optional<Side> stance, double duration_s) {
  const Eigen::Vector2d left_dir(-std::sin(heading_), std::cos(heading_));
  const Eigen::Vector2d centre = 0.5 * (footprint_[0].ground_W + footprint_[1].ground_W);
  add_phase(t_, Phase::stand);
  shift_to(centre + (stance ? (*stance == Side::left ? 0.4 : -0.4) * body_.hip_width_m : 0.0) * left_dir, duration_s);
}

void PlanBuilder::shift_to(const Eigen::Vector2d& root_xy, double duration_s) {
  add_rest_knots(t_);
  root_xy_ = root_xy;
  const double so = settled_ ? plan_.settle_drop_m : 0.0;
  t_ += duration_s;
  plan_.root_x.add(t_, root_xy_.x(), 0.0, 0.0);
  plan_.root_y.add(t_, root_xy_.y(), 0.0, 0.0);
  plan_.root_z.add(t_, ready_height() + so, 0.0, 0.0);
  add_rest_knots(t_);
}

void PlanBuilder::move_free_foot(Side side, const Eigen::Vector3d& rel_end, double pitch_end, double duration_s) {
  add_rest_knots(t_);
  const FootState now = foot_state(plan_, body_, side, t_);
  const Eigen::Vector3d root(plan_.root_x.value(t_), plan_.root_y.value(t_), root_height(plan_, t_));
  FootInterval iv;
  iv.t_begin_s = t_;
  iv.mode = FootInterval::Mode::free;
  iv.relative_to_root = true;
  const Eigen::Vector3d rel0 = now.p_W_ankle - root;
  for (int ax = 0; ax < 3; ++ax) {
    Track& tr = ax == 0 ? iv.x : (ax == 1 ? iv.y : iv.z);
    tr.add(t_, rel0[ax], 0.0, 0.0);
    tr.add(t_ + duration_s, rel_end[ax], 0.0, 0.0);
  }
  iv.heading = Track(footprint_[index(side)].heading_rad);
  const FootInterval& prev = plan_.feet[index(side)].back();
  iv.pitch.add(t_, prev.mode == FootInterval::Mode::free ? prev.pitch.value(t_) : 0.0, 0.0, 0.0);
  iv.pitch.add(t_ + duration_s, pitch_end, 0.0, 0.0);
  plan_.feet[index(side)].push_back(iv);
  t_ += duration_s;
  add_rest_knots(t_);
}

void PlanBuilder::hop_one_leg(Side stance, int count, const JumpParams& params) {
  if (!settled_) settle();
  add_phase(t_, Phase::stand);
  const Side up = other(stance);
  const Eigen::Vector2d f(std::cos(heading_), std::sin(heading_));
  // The pelvis over the standing foot, then the other foot lifted behind with the knee bent.
  shift_over(stance, 0.8);
  const Eigen::Vector3d root(root_xy_.x(), root_xy_.y(), root_height(plan_, t_));
  const SoleProfile sole = make_sole(body_.leg(up).foot);
  const Eigen::Vector3d ground = foot_on_ground(footprint_[index(up)], 0.0, sole).p_W_ankle - root;
  const Eigen::Vector3d held = ground + Eigen::Vector3d(-0.15 * f.x(), -0.15 * f.y(), 0.22);
  move_free_foot(up, held, deg(-20.0), 0.5);
  lifted_ = up;
  for (int i = 0; i < count; ++i) jump(params);
  lifted_.reset();
  // Down beside the standing foot (it came along with the hops), then the pelvis back between the feet.
  const Eigen::Vector2d left_dir(-f.y(), f.x());
  footprint_[index(up)].ground_W =
      footprint_[index(stance)].ground_W + (up == Side::left ? 1.0 : -1.0) * body_.hip_width_m * left_dir;
  const Eigen::Vector3d root_now(plan_.root_x.value(t_), plan_.root_y.value(t_), root_height(plan_, t_));
  move_free_foot(up, foot_on_ground(footprint_[index(up)], 0.0, sole).p_W_ankle - root_now, 0.0, 0.5);
  plan_.feet[index(up)].push_back(stance_interval(t_, footprint_[index(up)]));
  shift_over(std::nullopt, 0.8);
}

void PlanBuilder::skip(int count, const JumpParams& hop, double step_m) {
  if (!settled_) settle();
  const Eigen::Vector2d f(std::cos(heading_), std::sin(heading_));
  const Eigen::Vector2d left_dir(-f.y(), f.x());
  auto root_now = [&] {
    return Eigen::Vector3d(plan_.root_x.value(t_), plan_.root_y.value(t_), root_height(plan_, t_));
  };
  // The pelvis over a foot: 40 % of the hip width out from the centre line, level with the foot along it.
  auto over = [&](Side side) {
    const double in = (side == Side::left ? 0.1 : -0.1) * body_.hip_width_m;
    return Eigen::Vector2d(footprint_[index(side)].ground_W - in * left_dir);
  };
  Side stance = Side::left;
  add_phase(t_, Phase::walk);
  shift_to(over(stance), 0.5);
  for (int i = 0; i < count; ++i) {
    const Side up = other(stance);
    const SoleProfile sole_up = make_sole(body_.leg(up).foot);
    // Lift the other foot, to where hop_one_leg holds it: 15 cm behind and 22 cm above its place beside the
    // stance foot. Then the hop.
    add_phase(t_, Phase::walk);
    auto beside = [&](Side side, Side of) {
      Footprint fp = footprint_[index(of)];
      fp.ground_W += (side == Side::left ? 1.0 : -1.0) * body_.hip_width_m * left_dir;
      return fp;
    };
    const Eigen::Vector3d held = foot_on_ground(beside(up, stance), 0.0, sole_up).p_W_ankle - root_now() +
                                 Eigen::Vector3d(-0.15 * f.x(), -0.15 * f.y(), 0.22);
    move_free_foot(up, held, deg(-20.0), 0.35);
    lifted_ = up;
    jump(hop);
    // The step: the pelvis half-way forward (the held foot comes along), the held foot down step_m ahead of the
    // stance foot, and the pelvis over it.
    add_phase(t_, Phase::walk);
    shift_to(over(stance) + 0.5 * step_m * f, 0.3);
    lifted_.reset();
    footprint_[index(up)] = beside(up, stance);
    footprint_[index(up)].ground_W += step_m * f;
    move_free_foot(up, foot_on_ground(footprint_[index(up)], 0.0, sole_up).p_W_ankle - root_now(), 0.0, 0.3);
    plan_.feet[index(up)].push_back(stance_interval(t_, footprint_[index(up)]));
    stance = up;
    shift_to(over(stance), 0.3);
  }
  // The foot behind steps up beside the other one, and the pelvis goes back between them.
  const Side behind = other(stance);
  const SoleProfile sole_b = make_sole(body_.leg(behind).foot);
  Eigen::Vector3d mid = foot_on_ground(footprint_[index(behind)], 0.0, sole_b).p_W_ankle - root_now();
  Footprint fp_end = footprint_[index(stance)];
  fp_end.ground_W += (behind == Side::left ? 1.0 : -1.0) * body_.hip_width_m * left_dir;
  footprint_[index(behind)] = fp_end;
  const Eigen::Vector3d end = foot_on_ground(footprint_[index(behind)], 0.0, sole_b).p_W_ankle - root_now();
  mid = 0.5 * (mid + end);
  mid.z() += 0.08;
  move_free_foot(behind, mid, deg(-10.0), 0.25);
  move_free_foot(behind, foot_on_ground(footprint_[index(behind)], 0.0, sole_b).p_W_ankle - root_now(), 0.0, 0.25);
  plan_.feet[index(behind)].push_back(stance_interval(t_, footprint_[index(behind)]));
  shift_over(std::nullopt, 0.6);
}

MotionPlan PlanBuilder::finish(double duration_s) {
  if (duration_s > t_) stand(duration_s - t_);
  plan_.duration_s = std::max(duration_s, t_);
  return std::move(plan_);
}

}  // namespace mmocap::sim
