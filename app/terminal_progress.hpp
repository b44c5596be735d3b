#pragma once
// The command line's progress printer: one self-overwriting line on stderr, only where stderr is a terminal
// (never in a pipe, a file or a CI log) and only once a job has run for more than a second, updated at most
// ten times a second (the library's Progress throttles), cleared when the job is done. The environment variable
// MMOCAP_PROGRESS_AFTER_S sets that second (tests set 0 to see the line on a short job).

#include "mmocap/core/progress.hpp"

namespace mmocap::cli {

// A Progress that prints to the terminal, or a silent one where stderr is not a terminal, CI is set or `quiet`
// (a command's --quiet) is asked for.
Progress make_terminal_progress(bool quiet = false);

}  // namespace mmocap::cli
