#pragma once
// Gait pattern detection (paper II.B.1): walking or jumping, from the root's vertical specific force, with the
// feet's accelerations as the constraint that keeps a fast squat from being called a jump. Streaming: one
// update() per frame, constant memory, no allocation.
//
// The paper's rule, per sample: when the root's vertical acceleration has risen to 15 m/s^2 (the push-off),
// look for a falling edge (two consecutive drops of more than 5 m/s^2); its start is the begin of jump (BoJ).
// After it, a rising edge (+10 then +7 m/s^2) is the end of jump (EoJ). Per-sample differences mean nothing
// without a rate, so here (docs/METHOD.md, "Gait pattern"):
//  - the edges are slopes in m/s^3, taken over a window of edge_window_s, with the paper's numbers read at
//    100 Hz (5 m/s^2 per 10 ms = 500 m/s^3; the rising edge's 7 and 10 -> 700 m/s^3);
//  - a level crossing backs each edge up, so that a smooth push-off or landing is still seen: the root is
//    airborne once its vertical specific force is below flight_acc (free fall reads 0), whatever the slope
//    was, and lands when the force rises past land_acc or a steep rising edge is seen;
//  - the feet's constraint: an airborne stretch is a flight (a jump) only if at some frame of it every foot's
//    |f| is outside [g-e, g+e] (a foot on the ground carries at least its own weight; a foot in the air reads
//    only its motion relative to the falling body). Until then it keeps the label it began with (jump after a
//    push-off, else the ground phase); if the root lands before that, it was a squat's drop (or a hard step)
//    and is no jump; so is a flight that lands within min_flight_s (the root's force dips below flight_acc for
//    20-30 ms where a foot spins on the floor: CMU 131_01's turns, whose foot sensor at 17 rad/s reads 3 g of
//    centripetal force, out of the band). The feet cannot decide at take-off itself: a
//    foot leaving the ground still reads about g for a few samples.
// Phases: stand and walk on the ground (walk while a foot has moved within walk_hold_s), squat (feet still
// and the root lower than its standing height by squat_depth_m), jump = push-off from BoJ to take-off, flight,
// landing from EoJ until the feet are still and the root is back up within stand_tolerance_m of its standing
// height (the body has straightened out of the landing's crouch), or landing_max_s has passed.
// Rebounds: a landing that has carried the body (the root's force above g) may take off again at once (hops,
// rope jumps, running): the next flight starts from the landing as from the ground. A rebound candidate the
// feet never confirm (the root's force dips while the body rises out of the landing's crouch) was no flight:
// the landing goes on from where it began.
// Running: a stride is a flight that leaves from one foot, the other one in the air (its contact run_gap_m
// above the take-off foot's at the last stance frame), and lands on the other foot (the lower contact at
// touch-down, the first one again run_gap_m higher). Hops leave from and land on the same foot or on both.
// After a running stride the phase is `run` (stance and flights) until a stance lasts longer than
// run_stance_max_s or a flight is a hop; a running stride's flight is no jump (jumps() does not count it).
// Offline, label_countermovements() extends the push-off back over the countermovement before each flight.

#include <array>
#include <vector>

#include "mmocap/core/physics.hpp"
#include "mmocap/core/trajectory.hpp"

namespace mmocap::gait {

struct GaitPatternParams {
  double gravity_mps2 = kGravity_mps2;  // g
  double arm_acc_mps2 = 15.0;       // root's vertical specific force that arms the jump search (paper: 15 m/s^2)
  double arm_hold_s = 0.6;          // how long an arming stays valid, s
  double fall_slope_mps3 = -500.0;  // falling edge: slope below this (paper: -5 m/s^2 per sample at 100 Hz)
  double rise_slope_mps3 = 700.0;   // rising edge at landing (paper: +7 and +10 m/s^2 per sample at 100 Hz)
  double edge_window_s = 0.02;      // the slope is the change over this window (two samples at 100 Hz)
  double flight_acc_mps2 = 3.0;     // flight: root's vertical specific force below this (free fall reads 0)
  double land_acc_mps2 = 5.0;       // end of flight: root's vertical specific force above this
  // The same for a flight (confirmed by the feet and min_flight_s long), m/s^2: it lands when the legs take the
  // weight (the force back near g), not when the pelvis reads 5 m/s^2 in the air (the CMU clips' markers are not
  // ballistic, 5-10 m/s^2 through their flights: touch-downs seen early, the chain standing on a foot still in the
  // air). A shorter or unconfirmed stretch keeps land_acc_mps2, and so does a flight whose foot has read its
  // impact (land_impact_mps3). <= 0 (the default): land_acc_mps2 for all; 9 with min_flight_s 0.07 helps CMU 16_06
  // and 16_35 but costs the run scenario's Est 6 mm and point-sampled 09_03 3-5 mm (docs/METHOD.md, "Landing");
  // a value under land_acc_mps2 would land confirmed flights earlier still.
  double land_confirmed_acc_mps2 = 0.0;
  // A flight held so lands at land_acc_mps2 all the same once a foot's |f| has risen faster than this within the
  // last edge_window_s: the impact of touch-down on the landing foot's sensor (the simulated run's pelvis is
  // ballistic and has no impact, its force rises 0 -> 3 -> 6 -> 8 -> 11 m/s^2 per 10 ms with the foot already down,
  // while its landing foot reads a step of 25-50 m/s^2 within 10 ms; the CMU clips' swinging feet rise by at most
  // ~12 m/s^2 per 10 ms in the air). Only with land_confirmed_acc_mps2 > 0; <= 0: the force alone. m/s^3
  double land_impact_mps3 = 1500.0;
  double foot_band_mps2 = 2.5;      // e of the paper: a foot with | |f| - g | < e may be on the ground
  double push_max_s = 0.6;          // a push-off that does not take off within this is no jump, s
  double min_flight_s = 0.05;       // an airborne stretch shorter than this is no flight (a hop of 3 mm), s
  double landing_max_s = 1.5;       // the landing phase ends at the latest after this, s
  double landing_min_s = 0.1;       // and lasts at least this, s
  double stand_tolerance_m = 0.01;  // landing ends once the root is back within this of its standing height, m
  double stand_track_s = 2.0;       // the standing height follows the chain's root height while `stand` and
                                    // within 3 stand_tolerance_m of it (a drift, not a descent), s
  double still_acc_mps2 = 1.0;      // a foot is still when | |f| - g | is below this ...
  double still_gyr_radps = 1.0;     // ... and |omega| below this
  double walk_hold_s = 0.6;         // walking while a foot moved within this, s
  double squat_depth_m = 0.10;      // root this much below its standing height with still feet: squat
  double run_gap_m = 0.03;          // a stance is on one foot when the other contact is this much higher, m
  double run_stance_max_s = 0.5;    // running ends with a stance longer than this, s
};

struct GaitInput {
  double time_s = 0.0;
  double f_W_root_z_mps2 = 0.0;               // root's specific force, vertical component in W (reads +g at rest)
  std::array<double, 2> foot_acc_norm_mps2{};  // |f_S| of each foot's sensor, indexed by Side
  std::array<double, 2> foot_gyr_norm_radps{}; // |omega_S| of each foot's sensor
  double root_height_m = 0.0;                  // root above the lower contact point, from the chain
  std::array<double, 2> contact_z_m{};         // each foot's contact point relative to the root, W z, m
};

struct GaitEvents {
  bool begin_of_jump = false;   // BoJ at this frame
  bool take_off = false;        // flight starts at this frame
  bool end_of_jump = false;     // EoJ (touch-down) at this frame
  // An airborne stretch ended at this frame without being a flight: the root read free fall while a foot was
  // on the ground, or for less than min_flight_s (a fast squat's drop, a foot spinning on the floor).
  bool false_flight = false;
};

class GaitPatternDetector {
 public:
  explicit GaitPatternDetector(const GaitPatternParams& params = {}) : p_(params) {}
  // One frame. NaN inputs are replaced by the last finite ones.
  Phase update(const GaitInput& in);
  Phase phase() const { return phase_; }
  const GaitEvents& events() const { return events_; }
  std::size_t jumps() const { return jumps_; }  // flights detected so far
  // The root is in free fall (a flight, or a candidate the feet have not yet confirmed): the displacement
  // integrates the root's acceleration while this holds.
  bool airborne() const { return mode_ == Mode::flight; }
  bool running() const { return running_; }  // the last flight was a running stride
  bool in_flight() const { return mode_ == Mode::flight && confirmed_; }  // a confirmed flight
  // The root's standing height above the lower contact: the first frame's, then followed (stand_track_s) while
  // the phase is `stand`, so that the chain's slow height drift is not taken for a squat. m
  double stand_height_m() const { return stand_height_; }

 private:
  enum class Mode { ground, push, flight, landing, run };
  static constexpr std::size_t kRing = 64;  // past samples of the root's force kept for the slope

  double slope_over_window(double t, double value) const;
  void push_history(double t, double value);

  GaitPatternParams p_;
  Mode mode_ = Mode::ground;
  Phase phase_ = Phase::stand;
  GaitEvents events_;
  std::size_t jumps_ = 0;
  bool started_ = false;
  bool confirmed_ = false;
  bool loaded_ = false;           // since touch-down the root's force has been above g (a rebound may follow)
  bool running_ = false;          // the last confirmed flight was a running stride
  bool counted_ = false;          // the current flight is counted in jumps_
  bool takeoff_single_ = false;   // the current flight left from one foot (the other run_gap_m higher)
  Side takeoff_side_ = Side::left;  // the lower contact at take-off
  bool resume_landing_ = false;  // the airborne candidate left from a landing: if it is no flight, the landing
  double resume_since_ = 0.0;    // goes on (from when it began)
  GaitInput last_{};
  double armed_until_ = -1e300;
  double last_impact_ = -1e300;  // the last frame a foot's |f| rose faster than land_impact_mps3, s
  double mode_since_ = 0.0;
  double last_moving_ = -1e300;
  double stand_height_ = 0.0;
  std::array<double, kRing> hist_t_{};
  std::array<double, kRing> hist_v_{};
  std::size_t hist_n_ = 0;
  std::size_t hist_head_ = 0;
};

// Offline relabelling of the push-off (docs/METHOD.md, "Gait pattern"). A jump begins with a countermovement:
// the root goes down and comes back up before it leaves the ground. While it happens nothing tells it from a
// squat (both arm the search, and the paper's BoJ, the falling edge, is only the last few tens of
// milliseconds before take-off), but once a flight has followed it is known to have been a push-off. So, for
// each flight, the samples before it are labelled `jump` back to where the root began to go down from its
// standing height (by more than tolerance_m; the extension just before take-off may be higher than standing,
// on the toes). At most max_s back, never across another flight or landing; where no such dip is found the
// detector's labels stay.
// phase, time_s and depth_m are parallel (one per sample); depth_m is how far the root is below its standing
// height (GaitPatternDetector::stand_height_m() minus the root's height above the lower contact), m.
// Likewise a squat: the streaming label needs the root 10 cm down (squat_depth_m), but the squat is the whole
// way down and up. Each run of `squat` is extended backwards and forwards over `stand` samples while the root
// is more than tolerance_m below its standing height.
// Offline: a run of `flight` that the detector did not follow by `landing` and that lasted less than
// min_flight_s (to the next sample) was no flight: it takes the label of the sample before it. time_s and phase
// are parallel.
void label_short_flights(const std::vector<double>& time_s, std::vector<Phase>& phase, double min_flight_s);

void label_squats(const std::vector<double>& depth_m, std::vector<Phase>& phase, double tolerance_m = 0.01);

struct CountermovementParams {
  double tolerance_m = 0.01;  // the countermovement starts where the root leaves its standing height by this, m
  double max_s = 1.5;         // longest countermovement looked for, s
};
void label_countermovements(const std::vector<double>& time_s, const std::vector<double>& depth_m,
                            std::vector<Phase>& phase, const CountermovementParams& params = {});

}  // namespace mmocap::gait
