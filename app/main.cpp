// mmocap: gait pattern-aware displacement estimation for inertial lower-body motion capture.
// Exit codes: 0 done, 1 bad input or a failed job, 2 usage error.

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>

#include "commands.hpp"
#include "mmocap/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mmocap: where the person went, from seven lower-body IMUs (Yao et al.'s gait pattern-aware method)"};
  app.set_version_flag("--version", std::string("mmocap ") + MMOCAP_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  mmocap::cli::add_info_command(app);
  mmocap::cli::add_simulate_command(app);
  mmocap::cli::add_orient_command(app);
  mmocap::cli::add_calibrate_command(app);
  mmocap::cli::add_estimate_command(app);
  mmocap::cli::add_evaluate_command(app);
  mmocap::cli::add_reproduce_command(app);
  mmocap::cli::add_plot_command(app);
  mmocap::cli::add_export_bvh_command(app);
  mmocap::cli::add_export_opensim_command(app);
  mmocap::cli::add_report_command(app);
  mmocap::cli::add_gait_command(app);
  mmocap::cli::add_batch_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const mmocap::InputError& e) {
    std::fprintf(stderr, "mmocap: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mmocap: error: %s\n", e.what());
    return 1;
  }
  // What a command printed is its result: output lost on the way (a full disk, /dev/full, a closed pipe) is a
  // failed job, not a success.
  if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
    std::fprintf(stderr, "mmocap: error: cannot write the results to standard output: %s\n", std::strerror(errno));
    return 1;
  }
  return 0;
}
