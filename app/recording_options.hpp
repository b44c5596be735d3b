#pragma once
// The recording arguments that every command taking a recording shares: REC... [--format csv|xsens-mt]
// [--sensors SENSORS.json]. Parsed into a RecordingInput; the library reads it.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>

#include "mmocap/core/error.hpp"
#include "mmocap/io/recording_input.hpp"

namespace mmocap::cli {

struct RecordingOptions {
  std::vector<std::string> paths;
  std::string format = "auto";
  std::string sensors_json;
  std::vector<std::string> plausible;  // --plausible CHANNEL=MAX

  RecordingInput input() const {
    RecordingInput in;
    in.paths = paths;
    const auto f = format == "auto" ? guess_recording_format(paths, sensors_json) : find_recording_format(format);
    if (!f) throw InputError("--format " + format + ": expected auto, csv, xsens-mt, csv-map, xio, gaitmap or hdf5");
    in.format = *f;
    in.sensors_json = sensors_json;
    for (const std::string& p : plausible) set_plausible_range(in.ranges, p, "--plausible");
    return in;
  }
  // The recording, its warnings (degraded data) printed to stderr.
  Recording load() const {
    Recording rec = read_recording_input(input());
    for (const std::string& w : rec.warnings) std::fprintf(stderr, "mmocap: warning: %s\n", w.c_str());
    return rec;
  }
};

inline void add_plausible_option(CLI::App* cmd, std::vector<std::string>& plausible) {
  cmd->add_option("--plausible", plausible,
                  "CHANNEL=MAX, repeatable: the largest plausible |value| of an axis, beyond which a sample is dropped "
                  "and counted (acc=160 m/s^2, gyr=35 rad/s, mag=1e6 by default; docs/RELIABILITY.md)");
}

inline void add_recording_options(CLI::App* cmd, RecordingOptions& o) {
  cmd->add_option("REC", o.paths,
                  "Recording: a CSV file (docs/FORMATS.md), or a folder of Xsens MT Manager exports or the export "
                  "files (--format xsens-mt --sensors SENSORS.json)")
      ->required();
  cmd->add_option("--format", o.format,
                  "Recording format: auto (a folder or .txt files are xsens-mt; x-io Gait-Tracking and gaitmap CSVs "
                  "by their header; csv-map with a column map; anything else csv), csv, xsens-mt, csv-map (any CSV "
                  "with --sensors MAP.json, docs/FORMATS-REAL.md), xio, gaitmap or hdf5 (the project's binary "
                  "recording, docs/FORMATS.md; auto for *.h5 and *.hdf5)")
      ->check(CLI::IsMember({"auto", "csv", "xsens-mt", "csv-map", "xio", "gaitmap", "hdf5"}))
      ->capture_default_str();
  cmd->add_option("--sensors", o.sensors_json,
                  "SENSORS.json mapping sensor IDs or file names to segments (xsens-mt), or a column map (csv-map); "
                  "docs/FORMATS-REAL.md");
  add_plausible_option(cmd, o.plausible);
}

}  // namespace mmocap::cli
