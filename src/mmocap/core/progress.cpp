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
  stage_start_s_ = now();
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
  callback_(ProgressUpdate{stage_, done_, total_, t - start_s_, false, t - stage_start_s_});
}

void Progress::finish() {
  if (!callback_ || !reported_) return;
  const double t = now();
  callback_(ProgressUpdate{stage_, done_, total_, t - start_s_, true, t - stage_start_s_});
}

namespace {

std::string rate_text(double per_s) {
  if (per_s >= 1e6) return fmt::format("{:.1f} M/s", per_s / 1e6);
  if (per_s >= 1e3) return fmt::format("{:.1f} k/s", per_s / 1e3);
  return fmt::format("{:.1f}/s", per_s);
}

std::string duration_text(double s) {
  if (s < 60) return fmt::format("{:.1f} s", s);
  const auto whole = static_cast<long>(s + 0.5);
  return fmt::format("{} min {:02d} s", whole / 60, whole % 60);
}

}  // namespace

std::string progress_line(const ProgressUpdate& u) {
  if (u.total > 0) {
    constexpr std::size_t kBar = 20;
    const std::size_t done = std::min(u.done, u.total);
    const double share = static_cast<double>(done) / static_cast<double>(u.total);
    const auto filled = static_cast<std::size_t>(share * kBar);
    std::string line = fmt::format("{} [{}{}] {:3.0f}%", u.stage, std::string(filled, '#'), std::string(kBar - filled, ' '),
                                   100.0 * share);
    if (u.stage_elapsed_s >= 0.2 && done > 0) {
      const double rate = static_cast<double>(done) / u.stage_elapsed_s;
      line += fmt::format(" {}, {} left", rate_text(rate), duration_text(static_cast<double>(u.total - done) / rate));
    }
    return line;
  }
  return fmt::format("{} {} ({:.1f} s)", u.stage, u.done, u.elapsed_s);
}

}  // namespace mmocap
