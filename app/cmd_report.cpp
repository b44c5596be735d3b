// mmocap report INPUT... [--body BODY.json] [--truth TRUTH.csv] -o REPORT.html [--force]: --body for the full
// suit; a feet-only recording (both feet, one foot, pelvis + feet) needs none and gets the stride tables only.
// Runs the whole job (orientation filters, zupt, the paper's method and INT) and writes one self-contained HTML page:
// the recording's summary, the calibration used, the figures, the evaluation when a truth is given, every
// setting, the version (docs/REPORTS.md).

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "body_option.hpp"
#include "commands.hpp"
#include "trajectory_option.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/core/sensor_configuration.hpp"
#include "mmocap/calibration/mounting.hpp"
#include "mmocap/evaluation/metrics.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/pipeline/estimate.hpp"
#include "mmocap/pipeline/estimate_recording.hpp"
#include "mmocap/pipeline/feet_estimate.hpp"
#include "mmocap/pipeline/heading_fallback.hpp"
#include "mmocap/report/html_report.hpp"
#include "mmocap/report/playback.hpp"
#include "mmocap/report/plots.hpp"
#include "mmocap/report/result_report.hpp"
#include "mmocap/report/stride_tables.hpp"
#include "estimate_flags.hpp"
#include "recording_options.hpp"
#include "terminal_progress.hpp"

namespace mmocap::cli {

namespace {

struct ReportConfig {
  RecordingOptions recording;
  std::string body;
  bool allow_any_body = false;  // --allow-any-body
  std::string truth;
  std::string truth_format = "csv";
  std::string output;
  std::string align;  // "" = start+yaw, as the README's numbers are evaluated
  EstimateFlags flags;
  bool calibrate = false;
  bool playback = true;
  bool quiet = false;
  double playback_fps = 25.0;
  bool force = false;
};

// A shell word that pastes back as it is.
std::string quoted(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=+:,") ==
                        std::string::npos) {
    return s;
  }
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string command_line(const ReportConfig& c) {
  std::string cmd = "mmocap report";
  for (const auto& p : c.recording.paths) cmd += " " + quoted(p);
  if (c.recording.format != "auto") cmd += " --format " + quoted(c.recording.format);
  if (!c.recording.sensors_json.empty()) cmd += " --sensors " + quoted(c.recording.sensors_json);
  for (const auto& p : c.recording.plausible) cmd += " --plausible " + quoted(p);
  if (!c.body.empty()) cmd += " --body " + quoted(c.body);
  if (c.allow_any_body) cmd += " --allow-any-body";
  if (!c.truth.empty()) cmd += " --truth " + quoted(c.truth);
  if (c.truth_format != "csv") cmd += " --truth-format " + quoted(c.truth_format);
  if (!c.align.empty()) cmd += " --align " + quoted(c.align);
  cmd += c.flags.command_line(quoted);
  if (c.calibrate) cmd += " --calibrate";
  if (!c.playback) cmd += " --no-playback";
  if (c.playback_fps != 25.0) cmd += fmt::format(" --playback-fps {}", c.playback_fps);
  return cmd + " -o " + quoted(c.output);
}

// A file with its size and checksum; a folder as each of its files (an Xsens export).
void add_input_rows(std::vector<report::KeyValue>& rows, const std::string& what, const std::string& path) {
  std::vector<std::string> files;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    for (const auto& e : std::filesystem::directory_iterator(path, ec)) {
      if (e.is_regular_file()) files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(path);
  }
  for (const auto& f : files) {
    const auto fp = report::fingerprint_file(f);
    rows.push_back({what, f, fmt::format("{} bytes, FNV-1a 64 {}", fp.bytes, fp.fnv1a64)});
  }
}

// The 3D playback, where three.js is installed; a note says why it is missing where it is not.
void add_playback(report::ResultReport& r, const Trajectory& estimate, const Body& body, const Trajectory* truth,
                  double fps) {
  const auto three = report::find_three_js();
  if (!three) {
    r.notes.push_back("No 3D playback: three.js was not found (Debian's libjs-three, /usr/share/javascript/three, "
                      "or MMOCAP_THREE_JS=FOLDER); scripts/install-deps.sh installs it.");
    return;
  }
  report::PlaybackOptions opt;
  opt.frame_rate_hz = fps;
  r.playback_html = report::make_playback_html(report::make_playback_data({&estimate, &body, truth}, opt));
  r.playback_scripts = {three->three, three->controls, report::playback_script()};
  r.playback_caption = fmt::format(
      "The estimate (zupt) as a body: pelvis vermillion, left leg blue, right leg orange, from the segment "
      "orientations and the body file's lengths, at {:g} frames a second; a disc under a foot marks the support "
      "leg. Black: the truth's root{}, on the estimate's axes as in the figure below. Drag to turn the view, "
      "scroll to zoom; the timeline also moves the cursor in the time plots.",
      fps, truth != nullptr && truth->has_orientations() ? " and body" : " path");
}

// The stride tables from the foot sensors' own strapdowns (as `mmocap gait` finds them), when the recording has
// any; a foot that gives none is a note, not a failed report.
void add_strides(report::ResultReport& r, const Recording& rec, const Body* body, const pipeline::EstimateOptions& opt) {
  const SensorSet set = find_sensor_set(rec);
  if (!set.has(Segment::foot_l) && !set.has(Segment::foot_r)) return;
  try {
    const auto feet = pipeline::estimate_feet(rec, body, pipeline::feet_options(opt));
    r.stride_summary = report::stride_summary_table(feet.strides);
    r.strides = report::stride_rows_table(feet.strides);
  } catch (const InputError& e) {
    r.notes.push_back(std::string("No stride table: ") + e.what());
  }
}

void add_common_rows(report::ResultReport& r, const ReportConfig& c, const Recording& rec,
                     const pipeline::EstimateOptions& opt) {
  r.recording = summarize(rec);
  r.title = report::recording_title(*r.recording);
  r.version = MMOCAP_VERSION;
  r.command_line = command_line(c);
  for (const auto& p : c.recording.paths) add_input_rows(r.inputs, "recording", p);
  if (!c.recording.sensors_json.empty()) add_input_rows(r.inputs, "sensors", c.recording.sensors_json);
  if (!c.body.empty()) add_input_rows(r.inputs, "body", c.body);
  r.settings = report::settings_rows(opt);
}

void write_report(const report::ResultReport& r, const ReportConfig& c, Progress& progress) {
  progress.begin("writing", 0);
  OutputFile out(c.output, c.force);
  out.write(report::make_result_report(r));
  out.commit();
  progress.finish();
  fmt::print("wrote {}\n", c.output);
}

// Feet without thighs and shanks (docs/GAIT.md): no root, no figures; the summary and the stride tables.
void run_feet_report(const ReportConfig& c, const Recording& rec, const SensorSet& set,
                     const pipeline::EstimateOptions& opt, Progress& progress) {
  std::optional<Body> body;
  if (!c.body.empty()) body = read_body_json(c.body, {.allow_any_lengths = c.allow_any_body});
  report::ResultReport r;
  add_common_rows(r, c, rec, opt);
  progress.begin("estimating the feet", 0);
  add_strides(r, rec, body ? &*body : nullptr, opt);
  r.notes.push_back(fmt::format("{}: the feet's own zero-velocity strapdowns and their stride parameters; no root "
                                "(that needs the full suit; docs/GAIT.md).", describe(set)));
  for (const std::string& w : rec.warnings) r.notes.push_back("Degraded data: " + w + ".");
  write_report(r, c, progress);
}

void run_report(const ReportConfig& c) {
  check_can_write(c.output, c.force);
  const std::string align_name = c.align.empty() ? "start+yaw" : c.align;
  const auto align = evaluation::find_alignment(align_name);
  if (!align) throw InputError("--align: expected none, start or start+yaw, got '" + c.align + "'");
  pipeline::EstimateOptions opt = c.flags.options();  // a bad --param is refused before any reading
  opt.write_orientations = true;                      // for the measured vertical force of the Fig. 2 panel
  opt.method = pipeline::Method::zupt;                // the headline, as estimate's default; paper and INT beside
  Progress progress = make_terminal_progress(c.quiet);
  opt.progress = &progress;

  progress.begin("reading", 0);
  const Recording rec = c.recording.load();
  pipeline::check_options_fit(rec, opt);
  const SensorSet set = find_sensor_set(rec);
  if (set.configuration == SensorConfiguration::feet || set.configuration == SensorConfiguration::one_foot ||
      set.configuration == SensorConfiguration::pelvis_feet) {
    run_feet_report(c, rec, set, opt, progress);
    return;
  }
  if (c.body.empty()) {
    throw InputError(rec.source + ": --body is needed for " + describe(set) +
                     " (the chain's segment lengths); only a feet-only recording is reported without one");
  }
  const Body body_file = read_body_json(c.body, {.allow_any_lengths = c.allow_any_body});
  // The mountings from the body file where it has all of them, else (or with --calibrate) from the recording.
  std::optional<MountingCalibration> calibration;
  if (c.calibrate || !body_file.has_all_mountings()) {
    progress.begin("calibrating", 0);
    calibration = calibrate_mountings(rec);
  }
  const Body body = calibration ? with_mountings(body_file, *calibration) : body_file;
  (void)pipeline::require_mountings(body, c.body);
  std::optional<Trajectory> truth;
  if (!c.truth.empty()) {
    truth = read_trajectory_option(c.truth, c.truth_format, "--truth-format");
  }

  std::string heading_warning;
  opt = pipeline::resolve_heading(rec, opt, &heading_warning);
  const pipeline::EstimatePair both = pipeline::estimate_both(rec, body, opt);

  report::ResultReport r;
  add_common_rows(r, c, rec, opt);
  if (truth) add_input_rows(r.inputs, "truth", c.truth);
  r.calibration = report::calibration_rows(body, c.body, calibration ? &*calibration : nullptr);
  add_strides(r, rec, &body, opt);

  // Every method laid over the truth as the table evaluates it; the figure then shows the truth on the
  // estimate's axes (x forward at the start), turned back by the estimate's own alignment.
  std::optional<evaluation::Metrics> m_zupt, m_paper, m_int;
  if (truth) {
    progress.begin("evaluating", 0);
    m_zupt = evaluation::evaluate(both.zupt, *truth, *align);
    m_paper = evaluation::evaluate(both.paper, *truth, *align);
    m_int = evaluation::evaluate(both.int_baseline, *truth, *align);
    r.evaluation = report::evaluation_table({{"zupt", *m_zupt}, {"paper", *m_paper}, {"INT", *m_int}});
  }
  const auto on_estimate_axes = [&](const Trajectory& t, const std::optional<evaluation::Metrics>& m) {
    return m ? evaluation::unaligned(evaluation::aligned(t, m->alignment), m_zupt->alignment) : t;
  };
  const std::optional<Trajectory> truth_drawn =
      truth ? std::optional<Trajectory>(evaluation::unaligned(*truth, m_zupt->alignment)) : std::nullopt;
  const Trajectory int_drawn = on_estimate_axes(both.int_baseline, m_int);
  const Trajectory paper_drawn = on_estimate_axes(both.paper, m_paper);

  progress.begin("plotting", 0);
  report::PlotInput in;
  in.estimate = {"estimate", &both.zupt};
  if (truth_drawn) in.truth = report::PlotTrajectory{"truth", &*truth_drawn};
  in.compare.push_back({"INT", &int_drawn});
  in.compare.push_back({"paper", &paper_drawn});
  in.f_z_mps2 = report::calc_pelvis_vertical_force(rec, both.paper, body);
  in.f_z_label = "pelvis sensor, vertical in W";
  report::PlotOptions popt;
  popt.id = "result";
  popt.title = r.title;
  popt.time_cursor = c.playback;
  r.figures.push_back(report::make_result_figure(in, popt));
  if (c.playback) add_playback(r, both.zupt, body, truth_drawn ? &*truth_drawn : nullptr, c.playback_fps);
  r.figure_captions.push_back(
      "Top: the root's path seen from above (equal axes; x forward and y left at the start). Then the displacement "
      "per axis over time, the root's vertical specific force with the begin (BoJ) and end (EoJ) of each jump, "
      "and the gait phase and support leg. Dashed vermillion: the estimate (zupt: the paper's chain re-anchored on "
      "the feet's zero-velocity strapdowns, docs/METHOD.md, as mmocap estimate gives it); dotted blue: INT "
      "(double integration of the pelvis acceleration); the third line: the paper's method alone; solid black: "
      "the truth." + (truth ? " " + report::alignment_caption(*m_zupt, *m_paper, *m_int) : std::string()));
  r.notes.push_back(in.f_z_mps2.empty()
                        ? "The vertical specific force is derived from the root's height (the truth's where one is "
                          "given): the estimate has no pelvis orientation to turn the measured one into W."
                        : "The vertical specific force is the pelvis sensor's, turned into W with the estimated "
                          "orientation and mounting; the jump detection also moves it to the root (lever arm), "
                          "which this curve does not.");
  if (!r.recording->still) {
    r.notes.push_back("The recording does not begin with a still stance: the filters start from a moving body.");
  }
  for (const std::string& w : rec.warnings) r.notes.push_back("Degraded data: " + w + ".");
  if (!heading_warning.empty()) r.notes.push_back(heading_warning + ".");

  write_report(r, c, progress);
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto c = std::make_shared<ReportConfig>();
  auto* cmd = app.add_subcommand("report", "Run the whole job on a recording and write one self-contained HTML "
                                           "report: summary, calibration, figures, evaluation, settings");
  add_recording_options(cmd, c->recording);
  cmd->add_option("--body", c->body,
                  "Body file with the lengths, and the sensor mountings unless they are calibrated (*.body.json); "
                  "optional for a feet-only recording (it then places the feet hip width apart: stride width)");
  add_allow_any_body_flag(cmd, c->allow_any_body);
  cmd->add_option("--truth", c->truth, "Truth to evaluate against and draw (*.truth.csv, or see --truth-format)");
  cmd->add_option("--truth-format", c->truth_format, "csv (docs/FORMATS.md), vicon-csv or bvh (docs/FORMATS-REAL.md)")
      ->check(CLI::IsMember({"csv", "vicon-csv", "bvh"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", c->output, "HTML file to write")->required();
  cmd->add_option("--align", c->align,
                  "Alignment of each estimate onto the truth, for the table and the figure: start+yaw (the "
                  "default: start, then the one best constant yaw), start or none")
      ->check(CLI::IsMember({"none", "start", "start+yaw"}));
  add_estimate_flags(cmd, c->flags);
  cmd->add_flag("--calibrate", c->calibrate,
                "Find the sensor mountings from the recording (still stance, first steps) even where the body "
                "file gives them; without it, only where it does not");
  cmd->add_flag("!--no-playback", c->playback, "Leave out the 3D playback (and three.js, 0.9 MB)");
  cmd->add_option("--playback-fps", c->playback_fps, "Frames per second of the 3D playback")
      ->check(CLI::Range(1.0, 200.0))
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", c->quiet, "No progress line (there is none anyway where stderr is not a terminal)");
  cmd->add_flag("--force", c->force, "Replace an existing output file");
  cmd->callback([c] { run_report(*c); });
}

}  // namespace mmocap::cli
