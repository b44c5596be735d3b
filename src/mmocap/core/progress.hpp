#pragma once
// Progress of a long job, reported through a callback that the caller supplies: the library never prints
// (docs/STYLE.md, item 12); the command line hands in a terminal printer, tests a recorder, everyone else
// nothing. A stage calls advance() per unit of work (a sample, a frame) at no measurable cost: the clock is read
// only every `stride` calls, the stride adapting so that it is read about 100 times a second, and the callback
// runs at most once per `min_interval_s` (10 times a second by default). No system call per sample.

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace mmocap {

struct ProgressUpdate {
  std::string_view stage;  // what is being done ("reading", "estimating", "writing BVH")
  std::size_t done = 0;    // units done in this stage
  std::size_t total = 0;   // units in this stage (0: unknown)
  double elapsed_s = 0;    // since the Progress was made (the whole job, not the stage)
  bool finished = false;   // the last update of the job (finish()): a printer clears its line
  double stage_elapsed_s = 0;  // since this stage began: with done, the rate and the time left
};

using ProgressCallback = std::function<void(const ProgressUpdate&)>;

class Progress {
 public:
  using Clock = std::function<double()>;  // seconds, monotonic (tests pass their own)

  Progress() = default;  // silent: every call is a no-op but for counting
  explicit Progress(ProgressCallback callback, double min_interval_s = 0.1, Clock clock = {});

  // Starts a stage of `total` units (0 if not known) and reports it at once.
  void begin(std::string_view stage, std::size_t total);
  // Another n units done.
  void advance(std::size_t n = 1) {
    done_ += n;
    if (done_ >= next_check_) check();
  }
  // done units so far in this stage (for stages that know where they are).
  void set(std::size_t done) {
    done_ = done;
    if (done_ >= next_check_) check();
  }
  // The job is over: one last update with finished = true, if anything was reported before.
  void finish();

  bool active() const { return static_cast<bool>(callback_); }
  std::size_t done() const { return done_; }
  std::size_t clock_reads() const { return clock_reads_; }  // for tests of the cost

 private:
  void check();
  double now();

  ProgressCallback callback_;
  Clock clock_;
  double min_interval_s_ = 0.1;
  std::chrono::steady_clock::time_point start_{};
  double start_s_ = 0;
  double stage_start_s_ = 0;
  double last_report_s_ = -1e300;
  double last_check_s_ = 0;
  std::string stage_;
  std::size_t done_ = 0;
  std::size_t total_ = 0;
  std::size_t next_check_ = static_cast<std::size_t>(-1);  // silent: never checks
  std::size_t stride_ = 1;  // grows while units are cheap
  std::size_t clock_reads_ = 0;
  bool reported_ = false;
};

// One line without a newline. With a total, a bar, the share done, the rate (units a second, in this stage)
// and the time left at that rate, once the stage has run for 0.2 s:
//   "estimating [########            ]  42% 12.0 k/s, 1.4 s left"
// with no total, the count and the time so far: "reading 120000 (3.1 s)".
std::string progress_line(const ProgressUpdate& update);

}  // namespace mmocap
