#pragma once
// The stances the foot strapdown's still test misses: a foot that rolls through its contact (heel to toe without
// standing flat) or a running foot (contacts under 200 ms, impacts over 10 g) is never still for 50 ms, but in
// each gait cycle there is an instant where its sensor moves least. Offline (the whole series at once): this
// finds one such instant per gait cycle inside the long swings of the still test (displacement/foot_ins.hpp), so
// that the feet's pipeline can take the foot's velocity as zero there (pipeline/feet_estimate.hpp) or at least
// end a stride there. Not in the paper; docs/GAIT.md, "Rolling and running feet".
//
// The statistic, per sample, is SHOE's (Skog et al. 2010, a generalized likelihood ratio of "at rest") on the
// magnitudes: T = |omega|^2 / sigma_w^2 + (|f| - g)^2 / sigma_a^2, omega in rad/s, f in m/s^2 (S), g the foot's
// own |f| while it stands. A gait cycle's contact is where T's mean over cycle_window_s is least within
// +-min_separation_s and T's mean rises to at least rise_factor times that on both sides within
// +-swing_search_s (a swing before and after: a foot that turns steadily, or a pause, has no cycle); the
// instant is the least of T's mean over instant_window_s within +-instant_search_s of it. The acceleration
// term is what finds a running foot's contact: its angular rate is least late in the swing, before the foot
// lands (0.4-0.7 m/s there on the CMU runs), and its |f| is near g only around the contact's least speed.
// Only swings of at least min_swing_s are searched (a walking swing is 0.35-0.6 s, a stride with a missed
// stance over 0.8 s), and an instant is at least edge_s from the still test's stances.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "mmocap/core/recording.hpp"

namespace mmocap::displacement {

struct RollingRestParams {
  double min_swing_s = 0.7;          // a swing of the still test this long or longer is searched, s
  double sigma_gyro_rad_s = 1.0;     // sigma_w of the statistic, rad/s
  double sigma_acc_m_s2 = 4.0;       // sigma_a of the statistic, m/s^2
  double cycle_window_s = 0.1;       // T's mean over this finds the contact, s
  double instant_window_s = 0.025;   // ... and over this its instant, s
  double min_separation_s = 0.25;    // one contact within +- this (strides shorter than 0.5 s are not found), s
  double swing_search_s = 0.6;       // the swings on either side are within +- this, s
  double rise_factor = 4.0;          // T's mean over the cycle window rises this much in each swing
  double min_swing_statistic = 9.0;  // ... and at least to this (3 rad/s alone), 1
  double instant_search_s = 0.1;     // the instant is within +- this of the contact's centre, s
  double edge_s = 0.15;              // at least this far from the still test's stances, s
  // Where the strapdown integrates through an instant (pipeline/feet_estimate.hpp), the instant moves to the
  // least speed of the drift-corrected strapdown within +-instant_search_s, and ends a stride only if that is
  // below this (a swing's turning point is not a contact), m/s.
  double max_stride_end_speed_mps = 0.5;
};

// The samples, one per gait cycle, where the foot moves least inside the still test's swings of at least
// min_swing_s. `standing` is the still test's (FootIns::standing() per sample), `g_mps2` the foot's |f| at rest.
// Samples without accelerometer or gyroscope are not candidates. Sorted by index.
std::vector<std::size_t> find_rolling_rest(const std::vector<double>& time_s, const std::vector<ImuSample>& imu,
                                           const std::vector<std::uint8_t>& standing, double g_mps2,
                                           const RollingRestParams& params = {});

// The statistic T of one sample (NaN without accelerometer and gyroscope), as find_rolling_rest takes it.
double rolling_rest_statistic(const ImuSample& s, double g_mps2, const RollingRestParams& params);

// How far beyond a swing of the still test its search looks (swing_search_s and the windows' half widths), s.
double rolling_rest_margin_s(const RollingRestParams& params);

// find_rolling_rest over a window of a longer series, to the bit (pipeline/feet_stream.hpp): only the swings
// that begin at the window's samples [from, to) are searched, each of which the window holds whole with the
// standing sample before and after it (where the series has one) and rolling_rest_margin_s of samples beyond;
// `stat_sum_before` is the sum, in order, of the finite statistics of the series' samples before the window (so
// that the window's means are the whole series'). Indices are the window's; the buffers (and the answer, `out`)
// are `work`'s, reused from call to call.
struct RollingRestWork {
  std::vector<double> stat, cycle, instant, to_stance, sum;
  std::vector<std::size_t> count, out;
};
const std::vector<std::size_t>& find_rolling_rest_window(const std::vector<double>& time_s,
                                                         const std::vector<ImuSample>& imu,
                                                         const std::vector<std::uint8_t>& standing, double g_mps2,
                                                         const RollingRestParams& params, double stat_sum_before,
                                                         std::size_t from, std::size_t to, RollingRestWork& work);

}  // namespace mmocap::displacement
