#pragma once
// A small SVG writer for the project's figures: a document of panels, each a chart with axes, nice ticks,
// labelled units, a legend, polylines (solid or dashed), markers, shaded bands and vertical event lines.
//
// Units. The document's user unit is the typographic point (1/72 in): a figure 252 units wide is drawn 89 mm
// (3.5 in, one journal column) wide, so a font-size of 8 is 8 pt there. Text never goes below kMinFontPt.
// Data coordinates are whatever the caller plots (SI: seconds, metres, m/s^2); the axis labels carry the unit.
//
// The writer never prints and never touches files: render() returns the SVG text; callers write it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mmocap::svg {

inline constexpr double kMinFontPt = 8.0;      // smallest text at the figure's nominal size
inline constexpr double kColumnWidthPt = 252;  // 3.5 in = 88.9 mm, one journal column

// Escapes text for XML character data and attribute values (& < > " ').
std::string escape_xml(std::string_view text);

// Ticks for an axis over [lo, hi]: steps of 1, 2 or 5 x 10^k, at most max_ticks of them, every tick inside the
// range. A degenerate or non-finite range gives the single value lo (or 0).
struct Ticks {
  std::vector<double> values;
  double step = 1.0;
  int decimals = 0;  // digits after the point that print every tick exactly (step 0.25 -> 2)
};
Ticks nice_ticks(double lo, double hi, int max_ticks = 6);
// Widens [lo, hi] outwards to the enclosing multiples of the nice step, so that the data end on ticks.
void expand_to_nice(double& lo, double& hi, int max_ticks = 6);
// Width of a line of text at `font_pt`, pt, estimated from an average glyph advance (for layout and tests).
double estimate_text_width(std::string_view text, double font_pt);

// A tick value as text with `decimals` digits, "-0" printed as "0", a real minus sign.
std::string tick_label(double value, int decimals);

// How a line is drawn. Every style differs from the others in dash pattern as well as colour, so that lines
// stay apart when printed in grey.
struct LineStyle {
  std::string colour = "#000000";  // CSS colour
  std::string dash;                // SVG stroke-dasharray in pt ("" = solid)
  double width_pt = 1.0;
};

// The palette: Okabe & Ito's colour-blind-safe colours, each with its own dash pattern. index 0 is black solid
// (truth), 1 vermillion dashed (the paper's method), 2 blue dotted (INT), then the other comparison styles.
LineStyle palette_style(std::size_t index);
// Fill colours for categories (bands), colour-blind safe and of distinct lightness.
std::string palette_fill(std::size_t index);

enum class MarkerShape { circle, square, triangle, cross };

struct Series {
  std::string label;         // legend text ("" = not in the legend)
  std::vector<double> x;     // data units; NaN breaks the line
  std::vector<double> y;
  LineStyle style;
  bool line = true;          // draw a polyline through the points
  std::optional<MarkerShape> marker;  // and/or a marker at every point
  double marker_size_pt = 3.0;
  // The polyline is thinned before writing: points closer than this (pt, at nominal size) to the last kept
  // point are dropped; for a time axis (x increasing) only the envelope (first, min, max, last per step) is
  // kept. The figure looks the same and a long recording does not make a huge file.
  double resolution_pt = 0.35;
};

// A shaded span along x (e.g. a gait phase), drawn over the full height of the given row (0 = whole plot).
struct Band {
  double x0 = 0, x1 = 0;
  std::string fill;
  int row = -1;  // -1: the whole plot height; >= 0: row of a categorical y axis
};

// A vertical line at x with a short label on top (e.g. BoJ, EoJ).
struct EventLine {
  double x = 0;
  std::string label;
  LineStyle style{"#555555", "2 1.5", 0.75};
  bool label_left = false;  // label ends at the line (so that two close events do not overprint)
};

struct LegendEntry {
  std::string label;
  LineStyle style;
  std::optional<MarkerShape> marker;
  std::string fill;  // a filled swatch instead of a line (bands)
};

struct Axis {
  std::string label;  // with its unit: "x (m)"
  std::optional<double> min, max;  // fixed range; otherwise from the data, widened to nice ticks
  int max_ticks = 6;
  // Categorical axis (timeline rows): names from top to bottom; replaces numeric ticks.
  std::vector<std::string> categories;
};

struct Chart {
  std::string title;     // drawn above the plot ("" = none)
  std::string note;      // small text under the title (e.g. "derived from z"), one line per newline
  Axis x, y;
  bool equal_axes = false;  // one metre on x is as long as one metre on y (the plot area is shrunk to fit)
  std::vector<Band> bands;
  std::vector<Series> series;
  std::vector<EventLine> events;
  std::vector<LegendEntry> extra_legend;  // entries beyond the series' (e.g. band colours)
  bool legend = true;
  double height_pt = 150;  // the whole panel, title and axis labels included
  // A vertical cursor line, hidden, for a page's script to move along x (the report's playback): a <line
  // class="mmocap-cursor"> with data-t0/data-t1 (the data range of x) and data-x0/data-x1 (where those lie in
  // the SVG's user units).
  bool time_cursor = false;
};

// A figure: charts stacked top to bottom at the same width.
struct Figure {
  std::string title;  // <title> of the SVG (accessible name)
  std::string id = "fig";  // prefix of the element ids inside (clip paths): distinct per figure in one HTML page
  double width_pt = kColumnWidthPt;
  // Charts other than equal-axes ones get one left edge for their plot areas (the widest one's), so that
  // their x axes line up (every time panel shows the same instant at the same place).
  bool align_plots = true;
  std::vector<Chart> charts;
};

// The figure as a standalone SVG document (with XML declaration when `standalone`, else for inlining in HTML).
// Its width and height attributes are in mm, so that it prints at its nominal size.
std::string render(const Figure& figure, bool standalone = true);

}  // namespace mmocap::svg
