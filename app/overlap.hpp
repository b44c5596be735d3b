#pragma once
// Reading, estimating and writing overlapped (`mmocap estimate` on a streamed recording, docs/PERFORMANCE.md):
// ReadAhead runs a producer of chunks on its own thread, WriteBehind a consumer. Between the threads a bounded
// queue of `depth` chunks, recycled, so that the memory is depth chunks whatever the recording's length. An
// exception on a worker thread comes out of the next call on the caller's thread (next(), finish()).

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace mmocap::cli {

// Rows per chunk of a streamed recording (~4.5 MB of samples for the seven sensors), and chunks queued between
// the threads.
constexpr std::size_t kChunkRows = 8192;
constexpr std::size_t kQueueChunks = 3;

// A bounded queue of T between two threads; free buffers go back to the producer.
template <typename T>
class ChunkQueue {
 public:
  explicit ChunkQueue(std::size_t depth) : free_(depth) {}

  // Producer: a free buffer, false once closed.
  bool take_free(T& out) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return closed_ || !free_.empty(); });
    if (closed_) return false;
    out = std::move(free_.back());
    free_.pop_back();
    return true;
  }
  void push_full(T&& item) {
    std::lock_guard lock(mutex_);
    full_.push_back(std::move(item));
    changed_.notify_all();
  }
  // Consumer: the next full buffer, its old one `recycled` going back; false at the end (done and drained).
  bool take_full(T& out) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return closed_ || done_ || !full_.empty(); });
    if (full_.empty()) return false;
    std::swap(out, full_.front());
    free_.push_back(std::move(full_.front()));
    full_.pop_front();
    changed_.notify_all();
    return true;
  }
  void set_done(std::exception_ptr error = nullptr) {
    std::lock_guard lock(mutex_);
    done_ = true;
    if (error && !error_) error_ = error;
    changed_.notify_all();
  }
  void close() {  // no more of anything: both sides return false
    std::lock_guard lock(mutex_);
    closed_ = true;
    changed_.notify_all();
  }
  void rethrow() {
    std::lock_guard lock(mutex_);
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<T> free_;
  std::deque<T> full_;
  bool done_ = false;
  bool closed_ = false;
  std::exception_ptr error_;
};

// produce(chunk) fills a chunk, false at the end; next(chunk) hands them over in order.
template <typename T>
class ReadAhead {
 public:
  ReadAhead(std::function<bool(T&)> produce, std::size_t depth)
      : queue_(depth), thread_([this, produce = std::move(produce)] {
          try {
            T item;
            while (queue_.take_free(item)) {
              if (!produce(item)) break;
              queue_.push_full(std::move(item));
            }
            queue_.set_done();
          } catch (...) {
            queue_.set_done(std::current_exception());
          }
        }) {}
  ~ReadAhead() { stop(); }
  ReadAhead(const ReadAhead&) = delete;
  ReadAhead& operator=(const ReadAhead&) = delete;

  bool next(T& chunk) {
    if (queue_.take_full(chunk)) return true;
    queue_.rethrow();
    return false;
  }
  // Stops the producer (after the chunk it is making) and waits for it.
  void stop() {
    queue_.close();
    if (thread_.joinable()) thread_.join();
  }

 private:
  ChunkQueue<T> queue_;
  std::thread thread_;
};

// consume(chunk) takes the chunks in order on the worker thread; put() copies a chunk in (waiting while depth
// chunks are queued), finish() waits for the last.
template <typename T>
class WriteBehind {
 public:
  WriteBehind(std::function<void(const T&)> consume, std::size_t depth)
      : queue_(depth), thread_([this, consume = std::move(consume)] {
          try {
            T item;
            while (queue_.take_full(item)) consume(item);
          } catch (...) {
            queue_.set_error(std::current_exception());
          }
        }) {}
  ~WriteBehind() {
    queue_.close();
    if (thread_.joinable()) thread_.join();
  }
  WriteBehind(const WriteBehind&) = delete;
  WriteBehind& operator=(const WriteBehind&) = delete;

  void put(const T& chunk) {
    queue_.rethrow();
    T item;
    if (!queue_.take_free(item)) return;
    item = chunk;
    queue_.push_full(std::move(item));
  }
  void finish() {
    queue_.set_done();
    if (thread_.joinable()) thread_.join();
    queue_.rethrow();
  }

 private:
  struct Queue : ChunkQueue<T> {
    using ChunkQueue<T>::ChunkQueue;
    void set_error(std::exception_ptr e) {
      this->set_done(e);
      this->close();  // the producer stops waiting for free buffers
    }
  };
  Queue queue_;
  std::thread thread_;
};

}  // namespace mmocap::cli
