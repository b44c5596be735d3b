// mmocap info FILE: what a recording holds.

#include <fmt/format.h>

#include "commands.hpp"
#include "recording_options.hpp"
#include "mmocap/core/sensor_configuration.hpp"
#include "mmocap/report/recording_summary.hpp"

namespace mmocap::cli {

namespace {

std::string range_text(const ChannelRange& r) {
  if (!r.min.allFinite()) return "no valid samples";
  return fmt::format("x [{:9.3f}, {:9.3f}]  y [{:9.3f}, {:9.3f}]  z [{:9.3f}, {:9.3f}]", r.min.x(), r.max.x(),
                     r.min.y(), r.max.y(), r.min.z(), r.max.z());
}

void print_summary(const RecordingSummary& s) {
  fmt::print("file        {}\n", s.source);
  fmt::print("samples     {}\n", s.samples);
  fmt::print("duration    {:.3f} s (from t = {:.3f} s)\n", s.duration_s, s.start_s);
  fmt::print("rate        {:.2f} Hz (median time step)\n", s.rate_hz);
  if (s.still) {
    fmt::print("still start {:.3f} s ({} samples): usable as the calibration pose\n", s.still->duration_s,
               s.still->end - s.still->begin);
  } else {
    fmt::print("still start none (the recording does not begin with a still stance)\n");
  }
  fmt::print("sensors     {}\n", s.sensors.size());
  for (const SensorSummary& ss : s.sensors) {
    std::string channels;
    for (const auto& c : ss.channels) channels += (channels.empty() ? "" : "+") + c.name;
    fmt::print("  {:<10} {:<12} dropped {}\n", ss.name, channels, ss.dropped);
    for (const auto& c : ss.channels) {
      const char* unit = c.name == "acc" ? "m/s^2" : (c.name == "gyr" ? "rad/s" : "file units");
      fmt::print("    {} {}  ({})\n", c.name, range_text(c), unit);
    }
  }
  if (!s.extra_columns.empty()) {
    std::string cols;
    for (const auto& e : s.extra_columns) cols += (cols.empty() ? "" : ", ") + e;
    fmt::print("other columns {}\n", cols);
  }
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print what a recording holds: sensors, channels, duration, rate, dropped "
                                         "samples, the still period at the start, value ranges");
  auto opts = std::make_shared<RecordingOptions>();
  add_recording_options(cmd, *opts);
  cmd->callback([opts] {
    const Recording rec = opts->load();
    print_summary(summarize(rec));
    const SensorSet set = find_sensor_set(rec);
    fmt::print("configuration {}\n", describe(set));
    fmt::print("can estimate  {}\n", what_can_be_estimated(set));
  });
}

}  // namespace mmocap::cli
