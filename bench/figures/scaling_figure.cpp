// mmocap_scaling_figure: how the whole process's cost grows with the recording's length and the number of
// sensors (docs/PERFORMANCE.md, issue 17), drawn from the measurements `scripts/scaling.sh BUILD` writes:
//   mmocap_scaling_figure MEASURED.csv -o FIGURE.svg [--force]
// MEASURED.csv has the columns config, sensors, duration_s, cpu_s, wall_s, peak_mib (one row per run). The
// figure: CPU time and peak memory against the recording's length, one line per configuration. Not a
// benchmark (no timing here): it only draws.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <string>
#include <vector>

#include "mmocap/core/error.hpp"
#include "mmocap/io/csv_reader.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/report/svg.hpp"

namespace {

struct Configuration {
  std::string name;
  double sensors = 0;
  std::vector<double> minutes, cpu_s, peak_mib;
};

std::vector<Configuration> read_measurements(const std::string& path) {
  mmocap::CsvReader csv(path);
  const std::size_t c_config = csv.require_column("config"), c_sensors = csv.require_column("sensors"),
                    c_duration = csv.require_column("duration_s"), c_cpu = csv.require_column("cpu_s"),
                    c_peak = csv.require_column("peak_mib");
  std::vector<Configuration> out;
  while (csv.next_row()) {
    const std::string name(csv.field(c_config));
    auto it = std::find_if(out.begin(), out.end(), [&](const Configuration& c) { return c.name == name; });
    if (it == out.end()) it = out.insert(out.end(), {name, csv.required_number(c_sensors), {}, {}, {}});
    it->minutes.push_back(csv.required_number(c_duration) / 60.0);
    it->cpu_s.push_back(csv.required_number(c_cpu));
    it->peak_mib.push_back(csv.required_number(c_peak));
  }
  if (out.empty()) mmocap::fail_input(path, 0, "no measurements after the header");
  return out;
}

std::string draw(const std::vector<Configuration>& configs) {
  namespace svg = mmocap::svg;
  svg::Figure fig;
  fig.title = "mmocap estimate: cost against the recording's length";
  fig.id = "scaling";
  svg::Chart cpu, peak;
  cpu.title = "CPU time (user + system)";
  cpu.y.label = "CPU time (s)";
  cpu.y.min = 0.0;
  peak.title = "peak memory (resident)";
  peak.y.label = "peak memory (MiB)";
  peak.y.min = 0.0;
  for (svg::Chart* c : {&cpu, &peak}) {
    c->x.label = "recording (min)";
    c->x.min = 0.0;
    c->height_pt = 160;
  }
  const svg::MarkerShape kShapes[] = {svg::MarkerShape::circle, svg::MarkerShape::square,
                                      svg::MarkerShape::triangle, svg::MarkerShape::cross};
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const Configuration& c = configs[i];
    svg::Series s;
    s.label = fmt::format("{} ({:.0f} sensors)", c.name, c.sensors);
    s.style = svg::palette_style(i);
    s.marker = kShapes[i % 4];
    s.x = c.minutes;
    s.y = c.cpu_s;
    cpu.series.push_back(s);
    s.y = c.peak_mib;
    peak.series.push_back(s);
  }
  peak.legend = false;  // the same lines as above
  fig.charts = {cpu, peak};
  return svg::render(fig);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Draws scripts/scaling.sh's measurements (docs/PERFORMANCE.md)"};
  std::string in, out;
  bool force = false;
  app.add_option("MEASURED", in, "CSV: config, sensors, duration_s, cpu_s, wall_s, peak_mib")->required();
  app.add_option("-o,--output", out, "SVG figure to write")->required();
  app.add_flag("--force", force, "Overwrite the figure");
  CLI11_PARSE(app, argc, argv);
  try {
    mmocap::OutputFile file(out, force);
    file.write(draw(read_measurements(in)));
    file.commit();
  } catch (const std::exception& e) {
    fmt::print(stderr, "mmocap_scaling_figure: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
