#include "mmocap/report/svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>

namespace mmocap::svg {

namespace {

constexpr double kTickFontPt = 8.0;
constexpr double kLabelFontPt = 8.5;
constexpr double kTitleFontPt = 9.0;
constexpr double kLegendFontPt = 8.0;
constexpr double kCharWidth = 0.56;  // average advance of a sans-serif glyph, in font sizes
constexpr const char* kFontFamily = "Helvetica, Arial, 'Liberation Sans', sans-serif";

static_assert(kTickFontPt >= kMinFontPt && kLegendFontPt >= kMinFontPt, "text must stay readable at column size");

double text_width(std::string_view text, double font_pt) {
  std::size_t chars = 0;
  for (unsigned char c : text) chars += (c & 0xC0) != 0x80 ? 1 : 0;  // count UTF-8 code points
  return static_cast<double>(chars) * kCharWidth * font_pt;
}

std::string num(double v) {
  if (std::abs(v) < 0.005) v = 0.0;
  return fmt::format("{:.2f}", v);
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

// Data range of an axis: fixed ends where given, else the data's, widened to nice ticks; never empty.
void finish_range(Range& r, const Axis& axis, bool nice) {
  if (!r.valid()) {
    r.lo = 0.0;
    r.hi = 1.0;
  }
  if (r.hi - r.lo < 1e-12 * std::max(1.0, std::abs(r.lo))) {
    const double pad = std::max(0.5, std::abs(r.lo) * 0.1);
    r.lo -= pad;
    r.hi += pad;
  }
  if (nice) expand_to_nice(r.lo, r.hi, axis.max_ticks);
  if (axis.min) r.lo = *axis.min;
  if (axis.max) r.hi = *axis.max;
  if (!(r.hi > r.lo)) r.hi = r.lo + 1.0;
}

struct Mapping {
  double px0, px1, py0, py1;  // plot area in pt: left, right, top, bottom
  double x0, x1, y0, y1;      // data range
  double sx(double x) const { return px0 + (x - x0) / (x1 - x0) * (px1 - px0); }
  double sy(double y) const { return py1 - (y - y0) / (y1 - y0) * (py1 - py0); }
};

std::string style_attrs(const LineStyle& s) {
  std::string a = fmt::format(R"(stroke="{}" stroke-width="{}" fill="none" stroke-linejoin="round")",
                              escape_xml(s.colour), num(s.width_pt));
  if (!s.dash.empty()) a += fmt::format(R"( stroke-dasharray="{}")", escape_xml(s.dash));
  return a;
}

// Screen points of one series, thinned (see Series::resolution_pt), split into runs at NaN.
std::vector<std::vector<std::array<double, 2>>> thin(const Series& s, const Mapping& m) {
  std::vector<std::vector<std::array<double, 2>>> runs;
  const std::size_t n = std::min(s.x.size(), s.y.size());
  bool increasing = true;
  for (std::size_t i = 1; i < n && increasing; ++i) {
    if (std::isfinite(s.x[i]) && std::isfinite(s.x[i - 1]) && s.x[i] < s.x[i - 1]) increasing = false;
  }
  const double res = std::max(s.resolution_pt, 1e-3);
  std::vector<std::array<double, 2>> run;
  auto close_run = [&] {
    if (!run.empty()) runs.push_back(std::move(run));
    run.clear();
  };
  if (increasing) {
    // Envelope per column of width res: first, min, max, last, in the order they occur.
    long col = std::numeric_limits<long>::min();
    std::array<std::size_t, 4> pick{};  // first, min, max, last
    std::vector<std::array<double, 2>> pts(n);
    auto flush_col = [&] {
      if (col == std::numeric_limits<long>::min()) return;
      std::array<std::size_t, 4> order = pick;
      std::sort(order.begin(), order.end());
      std::size_t prev = static_cast<std::size_t>(-1);
      for (std::size_t k : order) {
        if (k != prev) run.push_back(pts[k]);
        prev = k;
      }
      col = std::numeric_limits<long>::min();
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush_col();
        close_run();
        continue;
      }
      pts[i] = {m.sx(s.x[i]), m.sy(s.y[i])};
      const long c = static_cast<long>(std::floor(pts[i][0] / res));
      if (c != col) {
        flush_col();
        col = c;
        pick = {i, i, i, i};
      } else {
        if (pts[i][1] < pts[pick[1]][1]) pick[1] = i;
        if (pts[i][1] > pts[pick[2]][1]) pick[2] = i;
        pick[3] = i;
      }
    }
    flush_col();
    close_run();
    return runs;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      close_run();
      continue;
    }
    const std::array<double, 2> p{m.sx(s.x[i]), m.sy(s.y[i])};
    const bool last_of_run = i + 1 >= n || !std::isfinite(s.x[i + 1]) || !std::isfinite(s.y[i + 1]);
    if (run.empty() || std::hypot(p[0] - run.back()[0], p[1] - run.back()[1]) >= res || last_of_run) {
      run.push_back(p);
    }
  }
  close_run();
  return runs;
}

void marker(fmt::memory_buffer& out, MarkerShape shape, double x, double y, double size, const LineStyle& st) {
  auto it = std::back_inserter(out);
  const double r = size / 2;
  const std::string c = escape_xml(st.colour);
  switch (shape) {
    case MarkerShape::circle:
      fmt::format_to(it, R"(<circle cx="{}" cy="{}" r="{}" fill="{}"/>)", num(x), num(y), num(r), c);
      break;
    case MarkerShape::square:
      fmt::format_to(it, R"(<rect x="{}" y="{}" width="{}" height="{}" fill="{}"/>)", num(x - r), num(y - r),
                     num(size), num(size), c);
      break;
    case MarkerShape::triangle:
      fmt::format_to(it, R"(<path d="M{} {}L{} {}L{} {}Z" fill="{}"/>)", num(x), num(y - r), num(x + r),
                     num(y + r), num(x - r), num(y + r), c);
      break;
    case MarkerShape::cross:
      fmt::format_to(it, R"(<path d="M{} {}L{} {}M{} {}L{} {}" stroke="{}" stroke-width="{}"/>)", num(x - r),
                     num(y - r), num(x + r), num(y + r), num(x - r), num(y + r), num(x + r), num(y - r), c,
                     num(std::max(0.8, st.width_pt)));
      break;
  }
  out.push_back('\n');
}

void text(fmt::memory_buffer& out, double x, double y, std::string_view s, double size, std::string_view anchor,
          std::string_view extra = "") {
  fmt::format_to(std::back_inserter(out), R"(<text x="{}" y="{}" font-size="{}" text-anchor="{}"{}>{}</text>)",
                 num(x), num(y), num(size), anchor, extra, escape_xml(s));
  out.push_back('\n');
}

std::vector<LegendEntry> legend_entries(const Chart& c) {
  std::vector<LegendEntry> e;
  if (!c.legend) return e;
  for (const Series& s : c.series) {
    if (!s.label.empty()) e.push_back({s.label, s.style, s.line ? std::nullopt : s.marker, ""});
  }
  e.insert(e.end(), c.extra_legend.begin(), c.extra_legend.end());
  return e;
}

constexpr double kSwatchPt = 16.0;
constexpr double kLegendLinePt = 10.5;

double entry_width(const LegendEntry& e) { return kSwatchPt + 3 + text_width(e.label, kLegendFontPt) + 8; }

// Rows of legend entries that fit in `width`.
std::vector<std::vector<const LegendEntry*>> legend_rows(const std::vector<LegendEntry>& entries, double width) {
  std::vector<std::vector<const LegendEntry*>> rows;
  double used = 0;
  for (const LegendEntry& e : entries) {
    const double w = entry_width(e);
    if (rows.empty() || (used + w > width && !rows.back().empty())) {
      rows.emplace_back();
      used = 0;
    }
    rows.back().push_back(&e);
    used += w;
  }
  return rows;
}

struct ChartRanges {
  Range rx, ry;
};

ChartRanges data_ranges(const Chart& c) {
  const bool categorical = !c.y.categories.empty();
  ChartRanges r;
  for (const Series& s : c.series) {
    for (double v : s.x) r.rx.add(v);
    if (!categorical) {
      for (double v : s.y) r.ry.add(v);
    }
  }
  for (const Band& b : c.bands) {
    r.rx.add(b.x0);
    r.rx.add(b.x1);
  }
  for (const EventLine& e : c.events) r.rx.add(e.x);
  finish_range(r.rx, c.x, !c.equal_axes);
  if (categorical) {
    r.ry.lo = 0;
    r.ry.hi = static_cast<double>(c.y.categories.size());
  } else {
    finish_range(r.ry, c.y, !c.equal_axes);
  }
  return r;
}

// Left edge of the plot area: room for the y label and the widest tick label (or category name).
double natural_left(const Chart& c, const Range& ry) {
  double label_w = 0;
  if (!c.y.categories.empty()) {
    for (const auto& cat : c.y.categories) label_w = std::max(label_w, text_width(cat, kTickFontPt));
  } else {
    const Ticks yt = nice_ticks(ry.lo, ry.hi, c.y.max_ticks);
    for (double v : yt.values) label_w = std::max(label_w, text_width(tick_label(v, yt.decimals), kTickFontPt));
  }
  const double ylabel_w = c.y.label.empty() ? 0 : kLabelFontPt + 3;
  return 4 + ylabel_w + label_w + 4;
}

void render_chart(fmt::memory_buffer& out, const Chart& c, double top, double width, const std::string& clip_id,
                  double min_left) {
  auto it = std::back_inserter(out);
  const bool categorical = !c.y.categories.empty();
  auto [rx, ry] = data_ranges(c);

  // Vertical layout: title, note, legend, plot, x tick labels, x label.
  double y = top + 2;
  if (!c.title.empty()) {
    y += kTitleFontPt + 1;
    text(out, 4, y, c.title, kTitleFontPt, "start", R"( font-weight="bold")");
  }
  for (std::size_t b = 0, e = 0; !c.note.empty() && b <= c.note.size(); b = e + 1) {
    e = std::min(c.note.find('\n', b), c.note.size());
    y += kTickFontPt + 1.5;
    text(out, 4, y, std::string_view(c.note).substr(b, e - b), kTickFontPt, "start", R"( font-style="italic" fill="#333333")");
  }
  const auto entries = legend_entries(c);
  const auto rows = legend_rows(entries, width - 12);
  const double legend_top = y + 2;
  y += 2 + static_cast<double>(rows.size()) * kLegendLinePt;

  Ticks yt;
  if (!categorical) yt = nice_ticks(ry.lo, ry.hi, c.y.max_ticks);
  Mapping m{};
  m.px0 = std::max(min_left, natural_left(c, ry));
  m.px1 = width - 8;
  m.py0 = y + 4;
  m.py1 = top + c.height_pt - (c.x.label.empty() ? 13 : 24);
  if (m.py1 - m.py0 < 20) m.py1 = m.py0 + 20;
  m.x0 = rx.lo;
  m.x1 = rx.hi;
  m.y0 = ry.lo;
  m.y1 = ry.hi;
  if (c.equal_axes && !categorical) {
    // Same scale on both axes: extend the range of the axis that would be drawn at the larger scale.
    const double sx = (m.px1 - m.px0) / (m.x1 - m.x0);
    const double sy = (m.py1 - m.py0) / (m.y1 - m.y0);
    const double s = std::min(sx, sy);
    const double cx = (m.x0 + m.x1) / 2, cy = (m.y0 + m.y1) / 2;
    const double hx = (m.px1 - m.px0) / s / 2, hy = (m.py1 - m.py0) / s / 2;
    m.x0 = cx - hx;
    m.x1 = cx + hx;
    m.y0 = cy - hy;
    m.y1 = cy + hy;
    yt = nice_ticks(m.y0, m.y1, c.y.max_ticks);
  }
  const Ticks xt = nice_ticks(m.x0, m.x1, c.x.max_ticks);

  // Plot frame, clip, grid.
  fmt::format_to(it, R"(<clipPath id="{}"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath>)", clip_id,
                 num(m.px0), num(m.py0), num(m.px1 - m.px0), num(m.py1 - m.py0));
  out.push_back('\n');
  fmt::format_to(it, R"x(<g clip-path="url(#{})">)x", clip_id);
  out.push_back('\n');
  const std::size_t nrows = c.y.categories.size();
  const double row_h = categorical ? (m.py1 - m.py0) / static_cast<double>(nrows) : 0.0;
  for (const Band& b : c.bands) {
    double by0 = m.py0, by1 = m.py1;
    if (categorical && b.row >= 0) {
      by0 = m.py0 + row_h * b.row + 1.5;
      by1 = by0 + row_h - 3;
    }
    const double bx0 = m.sx(b.x0), bx1 = m.sx(b.x1);
    fmt::format_to(it, R"(<rect x="{}" y="{}" width="{}" height="{}" fill="{}"/>)", num(bx0), num(by0),
                   num(std::max(0.01, bx1 - bx0)), num(by1 - by0), escape_xml(b.fill));
    out.push_back('\n');
  }
  if (!categorical) {
    for (double v : yt.values) {
      fmt::format_to(it, R"(<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#DDDDDD" stroke-width="0.4"/>)",
                     num(m.px0), num(m.sy(v)), num(m.px1), num(m.sy(v)));
      out.push_back('\n');
    }
  }
  for (double v : xt.values) {
    fmt::format_to(it, R"(<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#DDDDDD" stroke-width="0.4"/>)",
                   num(m.sx(v)), num(m.py0), num(m.sx(v)), num(m.py1));
    out.push_back('\n');
  }
  if (!categorical && m.y0 < 0 && m.y1 > 0) {
    fmt::format_to(it, R"(<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#999999" stroke-width="0.5"/>)",
                   num(m.px0), num(m.sy(0)), num(m.px1), num(m.sy(0)));
    out.push_back('\n');
  }
  for (const EventLine& e : c.events) {
    fmt::format_to(it, R"(<line x1="{}" y1="{}" x2="{}" y2="{}" {}/>)", num(m.sx(e.x)), num(m.py0), num(m.sx(e.x)),
                   num(m.py1), style_attrs(e.style));
    out.push_back('\n');
  }
  for (const Series& s : c.series) {
    if (categorical) continue;
    const auto runs = thin(s, m);
    if (s.line) {
      for (const auto& run : runs) {
        if (run.size() < 2) continue;
        fmt::format_to(it, R"(<polyline {} points=")", style_attrs(s.style));
        bool first = true;
        for (const auto& p : run) {
          fmt::format_to(it, "{}{},{}", first ? "" : " ", num(p[0]), num(p[1]));
          first = false;
        }
        fmt::format_to(it, "\"/>\n");
      }
    }
    if (s.marker) {
      for (const auto& run : runs) {
        for (const auto& p : run) marker(out, *s.marker, p[0], p[1], s.marker_size_pt, s.style);
      }
    }
  }
  fmt::format_to(it, "</g>\n");
  if (c.time_cursor) {
    fmt::format_to(it,
                   R"(<line class="mmocap-cursor" data-t0="{}" data-t1="{}" data-x0="{}" data-x1="{}" x1="{}" y1="{}" )"
                   R"(x2="{}" y2="{}" stroke="#CC79A7" stroke-width="1.2" visibility="hidden"/>)",
                   m.x0, m.x1, num(m.px0), num(m.px1), num(m.px0), num(m.py0), num(m.px0), num(m.py1));
    out.push_back('\n');
  }
  // Event labels at the top inside the frame; a label that would overprint one already placed is left out (its
  // line stays), so that a burst of events does not turn into a smear of text.
  std::vector<std::array<double, 2>> placed;
  for (const EventLine& e : c.events) {
    if (e.label.empty()) continue;
    const double ex = m.sx(e.x);
    if (ex < m.px0 - 0.5 || ex > m.px1 + 0.5) continue;
    const double w = text_width(e.label, kTickFontPt);
    const double x0 = e.label_left ? ex - 1.5 - w : ex + 1.5, x1 = x0 + w;
    const bool overlaps = std::any_of(placed.begin(), placed.end(),
                                      [&](const std::array<double, 2>& p) { return x0 < p[1] + 1 && x1 > p[0] - 1; });
    if (overlaps) continue;
    placed.push_back({x0, x1});
    text(out, e.label_left ? ex - 1.5 : ex + 1.5, m.py0 + kTickFontPt, e.label, kTickFontPt,
         e.label_left ? "end" : "start", R"( fill="#333333")");
  }

  // Frame and ticks.
  fmt::format_to(it, R"(<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#000000" stroke-width="0.6"/>)",
                 num(m.px0), num(m.py0), num(m.px1 - m.px0), num(m.py1 - m.py0));
  out.push_back('\n');
  for (double v : xt.values) {
    const double x = m.sx(v);
    fmt::format_to(it, R"(<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#000000" stroke-width="0.6"/>)", num(x),
                   num(m.py1), num(x), num(m.py1 + 3));
    out.push_back('\n');
    text(out, x, m.py1 + 3 + kTickFontPt, tick_label(v, xt.decimals), kTickFontPt, "middle");
  }
  if (categorical) {
    for (std::size_t i = 0; i < nrows; ++i) {
      text(out, m.px0 - 3, m.py0 + row_h * (static_cast<double>(i) + 0.5) + kTickFontPt * 0.35, c.y.categories[i],
           kTickFontPt, "end");
    }
  } else {
    for (double v : yt.values) {
      const double yy = m.sy(v);
      fmt::format_to(it, R"(<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#000000" stroke-width="0.6"/>)",
                     num(m.px0 - 3), num(yy), num(m.px0), num(yy));
      out.push_back('\n');
      text(out, m.px0 - 4, yy + kTickFontPt * 0.35, tick_label(v, yt.decimals), kTickFontPt, "end");
    }
  }
  if (!c.x.label.empty()) text(out, (m.px0 + m.px1) / 2, m.py1 + 3 + kTickFontPt + 2 + kLabelFontPt, c.x.label,
                                kLabelFontPt, "middle");
  if (!c.y.label.empty()) {
    const double lx = 4 + kLabelFontPt * 0.8, ly = (m.py0 + m.py1) / 2;
    text(out, lx, ly, c.y.label, kLabelFontPt, "middle",
         fmt::format(R"x( transform="rotate(-90 {} {})")x", num(lx), num(ly)));
  }

  // Legend rows.
  double ly = legend_top;
  for (const auto& row : rows) {
    double lx = 6;
    const double mid = ly + kLegendLinePt / 2 + 0.5;
    for (const LegendEntry* e : row) {
      if (!e->fill.empty()) {
        fmt::format_to(it, R"(<rect x="{}" y="{}" width="{}" height="7" fill="{}" stroke="#666666" stroke-width="0.3"/>)",
                       num(lx + 3), num(mid - 3.5), num(kSwatchPt - 6), escape_xml(e->fill));
        out.push_back('\n');
      } else if (e->marker) {
        marker(out, *e->marker, lx + kSwatchPt / 2, mid, 3.5, e->style);
      } else {
        fmt::format_to(it, R"(<line x1="{}" y1="{}" x2="{}" y2="{}" {}/>)", num(lx), num(mid), num(lx + kSwatchPt),
                       num(mid), style_attrs(e->style));
        out.push_back('\n');
      }
      text(out, lx + kSwatchPt + 3, mid + kLegendFontPt * 0.35, e->label, kLegendFontPt, "start");
      lx += entry_width(*e);
    }
    ly += kLegendLinePt;
  }
}

}  // namespace

double estimate_text_width(std::string_view text, double font_pt) { return text_width(text, font_pt); }

std::string escape_xml(std::string_view t) {
  std::string s;
  s.reserve(t.size());
  for (char ch : t) {
    switch (ch) {
      case '&': s += "&amp;"; break;
      case '<': s += "&lt;"; break;
      case '>': s += "&gt;"; break;
      case '"': s += "&quot;"; break;
      case '\'': s += "&#39;"; break;
      default:
        // Control characters other than tab and newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n') {
          s += ' ';
        } else {
          s += ch;
        }
    }
  }
  return s;
}

namespace {

// The smallest step of 1, 2, 2.5 or 5 x 10^k that puts at most max_ticks ticks on [lo, hi] (on the range
// widened to multiples of the step, when `widened`).
double choose_step(double lo, double hi, int max_ticks, bool widened) {
  const double raw = (hi - lo) / std::max(1, max_ticks - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {mag / 10, mag, mag * 10, mag * 100}) {
    for (double f : {1.0, 2.0, 2.5, 5.0}) {
      if (f == 2.5 && m < 1.0) continue;  // 0.25-style steps only where they print short (25, 250, ...)
      const double step = f * m;
      const double first = widened ? std::floor(lo / step + 1e-9) : std::ceil(lo / step - 1e-9);
      const double last = widened ? std::ceil(hi / step - 1e-9) : std::floor(hi / step + 1e-9);
      if (last - first + 1 <= max_ticks) return step;
    }
  }
  return mag * 1000;
}

}  // namespace

Ticks nice_ticks(double lo, double hi, int max_ticks) {
  Ticks t;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) {
    t.values.push_back(std::isfinite(lo) ? lo : 0.0);
    return t;
  }
  max_ticks = std::max(2, max_ticks);
  const double step = choose_step(lo, hi, max_ticks, false);
  t.step = step;
  const double first = std::ceil(lo / step - 1e-9);
  const double last = std::floor(hi / step + 1e-9);
  for (double k = first; k <= last; k += 1) t.values.push_back(k * step);
  t.decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  // A step like 0.25 or 2.5 needs one more digit than its magnitude.
  const double scaled = step * std::pow(10.0, t.decimals);
  if (std::abs(scaled - std::round(scaled)) > 1e-6) ++t.decimals;
  return t;
}

void expand_to_nice(double& lo, double& hi, int max_ticks) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) return;
  const double step = choose_step(lo, hi, std::max(2, max_ticks), true);
  lo = std::floor(lo / step + 1e-9) * step;
  hi = std::ceil(hi / step - 1e-9) * step;
}

std::string tick_label(double value, int decimals) {
  std::string s = fmt::format("{:.{}f}", value, std::max(0, decimals));
  if (s.find_first_not_of("-0.") == std::string::npos) return fmt::format("{:.{}f}", 0.0, std::max(0, decimals));
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

LineStyle palette_style(std::size_t index) {
  static constexpr std::array<std::array<const char*, 2>, 7> kStyles = {{
      {"#000000", ""},               // black, solid
      {"#D55E00", "5 2.5"},          // vermillion, dashed
      {"#0072B2", "1.2 1.8"},        // blue, dotted
      {"#009E73", "6 2 1.5 2"},      // bluish green, dash-dot
      {"#CC79A7", "9 2.5"},          // reddish purple, long dash
      {"#E69F00", "5 1.5 1.2 1.5 1.2 1.5"},  // orange, dash-dot-dot
      {"#56B4E9", "2.5 1.5"},        // sky blue, short dash
  }};
  const auto& s = kStyles[index % kStyles.size()];
  return LineStyle{s[0], s[1], index == 0 ? 1.0 : 1.2};
}

std::string palette_fill(std::size_t index) {
  // Okabe-Ito tints, ordered so that neighbours differ in lightness too.
  static constexpr std::array<const char*, 8> kFills = {"#BBBBBB", "#56B4E9", "#009E73", "#E69F00",
                                                        "#D55E00", "#CC79A7", "#0072B2", "#F0E442"};
  return kFills[index % kFills.size()];
}

std::string render(const Figure& f, bool standalone) {
  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  double height = 0;
  for (const Chart& c : f.charts) height += c.height_pt;
  height = std::max(height, 1.0);
  if (standalone) fmt::format_to(it, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  fmt::format_to(it,
                 R"(<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="{}mm" height="{}mm" viewBox="0 0 {} {}" font-family="{}" role="img">)",
                 num(f.width_pt * 25.4 / 72), num(height * 25.4 / 72), num(f.width_pt), num(height), kFontFamily);
  out.push_back('\n');
  if (!f.title.empty()) fmt::format_to(it, "<title>{}</title>\n", escape_xml(f.title));
  fmt::format_to(it, R"(<rect x="0" y="0" width="{}" height="{}" fill="#FFFFFF"/>)", num(f.width_pt), num(height));
  out.push_back('\n');
  // Charts that share a time axis share the plot area's left edge, so that an instant lines up between them.
  double shared_left = 0;
  for (const Chart& c : f.charts) {
    if (f.align_plots && !c.equal_axes) shared_left = std::max(shared_left, natural_left(c, data_ranges(c).ry));
  }
  double top = 0;
  std::size_t k = 0;
  for (const Chart& c : f.charts) {
    render_chart(out, c, top, f.width_pt, fmt::format("{}-clip{}", escape_xml(f.id), k++),
                 f.align_plots && !c.equal_axes ? shared_left : 0.0);
    top += c.height_pt;
  }
  fmt::format_to(it, "</svg>\n");
  return fmt::to_string(out);
}

}  // namespace mmocap::svg
