#include "mmocap/gait/strides.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace mmocap::gait {

namespace {

struct Stance {
  std::size_t begin = 0, end = 0;  // first and last standing sample
  std::size_t mid_in = 0;          // the stride that ends here ends at the least angular rate of the stance's start
  std::size_t mid_out = 0;         // the stride that starts here starts at the least rate of the stance's end
};

// A stance longer than this is a pause: the strides around it end and start within this much of its edges.
constexpr double kLongStance_s = 1.0;

std::vector<Stance> find_stances(const std::vector<double>& time_s, const std::vector<std::uint8_t>& contact,
                                 const std::vector<ImuSample>& imu, double min_swing_s) {
  std::vector<Stance> out;
  const std::size_t n = contact.size();
  for (std::size_t i = 0; i < n;) {
    if (!contact[i]) {
      ++i;
      continue;
    }
    Stance s;
    s.begin = i;
    // The stance goes on over breaks shorter than a swing (the foot's stillness flickers while it rolls).
    std::size_t last = i;
    while (i < n) {
      if (contact[i]) {
        last = i++;
        continue;
      }
      std::size_t j = i;
      while (j < n && !contact[j]) ++j;
      if (j == n || time_s[j] - time_s[last] >= min_swing_s) break;
      i = j;
    }
    i = last + 1;
    s.end = last;
    auto least_rate = [&](double from_s, double to_s) {
      double best = INFINITY;
      std::size_t at = (s.begin + s.end) / 2;
      for (std::size_t j = s.begin; j <= s.end; ++j) {
        const double w = imu[j].gyr_S.norm();
        if (contact[j] && time_s[j] >= from_s && time_s[j] <= to_s && std::isfinite(w) && w < best) {
          best = w;
          at = j;
        }
      }
      return at;
    };
    const double t0 = time_s[s.begin], t1 = time_s[s.end];
    s.mid_in = least_rate(t0, std::min(t1, t0 + kLongStance_s / 2));
    s.mid_out = least_rate(std::max(t0, t1 - kLongStance_s / 2), t1);
    out.push_back(s);
  }
  return out;
}

// Each swing's vote on the sign of the sagittal rate's axis: the middle half of every swing is the dorsiflexion
// (the push-off before it and the foot's slap onto its sole after it are plantarflexion, and either may be the
// swing's largest rate), so +1 where it is mostly positive about `axis` (the axis is to be turned), keyed by the
// time the swing's stride starts (its first stance's mid_out).
std::vector<SwingVote> swing_votes(const std::vector<double>& time_s, const std::vector<ImuSample>& imu,
                                   const std::vector<Stance>& stances, const Eigen::Vector3d& axis) {
  std::vector<SwingVote> out;
  for (std::size_t k = 0; k + 1 < stances.size(); ++k) {
    const std::size_t a = stances[k].end + 1, b = stances[k + 1].begin;
    if (b <= a) continue;
    double sum = 0.0;
    for (std::size_t i = a + (b - a) / 4; i < b - (b - a) / 4; ++i) {
      const double r = imu[i].gyr_S.dot(axis);
      if (std::isfinite(r)) sum += r;
    }
    out.push_back({time_s[stances[k].mid_out], sum > 0 ? 1.0 : (sum < 0 ? -1.0 : 0.0)});
  }
  return out;
}

// The sagittal rate's axis in S: the gyroscope's principal axis over the swings, signed so that the swings'
// middles (the dorsiflexion) are mostly negative.
Eigen::Vector3d sagittal_axis(const std::vector<double>& time_s, const std::vector<std::uint8_t>& contact,
                              const std::vector<ImuSample>& imu, const std::vector<Stance>& stances) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < contact.size(); ++i) add_swing_scatter(m, contact[i], imu[i].gyr_S);
  const Eigen::Vector3d axis = principal_axis(m);
  double votes = 0.0;
  for (const SwingVote& v : swing_votes(time_s, imu, stances, axis)) votes += v.vote;
  return votes > 0 ? (-axis).eval() : axis;
}

double horizontal(const Eigen::Vector3d& d) { return std::hypot(d.x(), d.y()); }

// The IC follows the swing's last dip of the sagittal rate below this fraction of the mid-swing's, 1.
constexpr double kIcLobeDepth = 0.2;

// A stride is swing to swing: two stances closer than min_length_m (horizontally, stance middle to middle) are
// one contact that the foot never left (a contact's drift between a rolling foot's least-motion instants, a
// shuffle, a turn on the spot), merged: the stride into it ends at the first one, the one out of it starts at
// the last one.
void merge_stances_without_stride(std::vector<Stance>& st, const std::vector<Eigen::Vector3d>& p, double min_length_m) {
  std::size_t kept = 0;
  for (std::size_t k = 1; k < st.size(); ++k) {
    Stance& a = st[kept];
    if (horizontal(p[st[k].mid_in] - p[a.mid_out]) < min_length_m) {
      a.end = st[k].end;
      a.mid_out = st[k].mid_out;
    } else {
      st[++kept] = st[k];
    }
  }
  if (!st.empty()) st.resize(kept + 1);
}

}  // namespace

void add_swing_scatter(Eigen::Matrix3d& scatter, std::uint8_t contact, const Eigen::Vector3d& gyr_S) {
  if (!contact && gyr_S.allFinite()) scatter += gyr_S * gyr_S.transpose();
}

Eigen::Vector3d principal_axis(const Eigen::Matrix3d& scatter) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  return eig.eigenvectors().col(2);
}

std::vector<Stride> find_strides(const Trajectory& traj, const Recording& rec, bool feet_apart_known,
                                 const StrideParams& params, const GivenAxes* given) {
  std::vector<Stride> out;
  std::array<std::vector<Stance>, 2> stances;
  for (Side side : kSides) {
    const auto& contact = traj.contact[index(side)];
    const auto& p = traj.p_W_foot[index(side)];
    const auto& q = traj.q_WB[index(foot(side))];
    const SensorSeries* series = rec.find(name(foot(side)));
    const std::size_t n = traj.size();
    if (series == nullptr || contact.size() != n || p.size() != n || q.size() != n || series->samples.size() != n) {
      continue;
    }
    const auto& imu = series->samples;
    stances[index(side)] = find_stances(traj.time_s, contact, imu, params.min_swing_s);
    merge_stances_without_stride(stances[index(side)], p, params.min_length_m);
    const auto& st = stances[index(side)];
    const std::optional<Eigen::Vector3d> fixed = given ? given->axis_S[index(side)] : std::nullopt;
    if (fixed && given->votes) given->votes->at(index(side)) = swing_votes(traj.time_s, imu, st, *fixed);
    const Eigen::Vector3d axis = fixed ? *fixed : sagittal_axis(traj.time_s, contact, imu, st);
    auto rate = [&](std::size_t i) {
      const double r = imu[i].gyr_S.dot(axis);
      return std::isfinite(r) ? r : 0.0;
    };
    const auto& t = traj.time_s;
    for (std::size_t k = 0; k + 1 < st.size(); ++k) {
      const Stance& a = st[k];
      const Stance& b = st[k + 1];
      Stride s;
      s.foot = side;
      s.start_s = t[a.mid_out];
      s.end_s = t[b.mid_in];
      s.time_s = s.end_s - s.start_s;
      const Eigen::Vector3d d = p[b.mid_in] - p[a.mid_out];
      s.length_m = horizontal(d);
      if (s.time_s > params.max_stride_s) continue;
      std::size_t mid_swing = a.end + 1;
      for (std::size_t i = a.end + 1; i < b.begin; ++i) {
        if (rate(i) < rate(mid_swing)) mid_swing = i;
      }
      // The swing is the dorsiflexion around the mid-swing: TC where r falls through zero before it, IC where it
      // rises through zero after it (linear between the samples).
      auto crossing = [&](std::size_t i) {  // r(i) and r(i + 1) on either side of zero
        const double r0 = rate(i), r1 = rate(i + 1);
        const double f = r0 != r1 ? std::clamp(r0 / (r0 - r1), 0.0, 1.0) : 0.0;
        return t[i] + f * (t[i + 1] - t[i]);
      };
      std::size_t tc = mid_swing;
      while (tc > a.mid_out && rate(tc - 1) <= 0.0) --tc;
      s.tc_s = tc > a.mid_out ? crossing(tc - 1) : t[a.end];
      // The IC's dorsiflexion is the swing's last dip below kIcLobeDepth of the mid-swing's rate (a foot that
      // turns back and forth in its swing has more than one: CMU 131_01's right foot dips to -6 and -5.8 rad/s,
      // and the first rise through zero is 0.39 s before the contact).
      std::size_t ic = mid_swing;
      for (std::size_t i = mid_swing + 1; i < b.begin; ++i) {
        if (rate(i) <= kIcLobeDepth * rate(mid_swing)) ic = i;
      }
      while (ic + 1 < b.mid_in && rate(ic + 1) <= 0.0) ++ic;
      s.ic_s = ic + 1 < b.mid_in ? crossing(ic) : t[b.begin];
      if (b.begin == b.end) {
        // A one-sample stance is a rolling or running foot's least-motion instant (displacement/rolling_rest.hpp),
        // inside its contact. The IC is the touch-down's impact: the greatest specific force between the last rise
        // of r through zero before the instant (or the mid-swing) and the instant. The rise alone is a walking
        // foot's heel strike but 0.3 s early on a running foot, which turns the other way after it (CMU 09_03).
        std::size_t j = b.begin;
        while (j > mid_swing + 1 && !(rate(j - 1) <= 0.0 && rate(j) > 0.0)) --j;
        std::size_t impact = b.begin;
        double most = 0.0;
        for (std::size_t i = j - 1; i < b.begin; ++i) {
          const double f = imu[i].acc_S.norm();
          if (std::isfinite(f) && f > most) {
            most = f;
            impact = i;
          }
        }
        s.ic_s = t[impact];
      }
      s.swing_s = s.ic_s - s.tc_s;
      s.stance_s = s.time_s - s.swing_s;
      s.cadence_spm = 120.0 / s.time_s;
      s.speed_mps = s.length_m / s.time_s;
      double clearance = 0.0;
      for (std::size_t i = a.end + 1; i < b.begin; ++i) {
        const double f = (t[i] - s.start_s) / s.time_s;
        clearance = std::max(clearance, p[i].z() - (p[a.mid_out].z() + f * d.z()));
      }
      s.clearance_m = clearance;
      const Eigen::Matrix3d R = (q[b.mid_in] * q[a.mid_out].conjugate()).toRotationMatrix();
      s.turning_rad = std::atan2(R(1, 0), R(0, 0));
      out.push_back(s);
    }
  }
  if (feet_apart_known) {
    for (Stride& s : out) {
      const Side o = other(s.foot);
      const auto& p = traj.p_W_foot[index(s.foot)];
      const auto& po = traj.p_W_foot[index(o)];
      if (po.empty()) continue;
      const auto& t = traj.time_s;
      const auto i0 = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), s.start_s) - t.begin());
      const auto i1 = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), s.end_s) - t.begin());
      const Eigen::Vector2d a = p[i0].head<2>(), d = p[i1].head<2>() - a;
      for (const Stance& c : stances[index(o)]) {
        if (t[c.mid_in] <= s.start_s || t[c.mid_in] >= s.end_s || d.norm() <= 0) continue;
        const Eigen::Vector2d r = po[c.mid_in].head<2>() - a;
        s.width_m = std::abs(d.x() * r.y() - d.y() * r.x()) / d.norm();
        break;
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Stride& a, const Stride& b) { return a.start_s < b.start_s; });
  return out;
}

}  // namespace mmocap::gait
