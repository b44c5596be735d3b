#pragma once
// A foot sensor's own path: strapdown integration with zero-velocity updates (ZUPT, Foxlin 2005), streaming, one
// update() per frame, no allocation. The foot sensor sits on the shoe, rigidly, unlike thigh and shank sensors
// on soft tissue; its stride is what the chain's steps are checked against (foot_anchoring.hpp).
//
// Frames and units: W (docs/CONVENTIONS.md), Z up; the sensor's orientation q_WS comes from the orientation
// filter while the foot stands; in a swing it is carried on from the last standing sample by the gyroscope
// alone (an orientation filter's accelerometer correction is biased there by the foot's own acceleration).
// Specific force f_S in m/s^2 and angular rate in rad/s, in S. Position of the sensor's origin in W, m.
//
// A sample is still when |omega| < max_gyro_rad_s and ||f| - g| < max_acc_deviation_m_s2; the foot stands
// once it has been still for min_still_s in a row (a swing passes through still-looking samples: at its
// turning points the foot's rate crosses zero), and then its velocity is zero and its position is held. So the
// test must be strict: a foot still rolling onto its sole or off its heel moves the sensor by centimetres, and
// what moves while "standing" is lost. With 1.0 rad/s and 0.8 m/s^2 the simulated walking circle's strapdowns
// (ideal sensors, true orientations) were 0.26 m off half way round the lap, with 0.5 and 0.4 0.03 m
// (docs/METHOD.md, "Feet as anchors"). Over a swing (from the last standing sample to the next) the velocity is integrated,
// v(t) = sum (q_WS f_S - g e_z) dt, and at landing its end value v_end is the integration's error: taken as
// growing linearly over the swing, v(t) - v_end (t - t0) / T, it moves the landing position by
// -v_end / T * sum (t - t0) dt, which update() applies the moment the foot stands again. So the position is
// drift-corrected while the foot stands, which is when foot_anchoring.hpp reads it; in the swing it is the plain
// integration. g is the foot's own mean |f| while it stands (exponential mean, gravity_time_constant_s), which
// cancels its accelerometer's scale error along the vertical. A swing longer than max_swing_s (a foot that never
// stood still) is not trusted: the position restarts from the foot's last standing one and epoch() counts up.
// What the drift correction leaves is the error that is not linear in time: a gyroscope bias b tilts the
// strapdown by b t, so the velocity error is quadratic, g b t^2 / 2, and its residual after the linear
// correction moves the landing by g b T^3 / 12: at 0.3 deg/s (the mems preset's residual bias is 0.2 deg/s, 1 sd)
// 3 cm for a 2 s swing and 12 cm, the anchoring's observation_m, for 3 s. Hence 3 s (it was 2 s): a foot held up
// through a hop (skipping) swings 2.2 s, and the anchoring's gate catches a swing that went wrong.
// With level_ground (an explicit assumption, off by default) each stance is put at the height of the one before
// it: the swing's height error at landing comes off like its velocity's; a landing more than
// level_ground_max_step_m above or below is a stair's step (or a kerb) and keeps its height (level_stance()).
// With error_growth_per_rad > 0 the end error is taken as growing with the foot's rotation as well as with time
// (W(t) below instead of t - t0), with velocity_walk_m2ps3 > 0 also where the samples do not resolve f. With
// stance_end_band_mps > 0 a swing starts where the foot's own velocity
// left rest inside what the still test calls its stance, with the velocity and distance gained since.
// A clipped run (an axis at saturation_mps2) loses part of an impulse; where the caller gives the chain's position
// of the sensor (update_with_chain), the lost part is restored when the run ends: the chain's velocity change
// across the run less the strapdown's, less the chain's own noise (clip_chain_noise_mps), along the clipped axes,
// with their signs and at most what the run's samples could have hidden, (clip_peak_max_mps2 - |f|) dt each
// (docs/METHOD.md, "A clipped run's lost impulse").

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace mmocap::displacement {

struct FootInsParams {
  double max_gyro_rad_s = 0.5;          // still: the foot turns slower than this ...
  double max_acc_deviation_m_s2 = 0.4;  // ... and |f| is this close to g
  double min_still_s = 0.05;            // still this long (consecutively) before it counts as standing
  double max_swing_s = 3.0;             // a longer swing is not integrated (the strapdown's error grows as t^3)
  double gravity_time_constant_s = 2.0; // the exponential mean of |f| while standing
  // Assume level ground: every stance at the height of the one before it (the swing's vertical error at
  // landing taken off its path like the velocity's). Wrong on ramps and hills; off by default.
  bool level_ground = false;
  // ... except where the landing is more than this above or below that stance: a step up or down (stairs, a
  // kerb), whose height is kept. Building codes' stair risers are 10-20 cm (the US IBC's least 4 in, 0.102 m),
  // and a foot climbs one or two a stride; the flat walks' strapdown drifts 0-7 cm a stride in height (x-io's
  // loops; gaitmap's walk 95 % under 8 cm, one stride 12 cm, which the gate then keeps: docs/GAIT.md), m.
  double level_ground_max_step_m = 0.10;
  // An axis of f_S this large is taken as clipped (most body-worn MEMS accelerometers saturate at 16 g,
  // 157 m/s^2): the swing it was in lost part of an impulse (swing_untrusted()), m/s^2. The path is unchanged.
  double saturation_mps2 = 150.0;
  // A clipped swing whose horizontal end velocity error exceeds this is not trusted (swing_untrusted()), m/s.
  double clipped_max_end_error_mps = 0.5;
  // The largest specific force a clipped sample is taken to have hidden on its axis: one sample read |f| at the
  // range can have lost at most (clip_peak_max_mps2 - |f|) dt of velocity (the simulated rope, hop-one-leg and
  // jacks' unclipped foot readings peak at 336 m/s^2, seeds 1-5; 300 ~ 31 g), m/s^2.
  double clip_peak_max_mps2 = 300.0;
  // The chain's own noise in the velocity change a restore compares (one frame before a clipped run to the first
  // after it; 0.17-0.18 m/s rms along the sensor's z in the simulated rope swings' unclipped samples): taken off
  // the chain's estimate of a lost impulse before it is restored, m/s.
  double clip_chain_noise_mps = 0.2;
  // How the swing's velocity error is taken to grow between its two zero-velocity updates: at the rate
  // 1 + error_growth_per_rad * theta(t), theta the foot's rotation since the swing began (the integral of
  // |omega|, rad): 0 (the default) is linear in time; > 0 says the error comes from the tilt that the gyroscope
  // loses as the foot turns (its scale and bias), so the quiet start of a swing takes less of the end error than
  // its fast rotation. The end error v_end is spread as v_end W(t) / W(T), W the integral of that rate, 1/rad.
  double error_growth_per_rad = 0.0;
  // The intensity of the swing's velocity error as a random walk, per axis (a tilt or bias times g, the
  // accelerometer's noise), m^2/s^3. With it the error also grows where the samples do not resolve f: the
  // trapezoid v += (a_k-1 + a_k) dt / 2 errs by dt^3 f'' / 12 an interval, f'' ~ (f_k - 2 f_k-1 + f_k-2) / dt^2,
  // which a smooth swing keeps small and a heel strike's impact (a few samples up to 16 g) does not; its sign
  // unknown there, it is taken as variance, a third per axis. A swing's end error is then spread by the share of
  // the variance so far (the smoothed estimate of the error between its two zero-velocity updates):
  // W(t) = sum (dt + (dt |f_k - 2 f_k-1 + f_k-2| / 12)^2 / (3 q)), with error_growth_per_rad's term besides.
  // 0 (the default, the seven-sensor chain's): off, W the time (linear); 0.027 is what gaitmap's and x-io's own
  // swings' end errors give, the feet alone's default (pipeline::FeetAloneParams, --param feet.velocity_walk_m2ps3;
  // docs/GAIT.md, "The trapezoid's miss at the impact").
  double velocity_walk_m2ps3 = 0.0;
  // The sensor's height above the sole, m: at a rolling foot's least-motion instant (rolling_rest.hpp) the foot
  // turns about its contact, taken under the sensor, so the sensor moves at omega x (this e_z) there
  // (rolling_velocity(); the feet's pipeline gives it to update_at_rest). A body file's foot geometry replaces it
  // (the foot's ankle height plus the sensor's height in B); the default is FootGeometry's ankle height with the
  // default mounting (default_sensor_position: at ankle height). FootIns itself does not use it.
  double sensor_height_m = 0.08;
  // A stance ends where the foot's own velocity leaves rest, not where the still test ends (a slow start of a
  // swing: the still test lets up to max_acc_deviation_m_s2 of |f| through, and a foot that speeds up at
  // 0.7 m/s^2 changes |f| by 0.025 m/s^2): at the still test's end the strapdown's velocity is integrated back
  // through the stance's last samples (kStanceEndHistory of them), and the swing starts from the velocity and
  // the distance since the latest sample that ends 0.1 s in which that velocity changed by less than this (the
  // foot at rest); 0: off, the swing starts at rest where the still test ends, m/s.
  double stance_end_band_mps = 0.0;
};

// What a clipped sample f_S (m/s^2, in S) over dt (s) could have hidden, added per axis of S to the rooms of the
// axes clipped at +range (up) and at -range (down): (clip_peak_max_mps2 - |f|) dt each, m/s.
inline void add_clip_room(const FootInsParams& p, const Eigen::Vector3d& f_S, double dt, Eigen::Vector3d& up,
                          Eigen::Vector3d& down) {
  for (Eigen::Index k = 0; k < 3; ++k) {
    if (std::abs(f_S(k)) < p.saturation_mps2) continue;
    (f_S(k) > 0 ? up : down)(k) += std::max(0.0, p.clip_peak_max_mps2 - std::abs(f_S(k))) * dt;
  }
}

// The still test of one sample: |omega_S| < max_gyro_rad_s and ||f_S| - g| < max_acc_deviation_m_s2, g the
// foot's own |f| at rest (m/s^2). A foot stands once its samples have been still for min_still_s in a row.
bool still_sample(const FootInsParams& params, double g_mps2, const Eigen::Vector3d& f_S, const Eigen::Vector3d& omega_S);

// The height of a landing at z_m after a stance at z_stand_m: with level_ground that stance's height unless the
// landing is more than level_ground_max_step_m above or below it (a step), else z_m itself, m.
double level_stance(const FootInsParams& params, double z_stand_m, double z_m);

class FootIns {
 public:
  // The stance's last samples kept for stance_end_band_mps (2.5 s at 204.8 Hz, 0.5 s at 1 kHz); 16 kB.
  static constexpr int kStanceEndHistory = 512;

  explicit FootIns(const FootInsParams& params = {}) : params_(params) {}

  // One frame. A sample with a non-finite f_S or omega_S is skipped (a dropped sample). Starts at p_W_start.
  void update(double time_s, const Eigen::Quaterniond& q_WS, const Eigen::Vector3d& f_S,
              const Eigen::Vector3d& omega_S, const Eigen::Vector3d& p_W_start = Eigen::Vector3d::Zero()) {
    step(time_s, q_WS, f_S, omega_S, p_W_start, false, false, Eigen::Vector3d::Zero());
  }
  // The same with the chain's position of the sensor at this frame (the root's displacement plus the chain's
  // root -> sensor vector; it is also where the strapdown starts). A clipped run's lost impulse is then taken
  // from it: the chain's change of velocity across the run less the strapdown's, along the clipped axes
  // (docs/METHOD.md, "A clipped swing").
  void update_with_chain(double time_s, const Eigen::Quaterniond& q_WS, const Eigen::Vector3d& f_S,
                         const Eigen::Vector3d& omega_S, const Eigen::Vector3d& p_W_chain) {
    step(time_s, q_WS, f_S, omega_S, p_W_chain, false, true, Eigen::Vector3d::Zero());
  }
  // The same for a sample an offline detector knows to be at zero velocity although the still test does not pass
  // it (a rolling or running foot's least-motion instant, rolling_rest.hpp): the foot stands at this sample (a
  // landing if it was swinging). Its own |f| only updates g if the sample passes the still test. v_W_rest is the
  // sensor's velocity there (a foot rolling about its contact moves its sensor at omega x lever arm,
  // rolling_velocity() of rolling_rest.hpp), m/s: the landing takes the swing's end velocity less it as the
  // error, and the next swing starts from it.
  void update_at_rest(double time_s, const Eigen::Quaterniond& q_WS, const Eigen::Vector3d& f_S,
                      const Eigen::Vector3d& omega_S, const Eigen::Vector3d& v_W_rest = Eigen::Vector3d::Zero()) {
    step(time_s, q_WS, f_S, omega_S, Eigen::Vector3d::Zero(), true, false, v_W_rest);
  }

  bool standing() const { return standing_; }
  const Eigen::Vector3d& position() const { return p_W_; }  // the sensor's origin in W, m
  // The integrated velocity in W, m/s: zero while standing (at a rest sample its v_W_rest); in a swing the plain
  // integration, whose value at landing is the error taken off the path (an offline caller can spread it over the
  // swing's samples).
  const Eigen::Vector3d& velocity() const { return v_; }
  std::uint32_t epoch() const { return epoch_; }          // counts the restarts after untrusted swings
  // The swing that ended at the last landing had a clipped sample (FootInsParams::saturation_mps2) and ended
  // with a horizontal velocity error (what the landing took off the path) above clipped_max_end_error_mps: its
  // stride is not to be trusted (docs/METHOD.md, "A clipped swing").
  bool swing_untrusted() const { return swing_untrusted_; }
  // W(t), the swing's error growth up to this sample (error_growth_per_rad; the time since the last standing
  // sample where that is 0); 0 while standing. An offline caller spreads the end error by W(t) / W(T), s.
  double swing_weight() const { return standing_ ? 0.0 : swing_weight_; }
  // The orientation the last sample's specific force was turned with: the filter's while standing, the
  // gyroscope's integration from there in a swing (an offline smoother's nominal, swing_smoother.hpp).
  const Eigen::Quaterniond& strapdown_orientation() const { return q_swing_; }
  double gravity_mps2() const { return g_; }  // the foot's own |f| while it stands, m/s^2
  // still_sample() with the foot's own g so far.
  bool still_sample(const Eigen::Vector3d& f_S, const Eigen::Vector3d& omega_S) const {
    return displacement::still_sample(params_, g_, f_S, omega_S);
  }

 private:
  void step(double time_s, const Eigen::Quaterniond& q_WS, const Eigen::Vector3d& f_S,
            const Eigen::Vector3d& omega_S, const Eigen::Vector3d& p_W_start, bool at_rest, bool with_chain,
            const Eigen::Vector3d& v_W_rest);
  // At the end of a clipped run: what the clipped samples lost, from the chain's velocity (update_with_chain).
  void restore_clipped_impulse(double time_s, double dt, const Eigen::Vector3d& p_W_chain);
  // At the still test's end: where the foot really left rest (stance_end_band_mps), its velocity now and the
  // distance it moved since, from the stance's kept samples; zero where it was at rest at the stance's end.
  void stance_end_motion(Eigen::Vector3d& v_W, Eigen::Vector3d& d_W) const;

  FootInsParams params_;
  bool started_ = false;
  bool standing_ = false;
  double t_prev_ = 0.0;
  double g_ = 0.0;
  double swing_t0_ = 0.0;
  // W(t): the swing's error growth so far, sum (1 + error_growth_per_rad theta) dt plus the trapezoid's squared
  // miss over 3 velocity_walk_m2ps3 per step (foot_ins.cpp), s
  double swing_weight_ = 0.0;
  double swing_moment_ = 0.0;  // sum W(t) dt over the swing, s^2
  double swing_turn_ = 0.0;    // theta(t): the foot's rotation since the swing began, rad
  Eigen::Vector3d f_prev_S_ = Eigen::Vector3d::Zero();  // the last sample's f_S, for velocity_walk_m2ps3
  Eigen::Vector3d f_prev2_S_ = Eigen::Vector3d::Zero();  // and the one before it
  double dt_f_prev_ = 0.0;  // the step between those two, s (0: none yet)
  double still_since_ = -1.0;  // time of the first sample of the current run of still samples; < 0: none
  std::uint32_t epoch_ = 0;
  bool clipped_ = false;        // a clipped sample in this swing
  bool swing_untrusted_ = false;
  Eigen::Vector3d a_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_prev_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_swing_ = Eigen::Quaterniond::Identity();  // q_WS used for the integration
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_stand_ = Eigen::Vector3d::Zero();  // where it last stood
  // A clipped run and the chain (update_with_chain): the chain's sensor position at the last sample, the chain's
  // velocity less the strapdown's there, and while a run is open that difference before it, what its samples
  // clipped at +range and at -range could have hidden on each axis of S (clip_peak_max_mps2; 0: none clipped
  // that way), the orientation and the summed time of its clipped samples.
  bool chain_valid_ = false;
  Eigen::Vector3d p_chain_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv_chain_ = Eigen::Vector3d::Zero();
  int clip_samples_ = 0;  // clipped samples in the open run; 0: none open
  Eigen::Vector3d clip_dv_before_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d clip_room_up_S_ = Eigen::Vector3d::Zero();    // m/s, >= 0
  Eigen::Vector3d clip_room_down_S_ = Eigen::Vector3d::Zero();  // m/s, >= 0
  Eigen::Quaterniond clip_q_ = Eigen::Quaterniond::Identity();
  double clip_time_sum_ = 0.0;
  Eigen::Vector3d restored_ = Eigen::Vector3d::Zero();  // the impulses restored in this swing, m/s
  // The current stance's last samples (a ring): a_W = q_WS f_S - g e_z and the step to it, for stance_end_band_mps.
  struct StanceSample {
    Eigen::Vector3d a_W;
    double dt;
  };
  StanceSample stance_[kStanceEndHistory]{};
  int stance_count_ = 0;  // how many of the stance's samples are kept (at most kStanceEndHistory)
  int stance_next_ = 0;   // where the next goes
};

}  // namespace mmocap::displacement
