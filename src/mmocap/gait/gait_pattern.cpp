#include "mmocap/gait/gait_pattern.hpp"

#include <algorithm>
#include <cmath>

namespace mmocap::gait {

namespace {
double finite_or(double v, double fallback) { return std::isfinite(v) ? v : fallback; }
}  // namespace

void GaitPatternDetector::push_history(double t, double value) {
  hist_t_[hist_head_] = t;
  hist_v_[hist_head_] = value;
  hist_head_ = (hist_head_ + 1) % kRing;
  if (hist_n_ < kRing) ++hist_n_;
}

double GaitPatternDetector::slope_over_window(double t, double value) const {
  // The newest past sample at least edge_window_s old (or the oldest kept).
  double t_old = t;
  double v_old = value;
  for (std::size_t k = 0; k < hist_n_; ++k) {
    const std::size_t i = (hist_head_ + kRing - 1 - k) % kRing;
    t_old = hist_t_[i];
    v_old = hist_v_[i];
    if (t - t_old >= p_.edge_window_s - 1e-9) break;
  }
  const double span = t - t_old;
  return span > 0 ? (value - v_old) / span : 0.0;
}

Phase GaitPatternDetector::update(const GaitInput& raw) {
  events_ = {};
  GaitInput in = raw;
  in.f_W_root_z_mps2 = finite_or(in.f_W_root_z_mps2, started_ ? last_.f_W_root_z_mps2 : p_.gravity_mps2);
  in.root_height_m = finite_or(in.root_height_m, last_.root_height_m);
  for (std::size_t s = 0; s < 2; ++s) {
    in.contact_z_m[s] = finite_or(in.contact_z_m[s], last_.contact_z_m[s]);
    in.foot_acc_norm_mps2[s] = finite_or(in.foot_acc_norm_mps2[s], started_ ? last_.foot_acc_norm_mps2[s] : p_.gravity_mps2);
    in.foot_gyr_norm_radps[s] = finite_or(in.foot_gyr_norm_radps[s], last_.foot_gyr_norm_radps[s]);
  }
  const double t = in.time_s;
  if (!started_) {
    started_ = true;
    stand_height_ = in.root_height_m;
    mode_since_ = t;
  }
  const double g = p_.gravity_mps2;
  const double a = in.f_W_root_z_mps2;
  bool any_moving = false;
  bool any_still = false;
  bool feet_off = true;
  for (std::size_t s = 0; s < 2; ++s) {
    const double dev = std::abs(in.foot_acc_norm_mps2[s] - g);
    const bool still = dev < p_.still_acc_mps2 && in.foot_gyr_norm_radps[s] < p_.still_gyr_radps;
    any_moving = any_moving || !still;
    any_still = any_still || still;
    feet_off = feet_off && dev >= p_.foot_band_mps2;
  }
  if (any_moving) last_moving_ = t;
  const double slope = slope_over_window(t, a);
  push_history(t, a);
  if (a > p_.arm_acc_mps2) armed_until_ = t + p_.arm_hold_s;

  auto enter = [&](Mode m) {
    mode_ = m;
    mode_since_ = t;
  };
  // The root in free fall starts an airborne candidate (integration starts there); the feet's constraint
  // confirms it as a flight the first time every foot is off the ground at once. A candidate that ends
  // unconfirmed was a squat (or a stumble) with the feet down: no jump.
  const bool root_free = a < p_.flight_acc_mps2;
  if (mode_ != Mode::flight && a > g) loaded_ = true;
  auto lower_of = [](const GaitInput& x) { return x.contact_z_m[0] <= x.contact_z_m[1] ? Side::left : Side::right; };
  const Side lower = lower_of(in);
  auto on_one_foot = [&](const GaitInput& x) { return std::abs(x.contact_z_m[0] - x.contact_z_m[1]) > p_.run_gap_m; };
  const bool one_foot = on_one_foot(in);
  auto take_off = [&] {
    events_.take_off = true;
    confirmed_ = false;
    counted_ = false;
    loaded_ = false;
    takeoff_side_ = lower_of(last_);  // the foot that carried the last stance frame
    takeoff_single_ = one_foot || on_one_foot(last_);  // the last stance frame, or this one
    resume_landing_ = mode_ == Mode::landing;
    resume_since_ = mode_since_;
    enter(Mode::flight);
  };
  switch (mode_) {
    case Mode::ground:
    case Mode::push:
      if (root_free) {
        if (mode_ == Mode::ground) events_.begin_of_jump = true;  // no falling edge was seen: BoJ is now
        if (mode_ == Mode::push) phase_ = Phase::jump;
        take_off();
      } else if (mode_ == Mode::ground && t <= armed_until_ && slope < p_.fall_slope_mps3) {
        events_.begin_of_jump = true;
        enter(Mode::push);
      } else if (mode_ == Mode::push && t - mode_since_ > p_.push_max_s) {
        enter(Mode::ground);  // a push that never left the ground
      }
      break;
    case Mode::flight: {
      if (!confirmed_ && feet_off) {
        confirmed_ = true;
        counted_ = !running_;  // a running stride is no jump; the landing tells which it was
        if (counted_) ++jumps_;
      }
      // A flight (confirmed, min_flight_s long) may be held to land only when the legs take the weight; a shorter
      // or unconfirmed stretch is over as soon as the force is back past land_acc_mps2.
      const bool flight = confirmed_ && t - mode_since_ >= p_.min_flight_s - 1e-9;
      // Held, it lands at land_acc_mps2 all the same once a foot's sensor has read the impact of touch-down
      // (its |f| rising faster than land_impact_mps3, within the last edge_window_s).
      const double dt = t - last_.time_s;
      for (std::size_t s = 0; s < 2; ++s) {
        const bool impact = p_.land_impact_mps3 > 0 && dt > 0 &&
                            in.foot_acc_norm_mps2[s] - last_.foot_acc_norm_mps2[s] > p_.land_impact_mps3 * dt;
        if (impact) last_impact_ = t;
      }
      const bool foot_down = t - last_impact_ <= p_.edge_window_s + 1e-9;
      const bool held = flight && p_.land_confirmed_acc_mps2 > 0 && !foot_down;
      const double land_acc = held ? p_.land_confirmed_acc_mps2 : p_.land_acc_mps2;
      if (a > land_acc || slope > p_.rise_slope_mps3) {
        if (flight) {
          events_.end_of_jump = true;
          // A running stride: from one foot, the other in the air, onto the other foot.
          running_ = takeoff_single_ && one_foot && lower != takeoff_side_;
          if (running_ == counted_) {
            jumps_ = running_ ? jumps_ - 1 : jumps_ + 1;
            counted_ = !running_;
          }
          enter(running_ ? Mode::run : Mode::landing);
        } else {
          // The feet never left the ground (a fast squat), or too briefly to be a flight (a foot spinning on
          // the floor): no jump. label_short_flights() takes the label back offline.
          if (counted_) --jumps_;
          events_.false_flight = true;
          // A rebound from a landing that never left the ground: the landing goes on.
          enter(resume_landing_ ? Mode::landing : Mode::ground);
          if (resume_landing_) {
            mode_since_ = resume_since_;
            loaded_ = true;  // it had carried the body: it may still rebound
          }
        }
      }
      break;
    }
    case Mode::landing:
    case Mode::run: {
      const double dur = t - mode_since_;
      if (root_free && loaded_) {
        events_.begin_of_jump = true;  // a rebound: the stance since touch-down was the push-off
        take_off();
        break;
      }
      if (mode_ == Mode::run) {
        if (dur > p_.run_stance_max_s) {  // a stance too long for running: the runner walks or stops
          running_ = false;
          enter(Mode::ground);
          last_moving_ = t;
        }
        break;
      }
      const bool settled = any_still && std::abs(a - g) < p_.foot_band_mps2;
      const bool upright = in.root_height_m >= stand_height_ - p_.stand_tolerance_m;
      if (dur >= p_.landing_min_s && ((settled && upright) || dur >= p_.landing_max_s)) {
        enter(Mode::ground);
        last_moving_ = -1e300;  // the landing's own foot motion is not walking
      }
      break;
    }
  }

  switch (mode_) {
    case Mode::push: phase_ = Phase::jump; break;
    case Mode::flight:
      // Unconfirmed, the stretch keeps the label it began with (push-off, or the ground phase it fell from).
      if (confirmed_) phase_ = running_ ? Phase::run : Phase::flight;
      break;
    case Mode::landing: phase_ = Phase::landing; break;
    case Mode::run: phase_ = Phase::run; break;
    case Mode::ground:
      if (t - last_moving_ < p_.walk_hold_s) {
        phase_ = Phase::walk;
      } else if (in.root_height_m < stand_height_ - p_.squat_depth_m) {
        phase_ = Phase::squat;
      } else {
        phase_ = Phase::stand;
        const double dt = t - last_.time_s;
        if (p_.stand_track_s > 0 && dt > 0 && std::abs(in.root_height_m - stand_height_) < 3.0 * p_.stand_tolerance_m) {
          stand_height_ += std::min(1.0, dt / p_.stand_track_s) * (in.root_height_m - stand_height_);
        }
      }
      break;
  }
  last_ = in;
  return phase_;
}

void label_countermovements(const std::vector<double>& time_s, const std::vector<double>& depth_m,
                            std::vector<Phase>& phase, const CountermovementParams& p) {
  const std::size_t n = std::min({time_s.size(), depth_m.size(), phase.size()});
  for (std::size_t i = 1; i < n; ++i) {
    if (phase[i] != Phase::flight || phase[i - 1] == Phase::flight) continue;
    // Back from the flight: first the extension (the root may stand higher than when standing, on the toes),
    // then the dip below the standing height; the countermovement began where the dip began.
    bool dipped = false;
    std::size_t begin = i;
    for (std::size_t j = i; j-- > 0;) {
      if (phase[j] == Phase::flight || phase[j] == Phase::landing || time_s[i] - time_s[j] > p.max_s) break;
      const bool low = depth_m[j] > p.tolerance_m;
      if (dipped && !low) {
        begin = j + 1;
        break;
      }
      dipped = dipped || low;
    }
    if (begin == i) continue;  // no dip that began from standing within max_s: leave the detector's labels
    for (std::size_t j = begin; j < i; ++j) {
      if (phase[j] != Phase::flight) phase[j] = Phase::jump;
    }
  }
}

void label_squats(const std::vector<double>& depth_m, std::vector<Phase>& phase, double tolerance_m) {
  const std::size_t n = std::min(depth_m.size(), phase.size());
  auto low = [&](std::size_t j) { return depth_m[j] > tolerance_m; };
  for (std::size_t i = 0; i < n; ++i) {
    if (phase[i] != Phase::squat) continue;
    for (std::size_t j = i; j-- > 0 && phase[j] == Phase::stand && low(j);) phase[j] = Phase::squat;
    std::size_t k = i;
    while (k < n && phase[k] == Phase::squat) ++k;
    for (; k < n && phase[k] == Phase::stand && low(k); ++k) phase[k] = Phase::squat;
    i = k;
  }
}

void label_short_flights(const std::vector<double>& time_s, std::vector<Phase>& phase, double min_flight_s) {
  const std::size_t n = std::min(time_s.size(), phase.size());
  for (std::size_t i = 0; i < n;) {
    if (phase[i] != Phase::flight) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && phase[j] == Phase::flight) ++j;
    // The airborne stretch ends at the first sample after the run (the detector's landing frame).
    const double end = j < n ? time_s[j] : time_s[j - 1];
    const bool landed = j < n && phase[j] == Phase::landing;
    if (end - time_s[i] < min_flight_s - 1e-9 && !landed) {
      const Phase before = i > 0 ? phase[i - 1] : Phase::stand;
      for (std::size_t k = i; k < j; ++k) phase[k] = before;
    }
    i = j;
  }
}

}  // namespace mmocap::gait
