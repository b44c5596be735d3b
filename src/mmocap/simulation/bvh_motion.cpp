#include "mmocap/simulation/bvh_motion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "mmocap/core/error.hpp"
#include "mmocap/io/bvh.hpp"
#include "mmocap/io/bvh_legs.hpp"
#include "mmocap/simulation/plan_builder.hpp"
#include "mmocap/simulation/track.hpp"

namespace mmocap::sim {

namespace {

double ease_integral(double u) {
  // Integral of smoothstep5 over [0, u]: u^6 - 3 u^5 + 2.5 u^4.
  u = std::clamp(u, 0.0, 1.0);
  const double u2 = u * u, u4 = u2 * u2;
  return u4 * (u2 - 3.0 * u + 2.5);
}

// Zero-phase low-pass (second-order Butterworth run forward and backward, ends padded by odd reflection):
// optical marker data carries millimetre jitter, which differentiated twice at 120 Hz would be tens of m/s^2.
std::vector<double> filtfilt_lowpass(const std::vector<double>& x, double cutoff_hz, double rate_hz) {
  const std::size_t n = x.size();
  const std::size_t pad = std::min<std::size_t>(n - 1, 60);
  std::vector<double> y;
  y.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) y.push_back(2.0 * x.front() - x[i]);
  y.insert(y.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= pad; ++i) y.push_back(2.0 * x.back() - x[n - 1 - i]);
  const double K = std::tan(std::numbers::pi * cutoff_hz / rate_hz);
  const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * K + K * K);
  const double b0 = K * K * norm, b1 = 2.0 * b0, b2 = b0;
  const double a1 = 2.0 * (K * K - 1.0) * norm, a2 = (1.0 - std::numbers::sqrt2 * K + K * K) * norm;
  auto pass = [&](std::vector<double>& v) {
    double x1 = v.front(), x2 = v.front(), y1 = v.front(), y2 = v.front();
    for (double& s : v) {
      const double out = b0 * s + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
      x2 = x1;
      x1 = s;
      y2 = y1;
      y1 = out;
      s = out;
    }
  };
  pass(y);
  std::reverse(y.begin(), y.end());
  pass(y);
  std::reverse(y.begin(), y.end());
  return {y.begin() + static_cast<long>(pad), y.begin() + static_cast<long>(pad + n)};
}


// A smooth path that keeps within tol_m of every frame of x and passes through its first frame exactly (the
// truth's origin is the root's first position): x low-passed, then pulled back into the tube of radius tol_m
// around x (radius 0 at the first frame) by repeatedly adding the part that lies outside the tube, smoothed by a
// Gaussian of sigma_frames (a local correction: the tube is only left at a few sharp events, and a correction as
// wide as the low-pass would be undone by the neighbours it disturbs). Frames still outside after the iterations
// are projected onto the tube, so the bound holds by construction.
std::vector<Eigen::Vector3d> smooth_within(const std::vector<Eigen::Vector3d>& x, double cutoff_hz, double rate_hz,
                                           double tol_m, double sigma_frames) {
  const std::size_t n = x.size();
  std::vector<Eigen::Vector3d> y(n);
  for (int ax = 0; ax < 3; ++ax) {
    std::vector<double> v(n);
    for (std::size_t f = 0; f < n; ++f) v[f] = x[f][ax];
    v = filtfilt_lowpass(v, cutoff_hz, rate_hz);
    for (std::size_t f = 0; f < n; ++f) y[f][ax] = v[f];
  }
  const auto half = static_cast<std::ptrdiff_t>(std::ceil(3.0 * sigma_frames));
  std::vector<double> kernel;
  for (std::ptrdiff_t j = -half; j <= half; ++j) {
    const double u = static_cast<double>(j) / sigma_frames;
    kernel.push_back(std::exp(-0.5 * u * u));
  }
  constexpr double kGain = 2.0;  // over-relaxation: a lone excess is corrected in a few iterations
  std::vector<Eigen::Vector3d> excess(n);
  for (int it = 0; it < 200; ++it) {
    bool outside = false;
    for (std::size_t f = 0; f < n; ++f) {
      const Eigen::Vector3d d = x[f] - y[f];
      const double m = d.norm(), tol = f == 0 ? 0.0 : tol_m;
      excess[f] = m > tol ? Eigen::Vector3d((1.0 - tol / m) * d) : Eigen::Vector3d::Zero();
      outside = outside || m > tol + 1e-9;
    }
    if (!outside) break;
    for (std::size_t f = 0; f < n; ++f) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double w = 0.0;
      for (std::ptrdiff_t j = -half; j <= half; ++j) {
        const std::ptrdiff_t g = static_cast<std::ptrdiff_t>(f) + j;
        if (g < 0 || g >= static_cast<std::ptrdiff_t>(n)) continue;
        const double k = kernel[static_cast<std::size_t>(j + half)];
        sum += k * excess[static_cast<std::size_t>(g)];
        w += k;
      }
      y[f] += kGain * sum / w;
    }
  }
  y[0] = x[0];
  for (std::size_t f = 1; f < n; ++f) {
    const Eigen::Vector3d d = x[f] - y[f];
    if (d.norm() > tol_m) y[f] = x[f] - tol_m * d.normalized();
  }
  return y;
}

// Runs of equal flags: interior runs of `false` shorter than min_off frames are filled, then runs of `true`
// shorter than min_on frames are cleared (hysteresis in time: a flag must hold for a real interval).
void enforce_min_runs(std::vector<bool>& flags, std::size_t min_on, std::size_t min_off) {
  auto pass = [&flags](bool value, std::size_t min_len, bool interior_only) {
    const std::size_t n = flags.size();
    std::size_t i = 0;
    while (i < n) {
      if (flags[i] != value) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < n && flags[j] == value) ++j;
      const bool interior = i > 0 && j < n;
      if (j - i < min_len && (interior || !interior_only)) {
        for (std::size_t k = i; k < j; ++k) flags[k] = !value;
      }
      i = j;
    }
  };
  pass(false, min_off, true);
  pass(true, min_on, false);
}

// No turn for any segment: BvhMotion's frames before it has measured the first frame (pose(0) does so).
std::array<Eigen::Quaterniond, kSegmentCount> identity_turns() {
  std::array<Eigen::Quaterniond, kSegmentCount> q;
  q.fill(Eigen::Quaterniond::Identity());
  return q;
}

// The joints the segment frames are made of, per frame, in the aligned world (Z up, floor at 0).
struct Points {
  std::array<Eigen::Vector3d, 2> hip, knee, ankle, toe, toe_end;
  Eigen::Vector3d root = Eigen::Vector3d::Zero();  // hip midpoint
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // the BVH root joint's "up" carried from frame 0
};

class BvhMotion final : public ExternalMotion {
 public:
  BvhMotion(const BvhClip& clip, const BvhAxes& axes, const std::array<BvhLeg, 2>& legs)
      : frame_time_(clip.frame_time_s) {
    const std::size_t nf = clip.frame_count();
    duration_ = clip.time_s(nf - 1);
    // Forward kinematics of every frame, in W axes and metres.
    std::vector<Points> frames(nf);
    std::vector<Eigen::Quaterniond> q_root(nf);
    for (std::size_t f = 0; f < nf; ++f) {
      const std::vector<WorldPose> w = to_world(calc_global_poses(clip, f), axes);
      Points& p = frames[f];
      for (std::size_t s = 0; s < 2; ++s) {
        const BvhLeg& L = legs[s];
        p.hip[s] = w[L.hip].p_W;
        p.knee[s] = w[L.knee].p_W;
        p.ankle[s] = w[L.ankle].p_W;
        p.toe[s] = w[L.ball].p_W;
        p.toe_end[s] = p.toe[s];
        for (std::size_t j = 0; j < clip.joints.size(); ++j) {
          if (clip.joints[j].parent == L.ball && clip.joints[j].end_site) p.toe_end[s] = w[j].p_W;
        }
      }
      q_root[f] = w[0].q_WJ;
    }
    // W: facing X at the first frame (from its hip line), the root's first position above the origin, the
    // lowest toe or ankle of the clip on the floor z = 0.
    const Eigen::Vector3d left0 = frames[0].hip[0] - frames[0].hip[1];
    const double heading = std::atan2(left0.y(), left0.x()) - 0.5 * std::numbers::pi;
    const Eigen::Quaterniond q_align(Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitZ()));
    double floor = 1e9;
    for (const Points& p : frames) {
      for (std::size_t s = 0; s < 2; ++s) floor = std::min({floor, p.toe_end[s].z(), p.ankle[s].z()});
    }
    const Eigen::Vector3d root0 = q_align * (0.5 * (frames[0].hip[0] + frames[0].hip[1]));
    const Eigen::Vector3d offset(-root0.x(), -root0.y(), -floor);
    // The pelvis' up at frame 0 is W's up made perpendicular to the hip line; the root joint carries it.
    const Eigen::Vector3d y0 = (q_align * left0).normalized();
    const Eigen::Vector3d z0 = (Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(y0) * y0).normalized();
    const Eigen::Vector3d up_J = (q_align * q_root[0]).conjugate() * z0;
    for (std::size_t f = 0; f < nf; ++f) {
      Points& p = frames[f];
      for (auto* arr : {&p.hip, &p.knee, &p.ankle, &p.toe, &p.toe_end}) {
        for (auto& v : *arr) v = q_align * v + offset;
      }
      p.up = q_align * q_root[f] * up_J;
    }
    // Single-frame capture glitches (the hip midpoint thrown out and back in one frame): the frame becomes the
    // mean of its neighbours, joint by joint.
    {
      std::vector<Eigen::Vector3d> mid(nf);
      for (std::size_t f = 0; f < nf; ++f) mid[f] = 0.5 * (frames[f].hip[0] + frames[f].hip[1]);
      for (std::size_t f : bvh_glitch_frames(mid, frame_time_)) {
        Points& p = frames[f];
        const Points &a = frames[f - 1], &b = frames[f + 1];
        for (std::size_t s = 0; s < 2; ++s) {
          p.hip[s] = 0.5 * (a.hip[s] + b.hip[s]);
          p.knee[s] = 0.5 * (a.knee[s] + b.knee[s]);
          p.ankle[s] = 0.5 * (a.ankle[s] + b.ankle[s]);
          p.toe[s] = 0.5 * (a.toe[s] + b.toe[s]);
          p.toe_end[s] = 0.5 * (a.toe_end[s] + b.toe_end[s]);
        }
        p.up = (a.up + b.up).normalized();
      }
    }
    // Rigid lengths, from the first frame (the clip's skeleton is rigid: they are the same in every frame).
    for (std::size_t s = 0; s < 2; ++s) {
      thigh_[s] = (frames[0].hip[s] - frames[0].knee[s]).norm();
      shank_[s] = (frames[0].knee[s] - frames[0].ankle[s]).norm();
      foot_[s] = (frames[0].toe[s] - frames[0].ankle[s]).norm();
    }
    hip_width_ = (frames[0].hip[0] - frames[0].hip[1]).norm();
    // Every coordinate low-passed without phase shift, then C2 through every frame.
    const double rate = 1.0 / frame_time_;
    auto track_of = [&](auto get, bool low_pass = true) {
      std::array<Track, 3> tr;
      for (int ax = 0; ax < 3; ++ax) {
        std::vector<double> v(nf);
        for (std::size_t f = 0; f < nf; ++f) v[f] = get(frames[f])[ax];
        if (low_pass) v = filtfilt_lowpass(v, kBvhCutoff_Hz, rate);
        std::vector<Knot> k(nf);
        for (std::size_t f = 0; f < nf; ++f) k[f] = {clip.time_s(f), v[f]};
        // End rates from the first and last differences: the ease-in and ease-out bring them to rest.
        const double v0 = (k[1].x - k[0].x) / frame_time_, v1 = (k[nf - 1].x - k[nf - 2].x) / frame_time_;
        for (const Knot& kk : fill_derivatives(k, v0, 0.0, v1, 0.0)) tr[ax].add(kk);
      }
      return tr;
    };
    // The root (hip midpoint) is the truth the estimators are measured against: it keeps within
    // kBvhRootTolerance_m of the clip's at every frame (smooth_within); the hip line is low-passed like the rest.
    {
      std::vector<Eigen::Vector3d> root(nf);
      for (std::size_t f = 0; f < nf; ++f) root[f] = 0.5 * (frames[f].hip[0] + frames[f].hip[1]);
      root = smooth_within(root, kBvhCutoff_Hz, rate, kBvhRootTolerance_m, kBvhRootCorrection_s * rate);
      for (std::size_t f = 0; f < nf; ++f) frames[f].root = root[f];
    }
    root_ = track_of([](const Points& p) { return p.root; }, false);
    hip_line_ = track_of([](const Points& p) { return Eigen::Vector3d(p.hip[0] - p.hip[1]); });
    for (std::size_t s = 0; s < 2; ++s) {
      knee_[s] = track_of([s](const Points& p) { return p.knee[s]; });
      ankle_[s] = track_of([s](const Points& p) { return p.ankle[s]; });
      toe_[s] = track_of([s](const Points& p) { return p.toe[s]; });
    }
    up_ = track_of([](const Points& p) { return p.up; });
    // Foot: its flat angle (ankle -> ball elevation in the lowest tenth of its frames), the heights of the
    // ankle and of the ball of the foot when it stands flat, and the ankle -> toe tip reach along the ground
    // (their median over those frames). The reach is taken flat, not at the first frame: the runs start in
    // stride, 16_35's right foot pointed down, and its reach there (1.5 cm against 17.8 for the left foot) made
    // the body file's foot 2 cm long, so the estimator's sole could not roll over its toe (docs/METHOD.md).
    for (std::size_t s = 0; s < 2; ++s) {
      struct Low {
        double ankle_z, elevation, ball_z, reach;
      };
      std::vector<Low> lows;
      for (const Points& p : frames) {
        const Eigen::Vector3d u = p.toe[s] - p.ankle[s];
        lows.push_back({p.ankle[s].z(), std::atan2(-u.z(), u.head<2>().norm()), p.toe[s].z(),
                        (p.toe_end[s] - p.ankle[s]).head<2>().norm()});
      }
      std::sort(lows.begin(), lows.end(), [](const Low& a, const Low& b) { return a.ankle_z < b.ankle_z; });
      const std::size_t m = std::max<std::size_t>(1, lows.size() / 10);
      auto median = [&](double Low::*field) {
        std::vector<double> v;
        for (std::size_t i = 0; i < m; ++i) v.push_back(lows[i].*field);
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
        return v[v.size() / 2];
      };
      foot_drop_[s] = median(&Low::elevation);
      ankle_height_[s] = lows[m / 2].ankle_z;
      ball_height_[s] = median(&Low::ball_z);
      toe_reach_[s] = median(&Low::reach);
    }
    label_contacts_and_phases(clip);
    // Each segment frame turned about its own z so that its x faces W's X at the first frame, the calibration
    // pose (docs/CONVENTIONS.md): a clip's first frame has the feet turned out by up to 23 degrees and the shanks
    // by up to 6 (131_01), which are no headings of the segments the estimator could know.
    const BodyState s0 = pose(0.0);
    for (std::size_t i = 0; i < kSegmentCount; ++i) {
      const Eigen::Vector3d x = s0.q_WB[i] * Eigen::Vector3d::UnitX(), y = s0.q_WB[i] * Eigen::Vector3d::UnitY();
      turn_[i] = Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(-x.y(), y.y()), Eigen::Vector3d::UnitZ()));
    }
  }

  double duration() const { return duration_; }
  const BvhClock& clock() const { return clock_; }
  double thigh_length(std::size_t s) const { return thigh_[s]; }
  double shank_length(std::size_t s) const { return shank_[s]; }
  double hip_width() const { return hip_width_; }
  double ankle_height(std::size_t s) const { return ankle_height_[s]; }
  // The ankle stands above a point a quarter of the foot from the heel (docs/CONVENTIONS.md), so heel to toe
  // tip is the ankle -> toe tip distance along the ground over 3/4.
  double foot_length(std::size_t s) const { return toe_reach_[s] / 0.75; }
  // q_BaB: the calibration frame B of each segment in the frame built from the joints (Ba), a turn about z.
  const std::array<Eigen::Quaterniond, kSegmentCount>& frame_turns() const { return turn_; }

  BodyState pose(double t) const override {
    const double tc = clock_.clip_time(t);
    const Points r = at(tc);
    BodyState st;
    st.p_W_root = r.root;
    // Pelvis: y exactly along the hip line, z the root joint's up made perpendicular to it.
    const Eigen::Vector3d y_p = (r.hip[0] - r.hip[1]).normalized();
    const Eigen::Vector3d z_p = (r.up - r.up.dot(y_p) * y_p).normalized();
    Eigen::Matrix3d Rp;
    Rp << y_p.cross(z_p), y_p, z_p;
    const Eigen::Quaterniond q_pelvis = Eigen::Quaterniond(Rp).normalized();
    st.q_WB[index(Segment::pelvis)] = q_pelvis;
    st.p_W_origin[index(Segment::pelvis)] = r.root;
    // Thigh and shank: z along the bone, turned from the parent segment by the shortest rotation that takes the
    // parent's z onto it (no twist about the bone relative to the parent). Singular only for a hip or knee bent
    // by 180 degrees; a frame built from the pelvis' forward direction instead spins about the bone whenever the
    // bone points along that direction (a horizontal shank in a deep crouch: 131_01 at 3.56 s in the clip).
    auto swing_from = [](const Eigen::Quaterniond& q_W_parent, const Eigen::Vector3d& z_W) {
      const Eigen::Quaterniond swing = Eigen::Quaterniond::FromTwoVectors(q_W_parent * Eigen::Vector3d::UnitZ(), z_W);
      return (swing * q_W_parent).normalized();
    };
    const std::size_t f = frame_at(tc);
    const bool held = t <= kBvhHold_s || t >= clock_.end_of_clip_s();  // first or last frame
    for (Side side : kSides) {
      const std::size_t s = index(side);
      const Eigen::Quaterniond q_thigh = swing_from(q_pelvis, r.hip[s] - r.knee[s]);
      const Eigen::Quaterniond q_shank = swing_from(q_thigh, r.knee[s] - r.ankle[s]);
      st.q_WB[index(thigh(side))] = q_thigh;
      st.q_WB[index(shank(side))] = q_shank;
      // Foot: x along ankle -> ball turned up by its flat angle about y, the shank's y (the ankle's hinge) made
      // perpendicular to it.
      const Eigen::Vector3d u = (r.toe[s] - r.ankle[s]).normalized();
      const Eigen::Vector3d y_s = q_shank * Eigen::Vector3d::UnitY();
      const Eigen::Vector3d y = (y_s - y_s.dot(u) * u).normalized();
      const Eigen::Vector3d x = Eigen::AngleAxisd(-foot_drop_[s], y) * u;
      Eigen::Matrix3d R;
      R << x, y, x.cross(y);
      st.q_WB[index(foot(side))] = Eigen::Quaterniond(R).normalized();
      st.p_W_origin[index(thigh(side))] = r.hip[s];
      st.p_W_origin[index(shank(side))] = r.knee[s];
      st.p_W_origin[index(foot(side))] = r.ankle[s];
      st.contact[s] = (held ? (t <= kBvhHold_s ? hold_ : end_) : labels_[f]).contact[s];
      // The sole point that carries the foot: the ball of the foot when it is the lower (relative to its flat
      // height), else the point below the ankle; on the floor.
      const bool on_ball = r.toe[s].z() - ball_height_[s] < r.ankle[s].z() - ankle_height_[s];
      st.p_W_contact[s] = on_ball ? r.toe[s] : r.ankle[s];
      st.p_W_contact[s].z() = 0.0;
      const Eigen::Vector3d th = r.hip[s] - r.knee[s], sh = r.knee[s] - r.ankle[s];
      st.knee_flexion_rad[s] = std::acos(std::clamp(th.normalized().dot(sh.normalized()), -1.0, 1.0));
    }
    // Walking is judged at the simulation's speed: the eased clock slows the clip's walk to rest at both ends.
    const Label& lab = held ? (t <= kBvhHold_s ? hold_ : end_) : labels_[f];
    st.phase = lab.phase;
    const double rate = clock_.rate(t);
    if (st.phase == Phase::walk && rate < 1.0 && lab.speed_xy * rate <= kWalkSpeed) st.phase = Phase::stand;
    for (std::size_t i = 0; i < kSegmentCount; ++i) st.q_WB[i] = (st.q_WB[i] * turn_[i]).normalized();
    return st;
  }

 private:
  // Contact and phase labels of one clip frame (docs/SIMULATOR.md, "Contacts and phases in BVH mode").
  struct Label {
    std::array<bool, 2> contact{};
    Phase phase = Phase::stand;
    double speed_xy = 0.0;  // the root's horizontal speed at the clip's own pace, averaged over kMinPhase_s, m/s
  };
  static constexpr double kContactOn_m = 0.025;    // a sole point this close to its flat height ...
  static constexpr double kContactOnSpeed = 0.4;   // ... and slower than this (m/s) puts the foot down
  static constexpr double kContactOff_m = 0.04;    // it stays down while a point is this close ...
  static constexpr double kContactOffSpeed = 0.8;  // ... and slower than this (m/s)
  static constexpr double kMinContact_s = 0.08;    // shorter contacts are dropped, shorter lifts filled
  static constexpr double kMinFlight_s = 0.05;     // a flight lasts at least this long ...
  static constexpr double kBallisticTol = 3.0;     // ... with the root's vertical acceleration within this of -g
                                                   // (m/s^2, median over the interval: the low-pass blurs its
                                                   // ends; the hip midpoint is not the centre of mass) ...
  static constexpr double kBallisticMeanTol = 4.0;  // ... or its mean within this (a runner's hips swing about
                                                    // -g by 5-15 m/s^2 within a flight; a body carried reads ~0)
  static constexpr double kWalkSpeed = 0.15;       // root horizontal speed (m/s) above which the body walks
  static constexpr double kMinPhase_s = 0.3;       // walking and standing stretches last at least this long
  static constexpr double kRunGap_s = 0.5;         // flights this close, with one foot down between: running
  static constexpr double kJumpPhaseMax_s = 1.0;   // a jump's push-off (its landing) lasts at most this long

  // The clock's held frames and ramps where a foot is down (BvhClock): from the first frame with a foot down to
  // the last, each ramp at most twice as long (in simulation time) as its contact lasts in the clip's.
  void set_clock() {
    const std::size_t nf = labels_.size();
    auto ground = [this](std::size_t f) { return labels_[f].contact[0] || labels_[f].contact[1]; };
    std::size_t a0 = 0;
    while (a0 + 1 < nf && !ground(a0)) ++a0;
    std::size_t b0 = a0;
    while (b0 + 1 < nf && ground(b0 + 1)) ++b0;
    std::size_t b1 = nf - 1;
    while (b1 > a0 && !ground(b1)) --b1;
    std::size_t a1 = b1;
    while (a1 > a0 && ground(a1 - 1)) --a1;
    clock_.begin_s = static_cast<double>(a0) * frame_time_;
    clock_.end_s = static_cast<double>(b1) * frame_time_;
    const double ease = std::min(bvh_ease_s(clock_.end_s - clock_.begin_s), clock_.end_s - clock_.begin_s);
    clock_.ease_in_s = std::max(frame_time_, std::min(ease, 2.0 * static_cast<double>(b0 - a0) * frame_time_));
    clock_.ease_out_s = std::max(frame_time_, std::min(ease, 2.0 * static_cast<double>(b1 - a1) * frame_time_));
  }

  std::size_t frame_at(double tc) const {
    const double fidx = std::clamp(tc / frame_time_, 0.0, static_cast<double>(labels_.size() - 1));
    return static_cast<std::size_t>(std::lround(fidx));
  }

  // Per foot and frame: clearance of its heel and ball points above their flat heights and their speeds.
  struct SolePoints {
    std::array<double, 2> clearance{}, speed{};  // heel (below the ankle), ball
  };
  SolePoints sole_points(const Points& a, const Points& c, const Points& b, std::size_t s, double dt) const {
    SolePoints p;
    p.clearance = {c.ankle[s].z() - ankle_height_[s], c.toe[s].z() - ball_height_[s]};
    p.speed = {(b.ankle[s] - a.ankle[s]).norm() / dt, (b.toe[s] - a.toe[s]).norm() / dt};
    return p;
  }

  void label_contacts_and_phases(const BvhClip& clip) {
    const std::size_t nf = clip.frame_count();
    const double dt = frame_time_;
    auto frames_of = [dt](double s) { return static_cast<std::size_t>(std::lround(s / dt)); };
    std::array<std::vector<bool>, 2> on;
    std::array<std::vector<double>, 2> low;  // the lower clearance of the two sole points
    std::vector<double> a_z(nf), v_xy(nf);
    for (std::size_t f = 0; f < nf; ++f) {
      const double tf = clip.time_s(f);
      const Points a = at(tf - 0.5 * dt), c = at(tf), b = at(tf + 0.5 * dt);
      for (std::size_t s = 0; s < 2; ++s) {
        const SolePoints p = sole_points(a, c, b, s, dt);
        auto any = [&p](double h, double v) {
          return (p.clearance[0] < h && p.speed[0] < v) || (p.clearance[1] < h && p.speed[1] < v);
        };
        const bool stay = any(kContactOff_m, kContactOffSpeed), enter = any(kContactOn_m, kContactOnSpeed);
        on[s].push_back(f == 0 ? stay : (on[s].back() ? stay : enter));
        low[s].push_back(std::min(p.clearance[0], p.clearance[1]));
      }
      a_z[f] = root_[2].state(tf).a;
      v_xy[f] = std::hypot(root_[0].state(tf).v, root_[1].state(tf).v);
    }
    for (auto& o : on) enforce_min_runs(o, frames_of(kMinContact_s), frames_of(kMinContact_s));
    // Neither foot down: a flight if it lasts and the root falls freely, else the body is carried by a foot the
    // clip does not show on the floor (sliding markers, a floor that is not level): at each frame the lower one
    // (the trailing foot until the leading one comes lower: the weight passes from one to the other).
    std::vector<bool> flight(nf, false);
    for (std::size_t i = 0; i < nf;) {
      if (on[0][i] || on[1][i]) {
        ++i;
        continue;
      }
      std::size_t j = i;
      std::vector<double> dev;
      double sum_a = 0.0;
      for (; j < nf && !on[0][j] && !on[1][j]; ++j) {
        dev.push_back(std::abs(a_z[j] + kGravity_mps2));
        sum_a += a_z[j];
      }
      std::nth_element(dev.begin(), dev.begin() + static_cast<long>(dev.size() / 2), dev.end());
      const double mean_dev = std::abs(sum_a / static_cast<double>(j - i) + kGravity_mps2);
      const bool ballistic = static_cast<double>(j - i) * dt >= kMinFlight_s &&
                             (dev[dev.size() / 2] < kBallisticTol || mean_dev < kBallisticMeanTol);
      for (std::size_t k = i; k < j; ++k) {
        if (ballistic) {
          flight[k] = true;
        } else {
          on[low[0][k] <= low[1][k] ? 0 : 1][k] = true;
        }
      }
      i = j;
    }
    std::vector<bool> walking(nf);
    for (std::size_t f = 0; f < nf; ++f) walking[f] = v_xy[f] > kWalkSpeed;
    enforce_min_runs(walking, frames_of(kMinPhase_s), frames_of(kMinPhase_s));
    labels_.resize(nf);
    for (std::size_t f = 0; f < nf; ++f) {
      labels_[f].phase = flight[f] ? Phase::flight : (walking[f] ? Phase::walk : Phase::stand);
    }
    label_runs_and_jumps(flight, on, nf);
    for (std::size_t f = 0; f < nf; ++f) {
      labels_[f].contact = {on[0][f], on[1][f]};
      const std::size_t w = frames_of(0.5 * kMinPhase_s), lo = f > w ? f - w : 0, hi = std::min(nf - 1, f + w);
      double sum = 0.0;
      for (std::size_t k = lo; k <= hi; ++k) sum += v_xy[k];
      labels_[f].speed_xy = sum / static_cast<double>(hi - lo + 1);
    }
    // The held first and last frames stand still on every foot near the floor, or on the lower one.
    auto held_label = [&](double tc) {
      const Points c = at(tc);
      Label lab;
      std::array<double, 2> lowest{};
      for (std::size_t s = 0; s < 2; ++s) {
        const SolePoints p = sole_points(c, c, c, s, dt);
        lowest[s] = std::min(p.clearance[0], p.clearance[1]);
        lab.contact[s] = lowest[s] < kContactOff_m;
      }
      if (!lab.contact[0] && !lab.contact[1]) lab.contact[lowest[0] <= lowest[1] ? 0 : 1] = true;
      return lab;
    };
    set_clock();
    hold_ = held_label(clock_.begin_s);
    end_ = held_label(clock_.end_s);
  }


  // Flights that follow one another within kRunGap_s with one foot down between them (never both) are a run:
  // from one gap's length before the first to one gap's length after the last, flights included, the phase is
  // `run`. Any other flight is a jump: `jump` from the start of the countermovement (the root going down, then
  // up, before the take-off) and `landing` from the touch-down until the root has gone down and come back up.
  void label_runs_and_jumps(const std::vector<bool>& flight, const std::array<std::vector<bool>, 2>& on,
                            std::size_t nf) {
    std::vector<std::pair<std::size_t, std::size_t>> fl;  // [begin, end) frames
    for (std::size_t i = 0; i < nf;) {
      if (!flight[i]) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < nf && flight[j]) ++j;
      fl.emplace_back(i, j);
      i = j;
    }
    const auto max_gap = static_cast<std::size_t>(std::lround(kRunGap_s / frame_time_));
    auto linked = [&](std::size_t k) {
      const auto [a, b] = std::pair{fl[k].second, fl[k + 1].first};
      if (b - a > max_gap) return false;
      for (std::size_t f = a; f < b; ++f) {
        if (on[0][f] && on[1][f]) return false;
      }
      return true;
    };
    std::vector<bool> in_run(fl.size(), false);
    for (std::size_t k = 0; k < fl.size();) {
      std::size_t m = k;
      while (m + 1 < fl.size() && linked(m)) ++m;
      if (m > k) {
        std::size_t gap = 0;  // mean frames from one flight to the next (a stance)
        for (std::size_t q = k; q < m; ++q) gap += fl[q + 1].first - fl[q].second;
        gap /= m - k;
        const std::size_t lo_limit = k > 0 ? fl[k - 1].second : 0, hi_limit = m + 1 < fl.size() ? fl[m + 1].first : nf;
        const std::size_t lo = fl[k].first > lo_limit + gap ? fl[k].first - gap : lo_limit;
        const std::size_t hi = std::min(hi_limit, fl[m].second + gap);
        for (std::size_t f = lo; f < hi; ++f) labels_[f].phase = Phase::run;
        for (std::size_t q = k; q <= m; ++q) in_run[q] = true;
      }
      k = m + 1;
    }
    const auto cap = static_cast<std::size_t>(std::lround(kJumpPhaseMax_s / frame_time_));
    auto vz = [this](std::size_t f) { return root_[2].state(static_cast<double>(f) * frame_time_).v; };
    auto free = [this](std::size_t f) { return labels_[f].phase == Phase::stand || labels_[f].phase == Phase::walk; };
    for (std::size_t k = 0; k < fl.size(); ++k) {
      if (in_run[k]) continue;
      std::size_t f = fl[k].first;
      while (f > 0 && fl[k].first - f < cap && vz(f - 1) > 0.0 && free(f - 1)) --f;  // the push-off upward
      while (f > 0 && fl[k].first - f < cap && vz(f - 1) < 0.0 && free(f - 1)) --f;  // the countermovement
      for (std::size_t g = f; g < fl[k].first; ++g) labels_[g].phase = Phase::jump;
    }
    for (std::size_t k = 0; k < fl.size(); ++k) {
      if (in_run[k]) continue;
      std::size_t g = fl[k].second;
      while (g < nf && g - fl[k].second < cap && vz(g) < 0.0 && free(g)) ++g;  // absorbing the landing
      while (g < nf && g - fl[k].second < cap && vz(g) > 0.0 && free(g)) ++g;  // and rising back
      for (std::size_t f = fl[k].second; f < g; ++f) labels_[f].phase = Phase::landing;
    }
  }

  // The interpolated joints at the clip's time tc, made rigid again: filtering each coordinate alone would let
  // the bones stretch by a fraction of a millimetre, so each bone is set back to its length along its direction.
  Points at(double tc) const {
    auto v = [tc](const std::array<Track, 3>& tr) {
      return Eigen::Vector3d(tr[0].value(tc), tr[1].value(tc), tr[2].value(tc));
    };
    Points p;
    p.root = v(root_);
    const Eigen::Vector3d half = 0.5 * hip_width_ * v(hip_line_).normalized();
    p.hip = {p.root + half, p.root - half};
    for (std::size_t s = 0; s < 2; ++s) {
      p.knee[s] = p.hip[s] + thigh_[s] * (v(knee_[s]) - p.hip[s]).normalized();
      p.ankle[s] = p.knee[s] + shank_[s] * (v(ankle_[s]) - p.knee[s]).normalized();
      p.toe[s] = p.ankle[s] + foot_[s] * (v(toe_[s]) - p.ankle[s]).normalized();
      p.toe_end[s] = p.toe[s];
    }
    p.up = v(up_).normalized();
    return p;
  }

  double frame_time_ = 0.0;
  double duration_ = 0.0;
  BvhClock clock_;
  std::array<Track, 3> root_, hip_line_;
  std::array<std::array<Track, 3>, 2> knee_, ankle_, toe_;
  std::array<Track, 3> up_;
  std::array<double, 2> thigh_{}, shank_{}, foot_{}, toe_reach_{};
  double hip_width_ = 0.0;
  std::array<double, 2> foot_drop_{};
  std::array<double, 2> ankle_height_{}, ball_height_{};  // flat heights above the clip's floor, m
  std::array<Eigen::Quaterniond, kSegmentCount> turn_ = identity_turns();  // q_BaB per segment
  std::vector<Label> labels_;  // per clip frame
  Label hold_, end_;           // while the first (last) frame is held
};

}  // namespace

std::vector<std::size_t> bvh_glitch_frames(const std::vector<Eigen::Vector3d>& p_m, double frame_time_s) {
  std::vector<std::size_t> out;
  const double dt2 = frame_time_s * frame_time_s;
  auto second = [&](std::size_t f) { return Eigen::Vector3d((p_m[f + 1] - 2.0 * p_m[f] + p_m[f - 1]) / dt2); };
  for (std::size_t f = 2; f + 2 < p_m.size(); ++f) {
    const Eigen::Vector3d a = second(f - 1), b = second(f), c = second(f + 1);
    const double n = b.norm();
    if (n < kBvhGlitch_mps2) continue;
    // Out and back: the neighbours' second differences point the other way (half as large for a pure spike).
    const bool out_and_back = a.dot(b) < -0.25 * n * n && c.dot(b) < -0.25 * n * n;
    if (out_and_back) out.push_back(f);
  }
  return out;
}

double bvh_ease_s(double D) { return std::clamp(D / 3.0, kBvhShortEase_s, kBvhEase_s); }

double BvhClock::rate(double t) const {
  const double t0 = kBvhHold_s, t_end = end_of_clip_s();
  if (t <= t0 || t >= t_end) return 0.0;
  if (t < t0 + ease_in_s) return smoothstep5((t - t0) / ease_in_s);
  if (t > t_end - ease_out_s) return smoothstep5((t_end - t) / ease_out_s);
  return 1.0;
}

double BvhClock::clip_time(double t) const {
  const double t0 = kBvhHold_s, t_end = end_of_clip_s();
  if (t <= t0) return begin_s;
  if (t >= t_end) return end_s;
  if (t < t0 + ease_in_s) return begin_s + ease_in_s * ease_integral((t - t0) / ease_in_s);
  if (t > t_end - ease_out_s) return end_s - ease_out_s * ease_integral((t_end - t) / ease_out_s);
  return begin_s + t - t0 - 0.5 * ease_in_s;
}

MotionPlan bvh_motion_plan(const std::string& path, Body& body, std::optional<double> duration_s,
                           const BvhOptions& options) {
  BvhClip clip = read_bvh(path);
  if (clip.frame_count() < 4) fail_input(path, 0, "expected a clip of at least 4 frames");
  const std::array<BvhLeg, 2> legs = find_bvh_legs(clip);
  const double mpu = options.metres_per_unit.value_or(0.0) > 0.0 ? *options.metres_per_unit
                                                                    : infer_metres_per_unit(clip, legs);
  const int up = options.up_axis.value_or(0) != 0 ? *options.up_axis : infer_up_axis(clip, legs);
  const std::size_t first = options.start_frame ? *options.start_frame : (first_frame_is_tpose(clip, legs, mpu) ? 1 : 0);
  clip = bvh_frames(clip, first, options.end_frame.value_or(clip.frame_count()));
  const BvhAxes axes{up == 2 ? Eigen::Quaterniond::Identity() : q_zup_from_yup(), mpu};
  auto motion = std::make_shared<BvhMotion>(clip, axes, legs);

  body.hip_width_m = motion->hip_width();
  for (Side side : kSides) {
    const std::size_t s = index(side);
    Leg& leg = body.leg(side);
    leg.thigh_length_m = motion->thigh_length(s);
    leg.shank_length_m = motion->shank_length(s);
    leg.foot.ankle_height_m = motion->ankle_height(s);
    leg.foot.length_m = motion->foot_length(s);
    leg.foot.heel_to_ankle_m = 0.25 * leg.foot.length_m;
  }
  // Sensor positions that depended on the default lengths follow the skeleton's.
  for (Side side : kSides) {
    for (Segment seg : {thigh(side), shank(side)}) {
      auto& p = body.sensor(seg).p_B_sensor;
      if (!p) continue;
      const double old_len = seg == thigh(side) ? Leg{}.thigh_length_m : Leg{}.shank_length_m;
      const double new_len = seg == thigh(side) ? body.leg(side).thigh_length_m : body.leg(side).shank_length_m;
      p->z() *= new_len / old_len;
    }
  }

  // The sensors stay where they were strapped on (relative to the joints' frames); their mountings are stated
  // relative to the calibration frames B, and each foot's sole, along ankle -> ball, is turned in B by the
  // opposite of its frame's turn (the toe-out at the first frame).
  for (Side side : kSides) {
    const Eigen::Quaterniond& q = motion->frame_turns()[index(foot(side))];
    body.leg(side).foot.toe_yaw_rad = -2.0 * std::atan2(q.z(), q.w());
  }
  for (Segment seg : kSegments) {
    const Eigen::Quaterniond q_BBa = motion->frame_turns()[index(seg)].conjugate();
    SensorMounting& m = body.sensor(seg);
    if (m.q_BS) m.q_BS = (q_BBa * *m.q_BS).normalized();
    if (m.p_B_sensor) m.p_B_sensor = q_BBa * *m.p_B_sensor;
  }

  MotionPlan plan;
  plan.duration_s = motion->clock().end_of_clip_s() + 1.0;
  if (duration_s) plan.duration_s = std::max(plan.duration_s, *duration_s);
  plan.external = motion;
  return plan;
}

const BvhClock* bvh_clock(const MotionPlan& plan) {
  const auto* m = dynamic_cast<const BvhMotion*>(plan.external.get());
  return m ? &m->clock() : nullptr;
}

}  // namespace mmocap::sim
