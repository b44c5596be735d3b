#include "terminal_progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>

namespace mmocap::cli {

namespace {

// A job shorter than this prints nothing; MMOCAP_PROGRESS_AFTER_S changes it (tests use 0).
double show_after_s() {
  const char* env = std::getenv("MMOCAP_PROGRESS_AFTER_S");
  if (env == nullptr || *env == '\0') return 1.0;
  char* end = nullptr;
  const double v = std::strtod(env, &end);
  return end != env && v >= 0 ? v : 1.0;
}

}  // namespace

Progress make_terminal_progress(bool quiet) {
  const char* ci = std::getenv("CI");
  if (quiet || ::isatty(STDERR_FILENO) == 0 || (ci != nullptr && *ci != '\0')) return Progress{};
  auto width = std::make_shared<std::size_t>(0);  // length of the line on screen, to blank it
  const double after_s = show_after_s();
  return Progress([width, after_s](const ProgressUpdate& u) {
    if (u.finished) {
      if (*width > 0) std::fprintf(stderr, "\r%*s\r", static_cast<int>(*width), "");
      *width = 0;
      return;
    }
    if (u.elapsed_s < after_s) return;
    const std::string line = "mmocap: " + progress_line(u);
    std::fprintf(stderr, "\r%s%*s", line.c_str(), static_cast<int>(*width > line.size() ? *width - line.size() : 0), "");
    std::fflush(stderr);
    *width = std::max(*width, line.size());
  });
}

}  // namespace mmocap::cli
