#pragma once
// The feet's streamed estimate reads its recording more than once (pipeline/feet_stream.hpp): FeetReads opens
// each read, its chunks made on a thread of their own (overlap.hpp), the read before ended first.

#include <fmt/format.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "mmocap/core/error.hpp"
#include "mmocap/io/recording_input.hpp"
#include "mmocap/pipeline/feet_stream.hpp"
#include "overlap.hpp"

namespace mmocap::cli {

class FeetReads {
 public:
  FeetReads(const RecordingInput& input, std::size_t chunk_rows, std::size_t queue_chunks)
      : input_(input), chunk_rows_(chunk_rows), queue_chunks_(queue_chunks) {}

  // A new read from the recording's first row, for the stream's OpenRecording.
  pipeline::OpenRecording open() {
    return [this] {
      last_.reset();  // the read before ends first
      last_ = std::make_shared<Read>(input_, chunk_rows_, queue_chunks_);
      return pipeline::ReadChunk([r = last_](Recording& chunk) { return r->ahead.next(chunk); });
    };
  }
  // Runs `stream` (a feet stream reading through open()), then `finish` (the writer's queue), and prints the
  // recording's warnings as its whole read does (before the estimate's error where there is one). False where the
  // stream needs the whole recording after all (NeedsWholeRecording, noted on stderr), after `finish`: the caller
  // discards what was written.
  bool run(const std::function<void()>& stream, const std::function<void()>& finish) {
    try {
      stream();
      finish();
    } catch (const pipeline::NeedsWholeRecording& e) {
      finish();
      fmt::print(stderr, "mmocap: note: {}: the recording is estimated whole\n", e.what());
      return false;
    } catch (const InputError&) {
      if (last_ && last_->stream.finished()) print_warnings();
      throw;
    }
    print_warnings();
    return true;
  }

 private:
  void print_warnings() const {
    for (const std::string& w : last_->stream.warnings()) fmt::print(stderr, "mmocap: warning: {}\n", w);
  }

  struct Read {
    Read(const RecordingInput& input, std::size_t chunk_rows, std::size_t queue_chunks)
        : stream(input), ahead([this, chunk_rows](Recording& chunk) { return stream.next(chunk, chunk_rows); },
                               queue_chunks) {}
    RecordingInputStream stream;
    ReadAhead<Recording> ahead;
  };
  const RecordingInput& input_;
  std::size_t chunk_rows_, queue_chunks_;
  std::shared_ptr<Read> last_;
};

}  // namespace mmocap::cli
