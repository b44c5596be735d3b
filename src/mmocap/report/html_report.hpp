#pragma once
// One self-contained HTML file per result (docs/REPORTS.md): inline CSS, inline SVG figures, inline scripts
// (the 3D playback), no external resource of any kind, so that it opens anywhere without a network and can be mailed or archived
// as it is. Text is escaped everywhere; the library never writes files here: render() returns the page.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mmocap/report/recording_summary.hpp"
#include "mmocap/report/svg.hpp"

namespace mmocap::report {

// Escapes text for HTML (the same rules as XML: & < > " ').
std::string escape_html(std::string_view text);

struct KeyValue {
  std::string key;
  std::string value;
  std::string note;  // unit or meaning; may be empty
};

struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header
  std::string note;                            // small print under the table
};

// A page built section by section.
class HtmlReport {
 public:
  explicit HtmlReport(std::string title);

  void section(std::string_view title, std::string_view id = "");  // <h2>; closes the previous section
  void paragraph(std::string_view text);
  void key_values(const std::vector<KeyValue>& rows, std::string_view caption = "");
  void table(const Table& table);
  // The figure inline (its element ids must be distinct on the page: set Figure::id).
  void figure(const svg::Figure& figure, std::string_view caption);
  void code(std::string_view text);    // preformatted (a command line)
  // Markup made by the report's own code (not text: it is not escaped), e.g. the playback's player.
  void markup(std::string_view html);
  // A script, inline at the end of the body, in the order added. A page with scripts allows inline ones in its
  // Content-Security-Policy; it still loads nothing. The text must not contain "</script".
  void script(std::string_view js);
  void footer(std::string_view text);  // small print at the end of the page

  std::string render() const;

 private:
  std::string title_;
  std::string body_;
  std::string footer_;
  std::string scripts_;
  bool in_section_ = false;
};

// Everything a result report shows; the command fills it (app/cmd_report.cpp).
struct ResultReport {
  std::string title = "mmocap report";
  std::string version;                    // mmocap's
  std::string command_line;               // how to make this report again
  std::vector<KeyValue> inputs;           // files read: path, size, checksum
  std::optional<RecordingSummary> recording;
  std::vector<KeyValue> calibration;      // how each sensor sits on its segment, and where that came from
  // The 3D playback (playback.hpp): the player's markup, and the scripts it needs (three.js, its orbit
  // controls, the player) in loading order; empty: no playback.
  std::string playback_html;
  std::vector<std::string> playback_scripts;
  std::string playback_caption;
  std::vector<svg::Figure> figures;
  std::vector<std::string> figure_captions;  // one per figure
  std::optional<Table> evaluation;        // when a truth was given
  // The stride parameters from the foot sensors (stride_tables.hpp): the summary and one row per stride and
  // foot. Shown after the evaluation when present.
  std::optional<Table> stride_summary;
  std::optional<Table> strides;
  std::vector<std::string> notes;         // warnings and remarks about this result
  std::vector<KeyValue> settings;         // every parameter of the estimate
};

// The recording's summary (what `mmocap info` prints) as rows.
std::vector<KeyValue> summary_rows(const RecordingSummary& summary);

// The page: summary, calibration, figures, evaluation, notes, settings, version.
std::string make_result_report(const ResultReport& report);

// FNV-1a 64-bit checksum of a file's bytes, as 16 hex digits, and its size: to tell later which input made a
// report. Throws InputError when the file cannot be read.
struct FileFingerprint {
  std::uintmax_t bytes = 0;
  std::string fnv1a64;
};
FileFingerprint fingerprint_file(const std::string& path);

}  // namespace mmocap::report
