#pragma once
// What every harness shares: the fuzzer's bytes as a file (most readers take a path) and the one exception a
// reader may throw for bad input. Anything else (a crash, a sanitizer report, std::bad_alloc, another exception,
// a hang past -timeout, memory past -rss_limit_mb) is a bug that libFuzzer reports.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "mmocap/core/error.hpp"
#include "mmocap/io/data_quality.hpp"

namespace mmocap::fuzz {

// A file in a private folder under $TMPDIR that holds the current input; `name` is its file name (an Xsens export
// needs one that carries a device ID).
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/mmocap-fuzz-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) std::abort();
    return pattern;
  }();
  const std::string path = dir + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    std::perror("fuzz: cannot write the input file (out of descriptors: did the reader leak one?)");
    std::abort();
  }
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs a reader; an InputError is the expected answer to bad input (its message must name something).
template <class F>
void expect_input_error_at_most(F&& read) {
  try {
    read();
  } catch (const InputError& e) {
    if (std::string_view(e.what()).empty()) std::abort();
  }
}

// What every command does with a recording once read (io/recording_input.cpp): screen it and word its warnings.
inline void screen(Recording rec) {
  (void)quality_warnings(screen_recording(rec));
}

}  // namespace mmocap::fuzz
