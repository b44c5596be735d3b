#include "mmocap/report/html_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "mmocap/core/error.hpp"

namespace mmocap::report {

namespace {

// Print-friendly, readable on a phone, no web font (nothing to fetch).
constexpr const char* kCss = R"css(
:root { color-scheme: light; }
body { font-family: Helvetica, Arial, 'Liberation Sans', sans-serif; color: #111; background: #fff;
       max-width: 60rem; margin: 1.5rem auto; padding: 0 1rem; line-height: 1.4; }
h1 { font-size: 1.6rem; margin-bottom: 0.2rem; }
h2 { font-size: 1.2rem; border-bottom: 1px solid #c9c9c9; padding-bottom: 0.2rem; margin-top: 2rem; }
table { border-collapse: collapse; margin: 0.5rem 0 1rem; font-size: 0.92rem; }
caption { text-align: left; font-weight: bold; padding-bottom: 0.3rem; }
th, td { border: 1px solid #c9c9c9; padding: 0.2rem 0.5rem; text-align: left; vertical-align: top; }
th { background: #f3f3f3; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
td.note, p.note { color: #545454; font-size: 0.85rem; }
figure { margin: 1rem 0; }
figure svg { width: 100%; max-width: 42rem; height: auto; display: block; border: 1px solid #eee; }
figcaption { font-size: 0.9rem; color: #343434; margin-top: 0.3rem; max-width: 42rem; }
pre { background: #f6f6f6; padding: 0.5rem; overflow-x: auto; white-space: pre-wrap; word-break: break-all; }
footer { margin-top: 2.5rem; font-size: 0.8rem; color: #545454; border-top: 1px solid #c9c9c9; padding-top: 0.5rem; }
.playback { margin: 1rem 0; max-width: 42rem; }
.playback-view { width: 100%; height: 24rem; border: 1px solid #b0b0b0; }
.playback-bar { display: flex; gap: 0.6rem; align-items: center; margin-top: 0.3rem; font-size: 0.9rem; }
.playback-time { flex: 1; }
.playback-clock { font-variant-numeric: tabular-nums; min-width: 15rem; }
.playback-legend { font-size: 0.85rem; color: #343434; }
.swatch { display: inline-block; width: 0.8rem; height: 0.8rem; vertical-align: middle; border: 1px solid #666; }
@media print { figure { break-inside: avoid; } .playback-bar { display: none; } }
)css";

bool looks_numeric(std::string_view s) {
  if (s.empty()) return false;
  std::size_t digits = 0;
  for (char c : s) {
    if (c >= '0' && c <= '9') {
      ++digits;
    } else if (c != '.' && c != '-' && c != '+' && c != ' ' && c != '%' && c != 'e') {
      return false;
    }
  }
  return digits > 0;
}

std::string fmt_num(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  return fmt::format("{:.{}f}", v, decimals);
}

}  // namespace

std::string escape_html(std::string_view text) { return svg::escape_xml(text); }

HtmlReport::HtmlReport(std::string title) : title_(std::move(title)) {}

void HtmlReport::section(std::string_view title, std::string_view id) {
  if (in_section_) body_ += "</section>\n";
  body_ += id.empty() ? "<section>\n" : fmt::format("<section id=\"{}\">\n", escape_html(id));
  body_ += fmt::format("<h2>{}</h2>\n", escape_html(title));
  in_section_ = true;
}

void HtmlReport::paragraph(std::string_view text) { body_ += fmt::format("<p>{}</p>\n", escape_html(text)); }

void HtmlReport::key_values(const std::vector<KeyValue>& rows, std::string_view caption) {
  body_ += "<table>\n";
  if (!caption.empty()) body_ += fmt::format("<caption>{}</caption>\n", escape_html(caption));
  bool any_note = false;
  for (const auto& r : rows) any_note = any_note || !r.note.empty();
  for (const auto& r : rows) {
    body_ += fmt::format("<tr><th scope=\"row\">{}</th><td{}>{}</td>", escape_html(r.key),
                         looks_numeric(r.value) ? " class=\"num\"" : "", escape_html(r.value));
    if (any_note) body_ += fmt::format("<td class=\"note\">{}</td>", escape_html(r.note));
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void HtmlReport::table(const Table& t) {
  body_ += "<table>\n";
  if (!t.caption.empty()) body_ += fmt::format("<caption>{}</caption>\n", escape_html(t.caption));
  body_ += "<thead><tr>";
  for (const auto& h : t.header) body_ += fmt::format("<th scope=\"col\">{}</th>", escape_html(h));
  body_ += "</tr></thead>\n<tbody>\n";
  for (const auto& row : t.rows) {
    body_ += "<tr>";
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i == 0) {
        body_ += fmt::format("<th scope=\"row\">{}</th>", escape_html(row[i]));
      } else {
        body_ += fmt::format("<td{}>{}</td>", looks_numeric(row[i]) ? " class=\"num\"" : "", escape_html(row[i]));
      }
    }
    body_ += "</tr>\n";
  }
  body_ += "</tbody>\n</table>\n";
  if (!t.note.empty()) body_ += fmt::format("<p class=\"note\">{}</p>\n", escape_html(t.note));
}

void HtmlReport::figure(const svg::Figure& figure, std::string_view caption) {
  body_ += "<figure>\n";
  body_ += svg::render(figure, false);
  if (!caption.empty()) body_ += fmt::format("<figcaption>{}</figcaption>\n", escape_html(caption));
  body_ += "</figure>\n";
}

void HtmlReport::code(std::string_view text) { body_ += fmt::format("<pre>{}</pre>\n", escape_html(text)); }

void HtmlReport::markup(std::string_view html) { body_ += html; }

void HtmlReport::script(std::string_view js) {
  if (js.find("</script") != std::string_view::npos) throw std::invalid_argument("HtmlReport::script: text closes the element");
  scripts_ += "<script>";
  scripts_ += js;
  scripts_ += "</script>\n";
}

void HtmlReport::footer(std::string_view text) { footer_ += fmt::format("<p>{}</p>\n", escape_html(text)); }

std::string HtmlReport::render() const {
  std::string page;
  page.reserve(body_.size() + 4096);
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n";
  // Nothing may be fetched: not even a favicon (the browser would ask for /favicon.ico otherwise).
  page += fmt::format("<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; {}style-src "
                      "'unsafe-inline'; img-src data:\"/>\n",
                      scripts_.empty() ? "" : "script-src 'unsafe-inline'; ");
  page += "<link rel=\"icon\" href=\"data:,\"/>\n";
  page += fmt::format("<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n", escape_html(title_), kCss);
  page += fmt::format("<h1>{}</h1>\n", escape_html(title_));
  page += body_;
  if (in_section_) page += "</section>\n";
  if (!footer_.empty()) page += "<footer>\n" + footer_ + "</footer>\n";
  page += scripts_;
  page += "</body>\n</html>\n";
  return page;
}

std::vector<KeyValue> summary_rows(const RecordingSummary& s) {
  std::vector<KeyValue> rows;
  rows.push_back({"file", s.source, ""});
  rows.push_back({"samples", std::to_string(s.samples), ""});
  rows.push_back({"duration", fmt_num(s.duration_s, 3), fmt::format("s, from t = {:.3f} s", s.start_s)});
  rows.push_back({"rate", fmt_num(s.rate_hz, 2), "Hz (median time step)"});
  std::string names;
  for (const auto& ss : s.sensors) names += (names.empty() ? "" : ", ") + ss.name;
  rows.push_back({"sensors", std::to_string(s.sensors.size()), names});
  for (const auto& ss : s.sensors) {
    std::string channels;
    for (const auto& c : ss.channels) channels += (channels.empty() ? "" : "+") + c.name;
    rows.push_back({"dropped, " + ss.name, std::to_string(ss.dropped), "samples (" + channels + ")"});
  }
  if (s.still) {
    rows.push_back({"still period", fmt_num(s.still->duration_s, 3),
                    fmt::format("s at the start ({} samples): the calibration pose", s.still->end - s.still->begin)});
  } else {
    rows.push_back({"still period", "none", "the recording does not begin with a still stance"});
  }
  if (!s.extra_columns.empty()) {
    std::string cols;
    for (const auto& e : s.extra_columns) cols += (cols.empty() ? "" : ", ") + e;
    rows.push_back({"other columns", cols, ""});
  }
  return rows;
}

std::string make_result_report(const ResultReport& r) {
  // What a reader asks first comes first: show me, how good is it, then what went in and how.
  HtmlReport page(r.title);
  if (!r.figures.empty() || !r.playback_html.empty()) {
    page.section("Result", "result");
    if (!r.playback_html.empty()) {
      page.markup(r.playback_html);
      if (!r.playback_caption.empty()) page.paragraph(r.playback_caption);
      for (const auto& js : r.playback_scripts) page.script(js);
    }
    for (std::size_t i = 0; i < r.figures.size(); ++i) {
      page.figure(r.figures[i], i < r.figure_captions.size() ? r.figure_captions[i] : "");
    }
  }
  if (r.evaluation) {
    page.section("Evaluation against the truth", "evaluation");
    page.table(*r.evaluation);
  }
  if (r.stride_summary || r.strides) {
    page.section("Strides", "strides");
    if (r.stride_summary) page.table(*r.stride_summary);
    if (r.strides) page.table(*r.strides);
  }
  if (!r.notes.empty()) {
    page.section("Notes", "notes");
    for (const auto& n : r.notes) page.paragraph(n);
  }
  if (r.recording) {
    page.section("Recording", "recording");
    page.key_values(summary_rows(*r.recording));
  }
  if (!r.calibration.empty()) {
    page.section("Calibration", "calibration");
    page.key_values(r.calibration, "Sensor mountings q_BS (w, x, y, z) and positions in the segment frame B");
  }
  if (!r.inputs.empty()) {
    page.section("Inputs", "inputs");
    page.key_values(r.inputs);
  }
  page.section("Settings", "settings");
  if (!r.command_line.empty()) {
    page.paragraph("To make this report again:");
    page.code(r.command_line);
  }
  if (!r.settings.empty()) page.key_values(r.settings, "Every parameter of the estimate (SI units)");
  page.footer(fmt::format("Made by mmocap {}: gait pattern-aware displacement estimation for inertial lower-body "
                          "motion capture (Yao et al.). This file is self-contained: it loads nothing.{}",
                          r.version, r.playback_scripts.empty() ? "" : " The 3D playback is drawn by three.js (MIT licence), inlined."));
  return page.render();
}

FileFingerprint fingerprint_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) fail_input(path, 0, "cannot open for reading");
  std::uint64_t h = 0xcbf29ce484222325ULL;
  std::vector<unsigned char> buf(1 << 16);
  FileFingerprint fp;
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) {
    fp.bytes += n;
    for (std::size_t i = 0; i < n; ++i) {
      h ^= buf[i];
      h *= 0x100000001b3ULL;
    }
  }
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) fail_input(path, 0, "read failed");
  fp.fnv1a64 = fmt::format("{:016x}", h);
  return fp;
}

}  // namespace mmocap::report
