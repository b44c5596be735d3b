#pragma once
// An output file that appears complete or not at all: text goes to a temporary file beside the target
// (create_temporary_beside), which replaces the target only on commit(). An existing target is an error unless overwriting was asked for, so
// that no data is lost without being asked. Text is buffered and written in large blocks.

#include <fmt/format.h>

#include <cstdio>
#include <string>
#include <string_view>

namespace mmocap {

class OutputFile {
 public:
  // Throws InputError when the target exists (and !overwrite) or the temporary file cannot be created.
  OutputFile(std::string path, bool overwrite);
  ~OutputFile();  // without commit(), removes the temporary file
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  fmt::memory_buffer& buffer() { return buffer_; }  // append with fmt::format_to(std::back_inserter(buffer()), ...)
  void write(std::string_view text) { buffer_.append(text.data(), text.data() + text.size()); }
  void flush_if_full() {
    if (buffer_.size() >= kFlushSize) flush();
  }
  void commit();  // flushes, closes and renames onto the target; throws InputError on any I/O failure
  const std::string& path() const { return path_; }

 private:
  static constexpr std::size_t kFlushSize = 1 << 20;
  void flush();

  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  fmt::memory_buffer buffer_;
  bool committed_ = false;
};

// Throws InputError when `path` exists and overwriting was not asked for, and whenever it exists as anything but a
// regular file (a device such as /dev/null, a folder, a symbolic link, a pipe: never replaced, even with --force).
// Used by commands that write several files, to refuse before any of them is written.
void check_can_write(const std::string& path, bool overwrite);

// Creates an empty file with a short unique hidden name (".mmocap-PID-RANDOM") in the folder of `path` and returns
// its name: the temporary that becomes `path` by a rename, so a legal target name never fails for its temporary's
// length. Throws InputError naming `path` when it cannot be created.
std::string create_temporary_beside(const std::string& path);

}  // namespace mmocap
