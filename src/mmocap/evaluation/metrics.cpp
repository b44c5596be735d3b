#include "mmocap/evaluation/metrics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "mmocap/core/error.hpp"
#include "mmocap/evaluation/align.hpp"

namespace mmocap::evaluation {

namespace {

constexpr std::array<std::string_view, 3> kAlignmentNames = {"none", "start", "start+yaw"};

// Index of the last truth sample at or before t (t inside the truth's span).
std::size_t lower_index(const std::vector<double>& time_s, double t) {
  auto it = std::upper_bound(time_s.begin(), time_s.end(), t);
  if (it == time_s.begin()) return 0;
  return static_cast<std::size_t>(it - time_s.begin()) - 1;
}

struct Pair {
  std::size_t est;     // estimate sample
  std::size_t near;    // nearest truth sample
  Eigen::Vector3d p_true;
};

}  // namespace

std::string_view name(Alignment a) { return kAlignmentNames[static_cast<std::size_t>(a)]; }

std::optional<Alignment> find_alignment(std::string_view text) {
  for (std::size_t i = 0; i < kAlignmentNames.size(); ++i) {
    if (kAlignmentNames[i] == text) return static_cast<Alignment>(i);
  }
  return std::nullopt;
}

std::optional<Support> truth_support(const Trajectory& truth, std::size_t i) {
  if (truth.support.size() == truth.size()) return truth.support[i];
  const auto& cl = truth.contact[index(Side::left)];
  const auto& cr = truth.contact[index(Side::right)];
  if (cl.size() != truth.size() || cr.size() != truth.size()) return std::nullopt;
  if (cl[i] && cr[i]) return Support::both;
  if (cl[i]) return Support::left;
  if (cr[i]) return Support::right;
  return Support::none;
}

namespace {

Trajectory turned(const Trajectory& t, double yaw_rad, const Eigen::Vector3d& before, const Eigen::Vector3d& after) {
  Trajectory out = t;
  const Eigen::Quaterniond q_turn(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  for (auto& p : out.p_W_root) p = q_turn * (p + before) + after;
  for (auto& seg : out.q_WB) {
    for (auto& q : seg) q = q_turn * q;
  }
  return out;
}

}  // namespace

Trajectory aligned(const Trajectory& t, const AlignmentUsed& a) {
  return turned(t, a.yaw_rad, Eigen::Vector3d::Zero(), a.offset_m);
}

Trajectory unaligned(const Trajectory& truth, const AlignmentUsed& a) {
  return turned(truth, -a.yaw_rad, -a.offset_m, Eigen::Vector3d::Zero());
}

Metrics evaluate(const Trajectory& estimate, const Trajectory& truth, Alignment alignment) {
  if (estimate.size() == 0) throw InputError("evaluate: the estimate has no samples");
  if (truth.size() == 0) throw InputError("evaluate: the truth has no samples");
  const double t0 = truth.time_s.front();
  const double t1 = truth.time_s.back();
  std::vector<Pair> pairs;
  pairs.reserve(estimate.size());
  for (std::size_t k = 0; k < estimate.size(); ++k) {
    const double t = estimate.time_s[k];
    if (t < t0 - 1e-9 || t > t1 + 1e-9) continue;
    const std::size_t i = lower_index(truth.time_s, t);
    Pair p{k, i, truth.p_W_root[i]};
    if (i + 1 < truth.size()) {
      const double span = truth.time_s[i + 1] - truth.time_s[i];
      const double u = span > 0 ? std::clamp((t - truth.time_s[i]) / span, 0.0, 1.0) : 0.0;
      p.p_true = (1.0 - u) * truth.p_W_root[i] + u * truth.p_W_root[i + 1];
      p.near = u > 0.5 ? i + 1 : i;
    }
    pairs.push_back(p);
  }
  if (pairs.empty()) {
    throw InputError("evaluate: the estimate (" + std::to_string(estimate.time_s.front()) + " .. " +
                     std::to_string(estimate.time_s.back()) + " s) and the truth (" + std::to_string(t0) + " .. " +
                     std::to_string(t1) + " s) do not overlap in time");
  }

  Metrics m;
  m.alignment.kind = alignment;
  m.samples = pairs.size();
  const Eigen::Vector3d e0 = estimate.p_W_root[pairs.front().est];
  const Eigen::Vector3d g0 = pairs.front().p_true;
  if (alignment == Alignment::start_yaw) {
    // The project's one start+yaw alignment (evaluation/align.hpp), on the time-matched pairs.
    std::vector<Eigen::Vector3d> est_p, true_p;
    est_p.reserve(pairs.size());
    true_p.reserve(pairs.size());
    for (const Pair& p : pairs) {
      est_p.push_back(estimate.p_W_root[p.est]);
      true_p.push_back(p.p_true);
    }
    m.alignment.yaw_rad = best_constant_yaw(est_p, true_p);
  }
  const Eigen::Matrix3d R = Eigen::AngleAxisd(m.alignment.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // p_aligned = R (p - e0) + g0 = R p + offset
  m.alignment.offset_m = alignment == Alignment::none ? Eigen::Vector3d::Zero() : Eigen::Vector3d(g0 - R * e0);

  Eigen::Vector3d sq = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_err = Eigen::Vector3d::Zero();
  for (const Pair& p : pairs) {
    const Eigen::Vector3d pa = R * estimate.p_W_root[p.est] + m.alignment.offset_m;
    last_err = pa - p.p_true;
    sq += last_err.cwiseAbs2();
  }
  const double n = static_cast<double>(pairs.size());
  m.rmse_m = (sq / n).cwiseSqrt();
  m.rmse_horizontal_m = std::sqrt((sq.x() + sq.y()) / n);
  m.rmse_3d_m = std::sqrt(sq.sum() / n);
  m.end_error_m = last_err.norm();
  m.end_error_horizontal_m = last_err.head<2>().norm();
  for (std::size_t k = 1; k < pairs.size(); ++k) {
    m.distance_m += (pairs[k].p_true - pairs[k - 1].p_true).head<2>().norm();
  }
  m.end_error_percent = m.distance_m > 0 ? 100.0 * m.end_error_m / m.distance_m : 0.0;

  if (estimate.phase.size() == estimate.size() && truth.phase.size() == truth.size()) {
    std::size_t same = 0;
    for (const Pair& p : pairs) same += estimate.phase[p.est] == truth.phase[p.near] ? 1 : 0;
    m.phase_agreement = static_cast<double>(same) / n;
  }
  if (estimate.support.size() == estimate.size() && truth_support(truth, 0)) {
    const bool has_phase = truth.phase.size() == truth.size();
    std::size_t total = 0;
    std::size_t ok = 0;
    std::size_t strict = 0;
    for (const Pair& p : pairs) {
      if (has_phase && truth.phase[p.near] != Phase::walk) continue;
      const Support t = *truth_support(truth, p.near);
      const Support e = estimate.support[p.est];
      ++total;
      strict += e == t ? 1 : 0;
      const bool good = t == Support::both ? (e != Support::none) : e == t;
      ok += good ? 1 : 0;
    }
    m.support_samples = total;
    if (total > 0) {
      m.support_agreement = static_cast<double>(ok) / static_cast<double>(total);
      m.support_agreement_strict = static_cast<double>(strict) / static_cast<double>(total);
    }
  }
  return m;
}

}  // namespace mmocap::evaluation
