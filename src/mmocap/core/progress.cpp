#include "mmocap/core/progress.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace mmocap {

namespace {
constexpr double kCheckPeriod_s = 0.01;  // aim: read the clock about 100 times a second
constexpr std::size_t kMaxStride = std::size_t{1} << 24;
}  // namespace

Progress::Progress(ProgressCallback callback, double min_interval_s, Clock clock)
    : callback_(std::move(callback)), clock_(std::move(clock)), min_interval_s_(min_interval_s) {
  if (!callback_) return;
  start_ = std::chrono::steady_clock::now();
  start_s_ = now();
  last_check_s_ = start_s_;
  next_check_ = stride_;
}

double Progress::now() {
  ++clock_reads_;
  if (clock_) return clock_();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::begin(std::string_view stage, std::size_t total) {
  stage_ = std::string(stage);
  total_ = total;
  done_ = 0;
  if (!callback_) return;
  // A new stage is news: report it now, whatever the interval (begin() is called a handful of times a job).
  last_report_s_ = -1e300;
  next_check_ = std::min(next_check_, stride_);
  check();
}

void Progress::check() {
  if (!callback_) {
    next_check_ = static_cast<std::size_t>(-1);
    return;
  }
  const double t = now();
  // Adapt the stride so that the clock is read about every kCheckPeriod_s, whatever a unit of work costs.
  const double since = t - last_check_s_;
  if (since < kCheckPeriod_s / 2 && stride_ < kMaxStride) {
    stride_ *= 2;
  } else if (since > kCheckPeriod_s * 2 && stride_ > 1) {
    stride_ /= 2;
  }
  last_check_s_ = t;
  next_check_ = done_ + stride_;
  if (t - last_report_s_ < min_interval_s_) return;
  last_report_s_ = t;
  reported_ = true;
  callback_(ProgressUpdate{stage_, done_, total_, t - start_s_, false});
}

void Progress::finish() {
  if (!callback_ || !reported_) return;
  callback_(ProgressUpdate{stage_, done_, total_, now() - start_s_, true});
}

std::string progress_line(const ProgressUpdate& u) {
  if (u.total > 0) {
    const double pct = 100.0 * static_cast<double>(std::min(u.done, u.total)) / static_cast<double>(u.total);
    return fmt::format("{} {:3.0f}% ({:.1f} s)", u.stage, pct, u.elapsed_s);
  }
  return fmt::format("{} {} ({:.1f} s)", u.stage, u.done, u.elapsed_s);
}

}  // namespace mmocap
