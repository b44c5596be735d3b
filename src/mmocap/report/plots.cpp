#include "mmocap/report/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "mmocap/core/physics.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/io/csv_reader.hpp"

namespace mmocap::report {

namespace {

// At least half a metre each way in the top view: millimetres of sway while standing must not look like a walk.
constexpr double kMinSpan_m = 0.5;
constexpr double kNoteLinePt = 9.5;  // one line of a chart's note (svg.cpp draws it 8 pt + 1.5)

struct Styled {
  const PlotTrajectory* t;
  svg::LineStyle style;
};

// Every trajectory with its line style: truth black solid, estimate vermillion dashed, then the others.
std::vector<Styled> styled(const PlotInput& in) {
  std::vector<Styled> v;
  if (in.truth && in.truth->traj != nullptr) v.push_back({&*in.truth, svg::palette_style(0)});
  v.push_back({&in.estimate, svg::palette_style(1)});
  for (std::size_t i = 0; i < in.compare.size(); ++i) {
    if (in.compare[i].traj != nullptr) v.push_back({&in.compare[i], svg::palette_style(2 + i)});
  }
  return v;
}

void require_estimate(const PlotInput& in) {
  if (in.estimate.traj == nullptr || in.estimate.traj->size() == 0) {
    throw std::invalid_argument("plot: the estimate has no samples");
  }
}

constexpr std::array<const char*, 6> kPhaseFills = {"#CCCCCC", "#56B4E9", "#009E73", "#E69F00", "#D55E00", "#CC79A7"};
const char* support_fill(Support s) {
  switch (s) {
    case Support::left: return "#0072B2";
    case Support::right: return "#F0E442";
    case Support::both: return "#777777";
    case Support::none: return "";
  }
  return "";
}
const char* support_legend(Support s) {
  switch (s) {
    case Support::left: return "left leg";
    case Support::right: return "right leg";
    case Support::both: return "double support";
    case Support::none: return "no support";
  }
  return "";
}

// The range of one coordinate of a trajectory's root positions (finite values only); lo > hi when none.
struct Extent {
  double lo = 1e300, hi = -1e300;
  void add(double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  void add(const Extent& e) {
    add(e.lo);
    add(e.hi);
  }
  bool valid() const { return lo <= hi; }
};

Extent extent(const Trajectory& t, int axis) {
  Extent e;
  for (const auto& p : t.p_W_root) e.add(p[axis]);
  return e;
}

// Axes fitted to what the figure is about: the estimate and the truth. A comparison joins the range while it
// stays within half the fitted span of it (a peer or the paper's method a few decimetres off); one that goes
// farther (INT drifting by metres) is drawn clipped at the frame, and the note says how far it went.
struct FittedAxes {
  std::array<Extent, 3> range;  // per axis of W
  std::vector<std::string> notes;  // one per clipped comparison
};

FittedAxes fit_axes(const PlotInput& in, std::initializer_list<int> axes) {
  FittedAxes f;
  for (int a : axes) {
    f.range[static_cast<std::size_t>(a)].add(extent(*in.estimate.traj, a));
    if (in.truth && in.truth->traj != nullptr) f.range[static_cast<std::size_t>(a)].add(extent(*in.truth->traj, a));
  }
  constexpr std::array<const char*, 3> kName = {"x", "y", "z"};
  for (const PlotTrajectory& c : in.compare) {
    if (c.traj == nullptr) continue;
    std::string far;
    std::array<Extent, 3> e{};
    bool near = true;
    for (int a : axes) {
      const auto k = static_cast<std::size_t>(a);
      e[k] = extent(*c.traj, a);
      const Extent& r = f.range[k];
      if (!e[k].valid() || !r.valid()) continue;
      const double margin = std::max(r.hi - r.lo, kMinSpan_m) / 2;
      if (e[k].lo < r.lo - margin || e[k].hi > r.hi + margin) {
        near = false;
        far += fmt::format("{}{} {:.1f} to {:.1f} m", far.empty() ? "" : ", ", kName[k], e[k].lo, e[k].hi);
      }
    }
    if (near) {
      for (int a : axes) f.range[static_cast<std::size_t>(a)].add(e[static_cast<std::size_t>(a)]);
    } else {
      f.notes.push_back(fmt::format("{} clipped: it reaches {}", c.label, far));
    }
  }
  return f;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += (s.empty() ? "" : "\n") + l;
  return s;
}

double end_time(const Trajectory& t) {
  const std::size_t n = t.size();
  const double dt = median_time_step(t.time_s);
  return t.time_s[n - 1] + (std::isfinite(dt) ? dt : 0.0);
}

// Runs of equal labels as bands on one timeline row; a sample's label holds until the next sample.
template <class Label, class Fill>
void add_runs(svg::Chart& c, const Trajectory& t, const std::vector<Label>& labels, int row, Fill fill) {
  const std::size_t n = std::min(labels.size(), t.size());
  std::size_t i = 0;
  while (i < n) {
    std::size_t j = i + 1;
    while (j < n && labels[j] == labels[i]) ++j;
    const std::string f = fill(labels[i]);
    if (!f.empty()) c.bands.push_back({t.time_s[i], j < n ? t.time_s[j] : end_time(t), f, row});
    i = j;
  }
}

}  // namespace

std::vector<double> derive_vertical_force(const std::vector<double>& time_s, const std::vector<double>& z_m,
                                          double span_s) {
  const std::size_t n = std::min(time_s.size(), z_m.size());
  std::vector<double> f(n, kNaN);
  if (n < 3) return f;
  const double dt = median_time_step(time_s);
  const std::size_t k =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(std::isfinite(dt) && dt > 0 ? span_s / dt : 1)));
  for (std::size_t i = k; i + k < n; ++i) {
    const double h1 = time_s[i] - time_s[i - k], h2 = time_s[i + k] - time_s[i];
    const double d2 = 2.0 * ((z_m[i + k] - z_m[i]) / h2 - (z_m[i] - z_m[i - k]) / h1) / (h1 + h2);
    f[i] = std::isfinite(d2) ? d2 + kGravity_mps2 : kNaN;
  }
  return f;
}

std::vector<JumpEvents> find_jumps(const Trajectory& t) {
  std::vector<JumpEvents> jumps;
  const std::size_t n = std::min(t.phase.size(), t.size());
  std::size_t i = 0;
  while (i < n) {
    // A jump begins where the body leaves the ground phases: at its push-off, or at the flight itself when the
    // detector found the begin of jump only at the free fall (no push-off labelled before it).
    const auto airborne_or_push_off = [&](std::size_t k) {
      return t.phase[k] == Phase::jump || t.phase[k] == Phase::flight;
    };
    if (!airborne_or_push_off(i) || (i > 0 && airborne_or_push_off(i - 1))) {
      ++i;
      continue;
    }
    JumpEvents e{t.time_s[i], t.time_s[i]};
    std::size_t j = i;
    while (j < n && airborne_or_push_off(j)) ++j;
    e.end_s = j < n ? t.time_s[j] : end_time(t);
    jumps.push_back(e);
    i = j;
  }
  return jumps;
}

std::vector<Support> support_labels(const Trajectory& t) {
  const std::size_t n = t.size();
  if (t.support.size() == n && n > 0) return t.support;
  const auto& cl = t.contact[index(Side::left)];
  const auto& cr = t.contact[index(Side::right)];
  if (cl.size() != n || cr.size() != n || n == 0) return {};
  std::vector<Support> s(n);
  for (std::size_t i = 0; i < n; ++i) s[i] = support_of(cl[i] != 0, cr[i] != 0);
  return s;
}

svg::Chart make_top_view(const PlotInput& in) {
  require_estimate(in);
  svg::Chart c;
  c.title = "Top view of the root's path";
  c.x.label = "x, forward at start (m)";
  c.y.label = "y, left (m)";
  c.equal_axes = true;
  const FittedAxes fit = fit_axes(in, {0, 1});
  c.note = join_lines(fit.notes);
  const double xlo = fit.range[0].lo, xhi = fit.range[0].hi, ylo = fit.range[1].lo, yhi = fit.range[1].hi;
  for (const Styled& s : styled(in)) {
    svg::Series ser;
    ser.label = s.t->label;
    ser.style = s.style;
    for (const auto& p : s.t->traj->p_W_root) {
      ser.x.push_back(p.x());
      ser.y.push_back(p.y());
    }
    c.series.push_back(std::move(ser));
  }
  // Start and end of the estimate as markers, so that the direction of travel can be read.
  const auto& p = in.estimate.traj->p_W_root;
  auto first = std::find_if(p.begin(), p.end(), [](const Eigen::Vector3d& v) { return v.allFinite(); });
  auto last = std::find_if(p.rbegin(), p.rend(), [](const Eigen::Vector3d& v) { return v.allFinite(); });
  if (first != p.end()) {
    svg::Series start{"start", {first->x()}, {first->y()}, svg::LineStyle{"#000000", "", 1}, false,
                      svg::MarkerShape::circle, 4.0};
    svg::Series end{"end (estimate)", {last->x()}, {last->y()}, svg::palette_style(1), false,
                    svg::MarkerShape::square, 4.0};
    c.series.push_back(std::move(start));
    c.series.push_back(std::move(end));
  }
  // The fitted range, at least kMinSpan_m wide; equal axes then widen one of them to the panel's aspect.
  auto widen = [](svg::Axis& axis, double lo, double hi) {
    if (!(hi >= lo)) return;
    const double span = std::max(hi - lo, kMinSpan_m) * 1.04;  // a little air around the path
    axis.min = (lo + hi - span) / 2;
    axis.max = (lo + hi + span) / 2;
  };
  widen(c.x, xlo, xhi);
  widen(c.y, ylo, yhi);
  // Height from the path's aspect, so that equal axes do not leave the panel mostly empty.
  const double dx = std::max(xhi - xlo, kMinSpan_m), dy = std::max(yhi - ylo, kMinSpan_m);
  const double plot_w = svg::kColumnWidthPt - 50;
  c.height_pt = std::clamp(plot_w * dy / dx, 90.0, 260.0) + 70 + kNoteLinePt * static_cast<double>(fit.notes.size());
  return c;
}

std::vector<svg::Chart> make_displacement_charts(const PlotInput& in) {
  require_estimate(in);
  std::vector<svg::Chart> charts;
  constexpr std::array<const char*, 3> kAxis = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    svg::Chart c;
    const FittedAxes fit = fit_axes(in, {a});  // each axis on its own: INT may be far off in one only
    c.note = join_lines(fit.notes);
    const Extent& r = fit.range[static_cast<std::size_t>(a)];
    if (r.valid()) {
      // Centimetres of sway stay centimetres: at least 0.1 m of range.
      double lo = std::min(r.lo, (r.lo + r.hi) / 2 - 0.05), hi = std::max(r.hi, (r.lo + r.hi) / 2 + 0.05);
      svg::expand_to_nice(lo, hi, c.y.max_ticks);
      c.y.min = lo;
      c.y.max = hi;
    }
    c.title = a == 0 ? "Displacement per axis" : "";
    c.legend = a == 0;
    c.x.label = a == 2 ? "time (s)" : "";
    c.y.label = fmt::format("{} (m)", kAxis[static_cast<std::size_t>(a)]);
    for (const Styled& s : styled(in)) {
      svg::Series ser;
      ser.label = s.t->label;
      ser.style = s.style;
      ser.x = s.t->traj->time_s;
      ser.y.reserve(s.t->traj->size());
      for (const auto& p : s.t->traj->p_W_root) ser.y.push_back(p[a]);
      c.series.push_back(std::move(ser));
    }
    c.height_pt = (a == 0 ? 118 : (a == 2 ? 92 : 78)) + kNoteLinePt * static_cast<double>(fit.notes.size());
    charts.push_back(std::move(c));
  }
  return charts;
}

std::optional<svg::Chart> make_vertical_force_chart(const PlotInput& in, const PlotOptions& options) {
  require_estimate(in);
  const Trajectory& est = *in.estimate.traj;
  svg::Chart c;
  c.title = "Root vertical specific force (cf. paper Fig. 2)";
  c.x.label = "time (s)";
  c.y.label = "f_z (m/s\u00B2)";
  c.height_pt = 130;
  svg::Series ser;
  ser.style = svg::palette_style(1);
  if (in.f_z_mps2.size() == est.size() && est.size() > 0) {
    ser.label = in.f_z_label.empty() ? in.estimate.label + ": f_z" : in.f_z_label;
    ser.x = est.time_s;
    ser.y = in.f_z_mps2;
  } else {
    const bool from_truth = in.truth && in.truth->traj != nullptr && in.truth->traj->size() >= 3;
    const Trajectory& src = from_truth ? *in.truth->traj : est;
    std::vector<double> z;
    z.reserve(src.size());
    for (const auto& p : src.p_W_root) z.push_back(p.z());
    ser.x = src.time_s;
    ser.y = derive_vertical_force(src.time_s, z, options.derive_span_s);
    if (std::none_of(ser.y.begin(), ser.y.end(), [](double v) { return std::isfinite(v); })) return std::nullopt;
    ser.style = from_truth ? svg::palette_style(0) : svg::palette_style(1);
    ser.label = fmt::format("d\u00B2z/dt\u00B2 + g, {}", from_truth ? in.truth->label : in.estimate.label);
    c.note = "Derived from the root's height: no measured f_z";
  }
  // The range of the bulk of the samples, at least -2 .. 2 g: a single spike (a kink in a height, a knock on
  // the sensor) must not flatten the jumps; the clip path cuts what lies outside.
  std::vector<double> finite;
  for (double v : ser.y) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  if (!finite.empty()) {
    std::sort(finite.begin(), finite.end());
    const auto q = [&](double f) { return finite[static_cast<std::size_t>(f * static_cast<double>(finite.size() - 1))]; };
    double lo = std::min(-2.0, q(0.002) - 2.0), hi = std::max(2 * kGravity_mps2, q(0.998) + 2.0);
    svg::expand_to_nice(lo, hi, c.y.max_ticks);
    c.y.min = lo;
    c.y.max = hi;
  }
  c.series.push_back(std::move(ser));
  // Jumps from the estimate's labels, else from the truth's.
  std::vector<JumpEvents> jumps = find_jumps(est);
  std::string who = in.estimate.label;
  if (est.phase.empty() && in.truth && in.truth->traj != nullptr) {
    jumps = find_jumps(*in.truth->traj);
    who = in.truth->label;
  }
  for (const JumpEvents& j : jumps) {
    c.events.push_back({j.begin_s, "BoJ", svg::LineStyle{"#009E73", "3 1.5", 0.9}, true});
    c.events.push_back({j.end_s, "EoJ", svg::LineStyle{"#CC79A7", "1 1.2", 1.1}, false});
  }
  if (!jumps.empty()) {
    c.extra_legend.push_back({"BoJ (" + who + ")", svg::LineStyle{"#009E73", "3 1.5", 0.9}, std::nullopt, ""});
    c.extra_legend.push_back({"EoJ", svg::LineStyle{"#CC79A7", "1 1.2", 1.1}, std::nullopt, ""});
  }
  return c;
}

std::optional<svg::Chart> make_timeline_chart(const PlotInput& in) {
  require_estimate(in);
  svg::Chart c;
  c.title = "Gait phase and support leg";
  c.x.label = "time (s)";
  std::array<bool, 6> phase_used{};
  std::array<bool, 4> support_used{};
  // Short row names, so that the time axis keeps its width: the estimate's rows, then the truth's.
  std::vector<std::pair<const Trajectory*, std::string>> rows_of;
  rows_of.emplace_back(in.estimate.traj, "");
  if (in.truth && in.truth->traj != nullptr) rows_of.emplace_back(in.truth->traj, "true ");
  for (const auto& [traj, prefix] : rows_of) {
    const Trajectory& t = *traj;
    if (t.phase.size() == t.size() && t.size() > 0) {
      const int row = static_cast<int>(c.y.categories.size());
      c.y.categories.push_back(prefix + "phase");
      add_runs(c, t, t.phase, row, [&](Phase p) {
        phase_used[static_cast<std::size_t>(p)] = true;
        return std::string(kPhaseFills[static_cast<std::size_t>(p)]);
      });
    }
    const auto sup = support_labels(t);
    if (!sup.empty()) {
      const int row = static_cast<int>(c.y.categories.size());
      c.y.categories.push_back(prefix + "support");
      add_runs(c, t, sup, row, [&](Support s) {
        support_used[static_cast<std::size_t>(s)] = true;
        return std::string(support_fill(s));
      });
    }
  }
  if (c.y.categories.empty()) return std::nullopt;
  if (rows_of.size() > 1 && c.y.categories.size() > 2) c.title = "Gait phase and support leg: estimate, truth";
  for (std::size_t p = 0; p < phase_used.size(); ++p) {
    if (phase_used[p]) c.extra_legend.push_back({std::string(name(static_cast<Phase>(p))), {}, std::nullopt, kPhaseFills[p]});
  }
  for (Support s : {Support::left, Support::right, Support::both}) {
    if (support_used[static_cast<std::size_t>(s)]) c.extra_legend.push_back({support_legend(s), {}, std::nullopt, support_fill(s)});
  }
  c.height_pt = 62 + 14.0 * static_cast<double>(c.y.categories.size()) + 10.5 * 2;
  return c;
}

svg::Figure make_result_figure(const PlotInput& in, const PlotOptions& options) {
  require_estimate(in);
  svg::Figure f;
  f.title = options.title;
  f.id = options.id;
  f.charts.push_back(make_top_view(in));
  for (auto& c : make_displacement_charts(in)) f.charts.push_back(std::move(c));
  if (options.acceleration_panel) {
    if (auto c = make_vertical_force_chart(in, options)) f.charts.push_back(std::move(*c));
  }
  if (auto c = make_timeline_chart(in)) f.charts.push_back(std::move(*c));
  // One time axis for every time panel, so that an event lines up from panel to panel.
  double t0 = 1e300, t1 = -1e300;
  for (const Styled& s : styled(in)) {
    const Trajectory& t = *s.t->traj;
    if (t.size() == 0) continue;
    t0 = std::min(t0, t.time_s.front());
    t1 = std::max(t1, t.time_s.back());
  }
  if (t1 > t0) {
    svg::expand_to_nice(t0, t1, 7);
    for (std::size_t i = 1; i < f.charts.size(); ++i) {
      f.charts[i].x.min = t0;
      f.charts[i].x.max = t1;
      f.charts[i].x.max_ticks = 7;
      f.charts[i].time_cursor = options.time_cursor;
    }
  }
  return f;
}

std::vector<double> read_vertical_force_column(const std::string& path) {
  CsvReader csv(path);
  const std::size_t col = csv.find_column(kVerticalForceColumn);
  std::vector<double> f;
  if (col == CsvReader::npos) return f;
  f.reserve(csv.estimate_remaining_rows());
  while (csv.next_row()) f.push_back(csv.number(col));
  return f;
}

}  // namespace mmocap::report
