#pragma once
// Each subcommand lives in its own cmd_<name>.cpp and adds itself to the application here. A command parses
// its flags into a config struct and calls the library; it prints, the library does not.

#include <CLI/CLI.hpp>

namespace mmocap::cli {

void add_info_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_orient_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_evaluate_command(CLI::App& app);
void add_estimate_command(CLI::App& app);
void add_reproduce_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_export_bvh_command(CLI::App& app);
void add_export_opensim_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_gait_command(CLI::App& app);
void add_batch_command(CLI::App& app);

}  // namespace mmocap::cli
