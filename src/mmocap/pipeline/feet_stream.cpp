#include "mmocap/pipeline/feet_stream.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "mmocap/core/error.hpp"
#include "mmocap/core/physics.hpp"
#include "mmocap/core/sensor_configuration.hpp"
#include "mmocap/displacement/foot_ins.hpp"
#include "mmocap/displacement/rolling_rest.hpp"
#include "mmocap/displacement/swing_smoother.hpp"
#include "mmocap/gait/strides.hpp"
#include "mmocap/orientation/ckf.hpp"
#include "mmocap/pipeline/feet_steps.hpp"

namespace mmocap::pipeline {

namespace {

const Eigen::Quaterniond kNaNQuat(kNaN, kNaN, kNaN, kNaN);

template <typename T>
void drop_front(std::vector<T>& v, std::size_t count) {
  v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(count));
}

// The orientation filter sample by sample, as estimate_orientation() runs it forward.
class Orientation {
 public:
  explicit Orientation(const OrientationConfig& cfg) : f_(cfg.ckf, cfg.earth, cfg.use_mag) {}
  Eigen::Quaterniond update(const ImuSample& s, double t) {
    f_.update(s, started_ ? t - t_prev_ : 0.0);
    started_ = true;
    t_prev_ = t;
    return f_.initialised() ? f_.q_ES() : kNaNQuat;
  }

 private:
  CkfFilter f_;
  bool started_ = false;
  double t_prev_ = 0.0;
};

OrientationConfig foot_orientation(const FeetOptions& options, const SensorSeries& series) {
  OrientationConfig cfg = options.orientation;
  cfg.use_mag = cfg.use_mag && series.has_mag_channels;
  return cfg;
}

// Read 1: the still test's stances of the first strapdown pass (without rolling-rest updates) and the foot's
// |f| while it stands, as estimate_feet()'s first pass finds them.
class StillTest {
 public:
  StillTest(const OrientationConfig& cfg, const FeetOptions& options) : orientation_(cfg), ins_(options.foot_ins) {}
  void push(double t, const ImuSample& s) {
    const Eigen::Quaterniond q = orientation_.update(s, t);
    std::uint8_t standing = 0;
    if (s.has_inertial() && q.coeffs().allFinite()) {
      step_foot(ins_, t, q, s, false, 0.0);
      g_.add(ins_, s);
      standing = ins_.standing() ? 1 : 0;
    } else if (!standing_.empty()) {
      standing = standing_.back();
    }
    standing_.push_back(standing);
    if (standing) {
      swing_start_.reset();
    } else {
      if (!swing_start_) swing_start_ = t;
      longest_swing_s_ = std::max(longest_swing_s_, t - *swing_start_);
    }
  }
  // From the first sample of the still test's longest swing to its last, s (the rolling rest searches only swings
  // of at least min_swing_s).
  double longest_swing_s() const { return longest_swing_s_; }
  double g_mps2() const { return g_.g_mps2(); }
  const std::vector<std::uint8_t>& standing() const { return standing_; }

 private:
  Orientation orientation_;
  displacement::FootIns ins_;
  std::vector<std::uint8_t> standing_;
  StanceGravity g_;
  std::optional<double> swing_start_;
  double longest_swing_s_ = 0.0;
};

// Read 2, ahead of the estimate: the rolling-rest instants, each long swing of the still test searched on a window
// around it (displacement::find_rolling_rest_window), sorted into zero-velocity updates and ends of strides as
// estimate_feet()'s plan does.
class RollingPlan {
 public:
  RollingPlan(const std::vector<std::uint8_t>& standing, double g_mps2, const FeetOptions& options,
              const FeetStreamLimits& limits, std::string where)
      : standing_(standing), g_(g_mps2), params_(*options.rolling_rest), max_swing_s_(options.foot_ins.max_swing_s),
        margin_s_(displacement::rolling_rest_margin_s(params_)), limits_(limits), where_(std::move(where)) {}

  void push(double t, const ImuSample& s) {
    const std::size_t i = next_++;
    if (i >= standing_.size()) {
      throw InputError(fmt::format("{}: the recording changed between its two reads (more than the first read's {} "
                                   "rows): estimate a finished file",
                                   where_, standing_.size()));
    }
    time_.push_back(t);
    imu_.push_back(s);
    stand_.push_back(standing_[i]);
    prefix_.push_back(sum_);
    const double x = displacement::rolling_rest_statistic(s, g_, params_);
    sum_ = sum_ + (std::isfinite(x) ? x : 0.0);  // in the order find_rolling_rest's prefix sums add them
    if (!standing_[i] && (i == 0 || standing_[i - 1])) open_ = i;
    if (standing_[i] && open_) {
      swings_.push_back({*open_, i});
      open_.reset();
    }
    if (open_ && t - time_[*open_ - base_] > limits_.max_open_swing_s) {
      throw NeedsWholeRecording(fmt::format("{}: a swing of the still test longer than {:.0f} s", where_,
                                            limits_.max_open_swing_s));
    }
    while (!swings_.empty() && t > time_[swings_.front().second - base_] + margin_s_) search();
    if (time_.size() >= 2048 && next_ % 512 == 0) trim();
  }
  void finish() {
    if (open_) swings_.push_back({*open_, next_});
    open_.reset();
    while (!swings_.empty()) search();
  }
  // The samples before this one are in no swing still to be searched: their updates are known.
  std::size_t final_before() const {
    std::size_t k = next_;
    if (!swings_.empty()) k = swings_.front().first;
    if (open_) k = std::min(k, *open_);
    return k;
  }
  const std::vector<std::size_t>& zupt() const { return zupt_; }
  const std::vector<std::size_t>& stride_ends() const { return stride_ends_; }

 private:
  void search() {
    const auto [a, b] = swings_.front();
    swings_.erase(swings_.begin());
    if (time_[b - 1 - base_] - time_[a - base_] < params_.min_swing_s) return;
    // The part of the window the search reads: the swing, the standing samples on either side, margin_s_ beyond.
    const std::size_t a_w = a - base_, last_w = b - 1 - base_;
    std::size_t lo = a_w > 0 ? a_w - 1 : 0;
    while (lo > 0 && time_[lo - 1] >= time_[a_w] - margin_s_) --lo;
    std::size_t hi = std::min(last_w + 2, time_.size());
    while (hi < time_.size() && time_[hi] <= time_[last_w] + margin_s_) ++hi;
    const auto part = [&](const auto& from, auto& to) {
      to.assign(from.begin() + static_cast<std::ptrdiff_t>(lo), from.begin() + static_cast<std::ptrdiff_t>(hi));
    };
    part(time_, part_time_);
    part(imu_, part_imu_);
    part(stand_, part_stand_);
    const auto& found = displacement::find_rolling_rest_window(part_time_, part_imu_, part_stand_, g_, params_,
                                                               prefix_[lo], a_w - lo, a_w - lo + 1, work_);
    const auto time = [&](std::size_t j) { return time_[j - base_]; };
    for (std::size_t w : found) {
      const std::size_t i = w + lo + base_;
      (swing_closed(standing_, i, next_, time, max_swing_s_) ? stride_ends_ : zupt_).push_back(i);
    }
  }
  // Drops the samples that no swing still to be searched needs (in batches: each drop moves the window).
  void trim() {
    std::size_t keep = next_;
    if (!swings_.empty()) keep = swings_.front().first;
    if (open_) keep = std::min(keep, *open_);
    const double t_keep = keep < next_ ? time_[keep - base_] : time_.back();
    std::size_t count = 0;
    while (count < time_.size() && base_ + count + 1 < keep && time_[count] < t_keep - margin_s_) ++count;
    if (count < 1024) return;  // the window moves in batches
    drop_front(time_, count);
    drop_front(imu_, count);
    drop_front(stand_, count);
    drop_front(prefix_, count);
    base_ += count;
  }

  const std::vector<std::uint8_t>& standing_;  // the still test's, whole series
  double g_;
  displacement::RollingRestParams params_;
  double max_swing_s_, margin_s_;
  FeetStreamLimits limits_;
  std::string where_;
  std::vector<double> time_;
  std::vector<ImuSample> imu_;
  std::vector<std::uint8_t> stand_;
  std::size_t base_ = 0, next_ = 0;  // the window's first sample, the next sample's number
  std::vector<double> prefix_;  // the sum of the series' finite statistics before each sample of the window
  double sum_ = 0.0;            // ... and before the next sample
  std::vector<double> part_time_;  // the part of the window one search reads (reused)
  std::vector<ImuSample> part_imu_;
  std::vector<std::uint8_t> part_stand_;
  displacement::RollingRestWork work_;
  std::optional<std::size_t> open_;
  std::vector<std::pair<std::size_t, std::size_t>> swings_;  // still to be searched: [a, b)
  std::vector<std::size_t> zupt_, stride_ends_;
};

struct FootRow {
  double t = 0.0;
  ImuSample imu;
  Eigen::Quaterniond q_ES = kNaNQuat;
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  double w = 0.0;
  Eigen::Quaterniond q_nom = Eigen::Quaterniond::Identity();
  std::uint8_t standing = 1;
};

struct OutRow {
  double t = 0.0;
  ImuSample imu;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  std::uint8_t contact = 0;
};

// Read 2, one foot: estimate_feet()'s integrate() (with the plan's updates), the ends of strides moved to the
// least speed near them, and the rotation into W once the first stride is known.
class FootStream {
 public:
  FootStream(const OrientationConfig& cfg, const FeetOptions& options, const std::vector<std::size_t>& zupt,
             const std::vector<std::size_t>& stride_ends, std::size_t smoother_capacity,
             const Eigen::Quaterniond& q_SB, const Eigen::Vector3d& start, double sensor_height_m,
             const FeetStreamLimits& limits, std::string where)
      : orientation_(cfg), options_(options), fp_(options.foot_ins), ins_(fp_), sensor_height_m_(sensor_height_m),
        smoother_(options.swing_smoother, smoother_capacity), zupt_(zupt), stride_ends_(stride_ends), q_SB_(q_SB),
        start_(start), limits_(limits), where_(std::move(where)) {}

  void push(double t, const ImuSample& s) {
    const std::size_t i = next_++;
    FootRow r;
    r.t = t;
    r.imu = s;
    r.q_ES = orientation_.update(s, t);
    while (zupt_at_ < zupt_.size() && zupt_[zupt_at_] < i) ++zupt_at_;
    const bool zupt = zupt_at_ < zupt_.size() && zupt_[zupt_at_] == i;
    if (s.has_inertial() && r.q_ES.coeffs().allFinite()) {
      const FootStep step = step_foot(ins_, t, r.q_ES, s, zupt, sensor_height_m_);
      if (started_ && step.landed) land(step);
      started_ = true;
    } else if (i > 0) {
      const FootRow& prev = rows_.back();
      r.p = prev.p;
      r.standing = prev.standing;
      r.v = prev.v;
      r.w = prev.w;
      r.q_nom = prev.q_nom;
      rows_.push_back(r);
      check_open_swing(t);  // a foot gone silent holds its rows as an open swing does
      return;
    }
    r.p = ins_.position() + shift_;
    r.v = ins_.velocity();
    r.w = ins_.swing_weight();
    r.q_nom = ins_.strapdown_orientation();
    r.standing = ins_.standing() ? 1 : 0;
    rows_.push_back(r);
    if (ins_.standing()) {
      // Everything before this stance is final: a later landing corrects only what follows it.
      for (std::size_t k = 0; k + 1 < rows_.size(); ++k) post(rows_[k]);
      drop_front(rows_, rows_.size() - 1);
      last_stand_ = i;
    } else {
      check_open_swing(t);
    }
  }

  void finish() {
    for (const FootRow& r : rows_) post(r);
    rows_.clear();
    adjust(true);
    for (const FootRow& r : post_) heading(r);
    post_.clear();
    if (!psi_) {
      psi_ = fallback_heading();
      release_held();
    }
  }

  void check(const std::string& source, const std::string& name) const {
    check_foot_ran(source, name, started_, moved_, landings_, swings_, options_);
  }
  std::vector<OutRow>& out() { return out_; }

 private:
  void check_open_swing(double t) const {
    if (t - rows_.front().t > limits_.max_open_swing_s) {
      throw NeedsWholeRecording(fmt::format("{}: a swing (or no samples) longer than {:.0f} s", where_,
                                            limits_.max_open_swing_s));
    }
  }

  // rows_ or post_ for feet_steps.hpp, by the series' sample number: `base` is the vector's first.
  struct Rows {
    std::vector<FootRow>& rows;
    std::size_t base;
    FootRow& at(std::size_t j) const { return rows[j - base]; }
    double t(std::size_t j) const { return at(j).t; }
    const ImuSample& imu(std::size_t j) const { return at(j).imu; }
    bool measured(std::size_t j) const { return at(j).imu.has_inertial() && at(j).q_ES.coeffs().allFinite(); }
    const Eigen::Quaterniond& q_nom(std::size_t j) const { return at(j).q_nom; }
    double w(std::size_t j) const { return at(j).w; }
    Eigen::Vector3d& p(std::size_t j) const { return at(j).p; }
    Eigen::Vector3d& v(std::size_t j) const { return at(j).v; }
    std::uint8_t& standing(std::size_t j) const { return at(j).standing; }
  };

  // integrate()'s landing, over the swing's samples (last_stand_, last].
  void land(const FootStep& step) {
    ++swings_;
    Rows rows{rows_, last_stand_};  // rows_ starts at the last standing sample
    if (correct_landing(rows, last_stand_, next_ - 2, step.epoch, ins_, step.v_rest, smoother_, options_, shift_)) {
      ++landings_;
    }
  }

  // A final row of the strapdown: the ends of strides near it wait for instant_search_s of rows after them.
  void post(const FootRow& r) {
    post_.push_back(r);
    ++posted_;
    adjust(false);
    // Rows no end of a stride can reach any more go on.
    const double reach = options_.rolling_rest ? options_.rolling_rest->instant_search_s : 0.0;
    const double t_now = post_.back().t;
    const double t_next = end_at_ < stride_ends_.size() && stride_ends_[end_at_] < posted_
                              ? post_[stride_ends_[end_at_] - post_base_].t
                              : t_now;
    std::size_t count = 0;
    // (the first row beyond the reach stays: the search back reads it)
    while (count + 2 < post_.size() && t_now - post_[count + 1].t > reach && t_next - post_[count + 1].t > reach) {
      ++count;
    }
    if (count >= 64) {
      for (std::size_t k = 0; k < count; ++k) heading(post_[k]);
      drop_front(post_, count);
      post_base_ += count;
    }
  }

  // run_foot()'s moves of the ends of strides, each once the rows instant_search_s after it are final.
  void adjust(bool at_end) {
    if (!options_.rolling_rest) return;
    const auto& rr = *options_.rolling_rest;
    while (end_at_ < stride_ends_.size() && stride_ends_[end_at_] < posted_) {
      const std::size_t i = stride_ends_[end_at_];
      if (!at_end && !(post_.back().t - post_[i - post_base_].t > rr.instant_search_s)) return;
      ++end_at_;
      Rows rows{post_, post_base_};
      move_stride_end(rows, i, posted_, rr);
    }
  }

  // estimate_feet()'s rotation into W: the rows wait for the first stride.
  void heading(const FootRow& r) {
    if (!r.standing) moved_ = true;
    if (!have_p0_) {
      p0_ = r.p;
      have_p0_ = true;
    } else if (!psi_ && r.standing) {
      psi_ = stride_heading_E(r.p - p0_, options_.min_heading_stride_m);
    }
    held_.push_back(r);
    if (psi_) {
      release_held();
    } else if (held_.back().t - held_.front().t > limits_.max_heading_wait_s) {
      throw NeedsWholeRecording(fmt::format("{}: no stride of at least {} m in the first {:.0f} s", where_,
                                            options_.min_heading_stride_m, limits_.max_heading_wait_s));
    }
  }

  double fallback_heading() const {
    for (const FootRow& r : held_) {
      if (const auto psi = forward_heading_E(r.q_ES, q_SB_)) return *psi;
    }
    return 0.0;
  }

  void release_held() {
    if (!q_WE_) q_WE_ = Eigen::Quaterniond(Eigen::AngleAxisd(-*psi_, Eigen::Vector3d::UnitZ()));
    const Eigen::Quaterniond& q_WE = *q_WE_;
    for (const FootRow& r : held_) {
      OutRow o;
      o.t = r.t;
      o.imu = r.imu;
      o.p_W = q_WE * (r.p - p0_) + start_;
      o.contact = r.standing;
      // estimate_feet's: a sample without an orientation holds the one before; those before the first take it.
      if (r.q_ES.coeffs().allFinite()) {
        o.q_WB = (q_WE * r.q_ES * q_SB_).normalized();
        if (!first_q_) {
          first_q_ = true;
          for (std::size_t k = unfilled_from_; k < out_.size(); ++k) out_[k].q_WB = o.q_WB;
        }
      } else {
        o.q_WB = last_q_;
        if (!first_q_) unfilled_from_ = std::min(unfilled_from_, out_.size());
      }
      last_q_ = o.q_WB;
      out_.push_back(o);
    }
    held_.clear();
  }

  Orientation orientation_;
  const FeetOptions& options_;
  displacement::FootInsParams fp_;
  displacement::FootIns ins_;
  double sensor_height_m_;  // foot_sensor_height_m(): a rolling instant's velocity
  displacement::SwingSmoother smoother_;
  const std::vector<std::size_t>& zupt_;
  const std::vector<std::size_t>& stride_ends_;
  Eigen::Quaterniond q_SB_;
  Eigen::Vector3d start_;
  FeetStreamLimits limits_;
  std::string where_;
  std::size_t next_ = 0, zupt_at_ = 0, end_at_ = 0;
  bool started_ = false, moved_ = false;
  std::size_t landings_ = 0, swings_ = 0;
  Eigen::Vector3d shift_ = Eigen::Vector3d::Zero();
  std::size_t last_stand_ = 0;
  std::vector<FootRow> rows_;  // from the last standing sample on
  std::vector<FootRow> post_;  // final, the ends of strides still to be moved among them
  std::size_t post_base_ = 0, posted_ = 0;
  std::vector<FootRow> held_;  // waiting for the heading
  bool have_p0_ = false;
  Eigen::Vector3d p0_ = Eigen::Vector3d::Zero();
  std::optional<double> psi_;
  std::optional<Eigen::Quaterniond> q_WE_;  // W from the filter's frame, once psi_ is known
  bool first_q_ = false;
  std::size_t unfilled_from_ = std::numeric_limits<std::size_t>::max();
  Eigen::Quaterniond last_q_ = Eigen::Quaterniond::Identity();
  std::vector<OutRow> out_;  // rows in W, for the phase labels (the caller takes them)
};

// What find_strides_stream() does with each labelling of the window: rows [from, to) of `win` are final now
// (the rows before `from` are the labelling's context), `rec` holds the feet's samples on win's time axis, and
// `t_end` is the time of the first row not yet final (infinity at the last labelling).
using WindowHook =
    std::function<void(const Trajectory& win, const Recording& rec, std::size_t from, std::size_t to, double t_end)>;

// The rows of both feet, labelled stand / walk / run on a window whose margins make the labels final.
class PhaseWindow {
 public:
  PhaseWindow(const std::array<bool, 2>& measured, const FeetOptions& options, const FeetStreamLimits& limits,
              const WriteRows& write, const WindowHook* hook)
      : measured_(measured), options_(options), limits_(limits), write_(write), hook_(hook) {
    const gait::StrideParams sp;
    margin_s_ = sp.max_stride_s + 1.0 + sp.min_swing_s + options.stand_margin_s + 1.0;
    for (Side side : kSides) {
      if (!measured_[index(side)]) continue;
      SensorSeries s;
      s.name = name(foot(side));
      rec_.sensors.push_back(s);
      series_[index(side)] = rec_.sensors.size() - 1;
    }
    both_ = measured_[0] && measured_[1];
  }

  void push(const std::array<const OutRow*, 2>& rows) {
    double t = 0.0;
    std::array<bool, 2> contact{};
    for (Side side : kSides) {
      const OutRow* r = rows[index(side)];
      if (r == nullptr) continue;
      t = r->t;
      contact[index(side)] = r->contact != 0;
      win_.p_W_foot[index(side)].push_back(r->p_W);
      win_.q_WB[index(foot(side))].push_back(r->q_WB);
      win_.contact[index(side)].push_back(r->contact);
      rec_.sensors[series_[index(side)]].samples.push_back(r->imu);
    }
    win_.time_s.push_back(t);
    if (both_) win_.support.push_back(support_of(contact[0], contact[1]));
    if (++pushed_ >= limits_.label_block_rows) label(false);
  }

  void finish() { label(true); }

 private:
  void label(bool last) {
    pushed_ = 0;
    const std::size_t n = win_.size();
    if (n == 0) return;
    std::size_t end = n;
    if (!last) {
      const double t_end = win_.time_s.back() - margin_s_;
      end = static_cast<std::size_t>(std::upper_bound(win_.time_s.begin(), win_.time_s.end(), t_end) -
                                     win_.time_s.begin());
      if (end <= released_) return;
    }
    rec_.time_s = win_.time_s;
    if (hook_ != nullptr) (*hook_)(win_, rec_, released_, end, last ? INFINITY : win_.time_s[end]);
    const std::vector<gait::Stride> strides = gait::find_strides(win_, rec_, false);
    const std::vector<Phase> phase = label_feet_phases(win_, strides, options_);
    out_ = Trajectory{};
    const auto from = static_cast<std::ptrdiff_t>(released_), to = static_cast<std::ptrdiff_t>(end);
    auto part = [&](const auto& v, auto& into) { into.assign(v.begin() + from, v.begin() + to); };
    part(win_.time_s, out_.time_s);
    part(phase, out_.phase);
    if (both_) part(win_.support, out_.support);
    for (Side side : kSides) {
      if (!measured_[index(side)]) continue;
      part(win_.p_W_foot[index(side)], out_.p_W_foot[index(side)]);
      part(win_.q_WB[index(foot(side))], out_.q_WB[index(foot(side))]);
      part(win_.contact[index(side)], out_.contact[index(side)]);
    }
    if (to > from) write_(out_);
    released_ = end;
    if (last) return;
    // The rows before the margin of the next labelling are dropped.
    const double t_keep = win_.time_s[end - 1] - margin_s_;
    const auto drop = static_cast<std::size_t>(
        std::lower_bound(win_.time_s.begin(), win_.time_s.end(), t_keep) - win_.time_s.begin());
    drop_front(win_.time_s, drop);
    if (both_) drop_front(win_.support, drop);
    for (Side side : kSides) {
      if (!measured_[index(side)]) continue;
      drop_front(win_.p_W_foot[index(side)], drop);
      drop_front(win_.q_WB[index(foot(side))], drop);
      drop_front(win_.contact[index(side)], drop);
      drop_front(rec_.sensors[series_[index(side)]].samples, drop);
    }
    released_ -= drop;
  }

  std::array<bool, 2> measured_;
  const FeetOptions& options_;
  FeetStreamLimits limits_;
  const WriteRows& write_;
  const WindowHook* hook_;
  double margin_s_ = 0.0;
  bool both_ = false;
  Trajectory win_, out_;
  Recording rec_;
  std::array<std::size_t, 2> series_{};
  std::size_t released_ = 0;  // rows of the window already written (the next labelling's context)
  std::size_t pushed_ = 0;    // rows pushed since the last labelling: a labelling per block, at any rate
};

using Columns = std::array<std::optional<std::size_t>, 2>;  // each foot's sensor in the chunk, by Side

// One read of the recording, each measured foot's sample to `sample`, each row's time to `row`.
void feed(const Recording& header, const OpenRecording& open, const Columns& column,
          const std::function<void(double, Side, const ImuSample&)>& sample, const std::function<void(double)>& row) {
  const ReadChunk read = open();
  Recording chunk = header;
  while (read(chunk)) {
    for (std::size_t k = 0; k < chunk.size(); ++k) {
      for (Side side : kSides) {
        if (column[index(side)]) sample(chunk.time_s[k], side, chunk.sensors[*column[index(side)]].samples[k]);
      }
      row(chunk.time_s[k]);
    }
  }
}

}  // namespace

bool can_stream_feet(const Recording& header, const FeetOptions& options) {
  const SensorConfiguration c = find_sensor_set(header).configuration;
  return c != SensorConfiguration::full_suit && c != SensorConfiguration::unsupported &&
         can_stream_foot_sensors(header, options);
}

bool can_stream_foot_sensors(const Recording& header, const FeetOptions& options) {
  return (header.find(name(Segment::foot_l)) != nullptr || header.find(name(Segment::foot_r)) != nullptr) &&
         !options.zupt_smoother.enabled && options.acc_compensation == 0.0 &&
         options.orientation.filter == FilterKind::ckf &&
         !options.orientation.offline &&
         // Instants of two swings are then at least 2 edge_s apart, so the whole series' search never merges
         // them, and the windowed search (one swing at a time) cannot.
         (!options.rolling_rest || options.rolling_rest->min_separation_s < 2.0 * options.rolling_rest->edge_s);
}

namespace {

// Read 1's results: each foot's still test (its stances, |f| at rest), the rows and their first and last stamps.
struct FirstRead {
  std::array<std::unique_ptr<StillTest>, 2> still;
  double t_first = 0.0, t_last = 0.0;
  std::size_t n = 0;
  bool done = false;
};

// The feet's stream; `first` is read 1's, made here unless done (a second stream of the same recording reads it
// once fewer).
StreamedFeet stream_feet(const Recording& header, const OpenRecording& open, const Body* body,
                         const FeetOptions& options, const WriteRows& write, const FeetStreamLimits& limits,
                         const WindowHook* hook, FirstRead& first) {
  if (!can_stream_foot_sensors(header, options)) {
    throw InputError(header.source +
                     ": this feet estimate needs the whole recording (pipeline::can_stream_foot_sensors)");
  }
  StreamedFeet result;
  Columns column;
  std::array<OrientationConfig, 2> cfg;
  for (Side side : kSides) {
    const SensorSeries* s = header.find(name(foot(side)));
    if (s == nullptr) continue;
    column[index(side)] = static_cast<std::size_t>(s - header.sensors.data());
    cfg[index(side)] = foot_orientation(options, *s);
    result.measured[index(side)] = true;
  }
  if (!column[0] && !column[1]) {
    throw InputError(header.source + ": no foot sensor: the feet's estimate needs a sensor named foot_l or foot_r");
  }
  const auto where = [&](Side side) { return header.source + ": " + std::string(name(foot(side))); };

  // 1. The still test's stances and the feet's |f| at rest; the recording's rate (once for both of
  // find_strides_stream's streams).
  auto& still = first.still;
  const double& t_first = first.t_first;
  const double& t_last = first.t_last;
  const std::size_t& n = first.n;
  if (!first.done) {
    for (Side side : kSides) {
      if (column[index(side)]) still[index(side)] = std::make_unique<StillTest>(cfg[index(side)], options);
    }
    feed(header, open, column, [&](double t, Side side, const ImuSample& s) { still[index(side)]->push(t, s); },
         [&](double t) {
           if (first.n++ == 0) first.t_first = t;
           first.t_last = t;
         });
    first.done = true;
  }
  result.samples = n;

  // 2. The rolling-rest plan of each foot, running ahead of the estimate in the same read: a sample goes on to the
  // estimate once no swing of the still test still to be searched holds it (its update is known).
  bool searched = false;  // a swing long enough for the rolling-rest search (walks with flat stances have none)
  for (const auto& st : still) {
    searched = searched || (st && options.rolling_rest && st->longest_swing_s() >= options.rolling_rest->min_swing_s);
  }
  const std::vector<std::size_t> none;
  std::array<std::unique_ptr<RollingPlan>, 2> plan;
  for (Side side : kSides) {
    if (!column[index(side)] || !searched) continue;
    const StillTest& st = *still[index(side)];
    plan[index(side)] = std::make_unique<RollingPlan>(st.standing(), st.g_mps2(), options, limits, where(side));
  }

  // 3. The estimate.
  const std::size_t capacity = swing_smoother_steps(options, n, t_first, t_last);
  std::array<std::unique_ptr<FootStream>, 2> feet;
  for (Side side : kSides) {
    if (!column[index(side)]) continue;
    const RollingPlan* p = plan[index(side)].get();
    feet[index(side)] = std::make_unique<FootStream>(cfg[index(side)], options, p ? p->zupt() : none,
                                                     p ? p->stride_ends() : none, capacity, foot_q_SB(body, side),
                                                     foot_start_W(body, side),
                                                     foot_sensor_height_m(body, side, options), limits, where(side));
  }
  // The samples read but not yet estimated (the plan's open swings), and how many each foot has estimated.
  std::array<std::vector<std::pair<double, ImuSample>>, 2> waiting;
  std::array<std::size_t, 2> waiting_base{}, estimated{};
  const auto estimate_up_to = [&](Side side, std::size_t end) {
    auto& w = waiting[index(side)];
    for (; estimated[index(side)] < end; ++estimated[index(side)]) {
      const auto& [t, s] = w[estimated[index(side)] - waiting_base[index(side)]];
      feet[index(side)]->push(t, s);
    }
    const std::size_t used = estimated[index(side)] - waiting_base[index(side)];
    if (used >= 1024 || used == w.size()) {
      drop_front(w, used);
      waiting_base[index(side)] += used;
    }
  };
  const auto sample = [&](double t, Side side, const ImuSample& s) {
    RollingPlan* p = plan[index(side)].get();
    if (p == nullptr) return feet[index(side)]->push(t, s);
    p->push(t, s);
    waiting[index(side)].emplace_back(t, s);
    estimate_up_to(side, p->final_before());
  };
  result.feet_apart_known = column[0] && column[1] && body != nullptr;
  PhaseWindow window(result.measured, options, limits, write, hook);
  std::array<std::size_t, 2> taken{};  // rows of each foot's out() already in the window
  const auto drain = [&] {
    for (;;) {
      std::array<const OutRow*, 2> rows{};
      for (Side side : kSides) {
        if (!feet[index(side)]) continue;
        auto& out = feet[index(side)]->out();
        if (taken[index(side)] == out.size()) {
          rows = {};
          break;
        }
        rows[index(side)] = &out[taken[index(side)]];
      }
      if (rows[0] == nullptr && rows[1] == nullptr) break;
      window.push(rows);
      for (Side side : kSides) {
        if (rows[index(side)] != nullptr) result.p_W_end[index(side)] = rows[index(side)]->p_W;
        if (rows[index(side)] != nullptr) ++taken[index(side)];
      }
    }
    for (Side side : kSides) {
      if (!feet[index(side)] || taken[index(side)] < 1024) continue;
      drop_front(feet[index(side)]->out(), taken[index(side)]);
      taken[index(side)] = 0;
    }
  };
  std::size_t rows_read = 0;
  feed(header, open, column, sample, [&](double) {
    ++rows_read;
    drain();
  });
  if (rows_read != n) {
    throw InputError(fmt::format("{}: the recording changed between its two reads ({} rows, then {}): estimate a "
                                 "finished file",
                                 header.source, n, rows_read));
  }
  for (Side side : kSides) {
    if (!plan[index(side)]) continue;
    plan[index(side)]->finish();
    estimate_up_to(side, waiting_base[index(side)] + waiting[index(side)].size());
  }
  for (Side side : kSides) {
    if (feet[index(side)]) feet[index(side)]->finish();
  }
  for (Side side : kSides) {
    if (feet[index(side)]) feet[index(side)]->check(header.source, std::string(name(foot(side))));
  }
  drain();
  window.finish();
  return result;
}

}  // namespace

StreamedFeet estimate_feet_stream(const Recording& header, const OpenRecording& open, const Body* body,
                                  const FeetOptions& options, const WriteRows& write,
                                  const FeetStreamLimits& limits) {
  FirstRead first;
  return stream_feet(header, open, body, options, write, limits, nullptr, first);
}

StreamedGait find_strides_stream(const Recording& header, const OpenRecording& open, const Body* body,
                                 const FeetOptions& options, const WriteRows& write, const FeetStreamLimits& limits) {
  // 1. Each foot's scatter of its gyroscope over the swings, over the rows as they become final: in the order of
  // the whole trajectory's sum, so its principal axis is find_strides()'s to the bit.
  std::array<Eigen::Matrix3d, 2> scatter{Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};
  const WindowHook sum = [&](const Trajectory& win, const Recording& rec, std::size_t from, std::size_t to, double) {
    for (Side side : kSides) {
      const SensorSeries* s = rec.find(name(foot(side)));
      if (s == nullptr) continue;
      for (std::size_t i = from; i < to; ++i) {
        gait::add_swing_scatter(scatter[index(side)], win.contact[index(side)][i], s->samples[i].gyr_S);
      }
    }
  };
  StreamedGait out;
  FirstRead first;
  out.feet = stream_feet(header, open, body, options, [](const Trajectory&) {}, limits, &sum, first);

  // 2. The strides on the window with that axis and with it turned (its sign is the votes of all the swings),
  // each stride and vote taken from the labelling where its start is final.
  gait::GivenAxes plus, minus;
  for (Side side : kSides) {
    if (!out.feet.measured[index(side)]) continue;
    plus.axis_S[index(side)] = gait::principal_axis(scatter[index(side)]);
    minus.axis_S[index(side)] = -*plus.axis_S[index(side)];
  }
  std::array<std::vector<gait::SwingVote>, 2> window_votes;
  plus.votes = &window_votes;
  std::array<double, 2> votes{};
  std::vector<gait::Stride> with_plus, with_minus;
  const WindowHook strides = [&](const Trajectory& win, const Recording& rec, std::size_t from, std::size_t,
                                 double t_end) {
    const double t_from = win.time_s[from];
    const auto take = [&](const std::vector<gait::Stride>& found, std::vector<gait::Stride>& into) {
      for (const gait::Stride& s : found) {
        if (s.start_s >= t_from && s.start_s < t_end) into.push_back(s);
      }
    };
    take(gait::find_strides(win, rec, out.feet.feet_apart_known, {}, &plus), with_plus);
    take(gait::find_strides(win, rec, out.feet.feet_apart_known, {}, &minus), with_minus);
    for (Side side : kSides) {
      for (const gait::SwingVote& v : window_votes[index(side)]) {
        if (v.start_s >= t_from && v.start_s < t_end) votes[index(side)] += v.vote;
      }
    }
  };
  // The same read 1 (a recording that changes between the reads is refused there, as between its two).
  out.feet = stream_feet(header, open, body, options, write, limits, &strides, first);
  for (Side side : kSides) {
    const auto& axis = votes[index(side)] > 0 ? minus.axis_S[index(side)] : plus.axis_S[index(side)];
    if (axis) out.sagittal_axis_S[index(side)] = *axis;
  }
  // Each foot's strides with its axis signed by its votes, as find_strides() orders them: by start time.
  for (std::size_t k = 0; k < with_plus.size(); ++k) {
    const Side side = with_plus[k].foot;
    out.strides.push_back(votes[index(side)] > 0 ? with_minus[k] : with_plus[k]);
  }
  return out;
}

}  // namespace mmocap::pipeline
