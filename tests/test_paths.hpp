#pragma once
// Paths handed to the tests by CMake, so that no test guesses where its data are.
//
// The unit suite runs on what the project ships (tests/fixtures, examples/, and what the simulator makes). The
// shared real data (../shared/data beside the source tree: neura-s02, BROAD, the BVH clips, the foot data sets)
// are read only by tests with SharedData in their names, each of which starts with MMOCAP_NEEDS_SHARED_DATA():
//  - with the environment variable MMOCAP_SHARED_DATA set (scripts/test.sh, so CI, sets it), the data are read
//    from there and must be there: a missing folder or file FAILS the test;
//  - without it, from the default folder, and where that is missing the test is skipped, saying so.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace mmocap::test {

inline std::string fixture(const std::string& name) { return std::string(MMOCAP_TEST_FIXTURES) + "/" + name; }
inline std::string cli() { return MMOCAP_CLI; }
// The project's examples/ folder (examples/neura-s02's SENSORS.json and BODY.json).
inline std::string examples(const std::string& rel) {
  return std::string(MMOCAP_TEST_FIXTURES) + "/../../examples/" + rel;
}

// MMOCAP_SHARED_DATA where it is set (and not empty), else the default beside the source tree.
inline bool shared_data_required() {
  const char* env = std::getenv("MMOCAP_SHARED_DATA");
  return env != nullptr && *env != '\0';
}
inline std::string shared_data_root() {
  return shared_data_required() ? std::string(std::getenv("MMOCAP_SHARED_DATA")) : MMOCAP_DEFAULT_SHARED_DATA;
}
inline std::string shared_data(const std::string& rel) { return shared_data_root() + "/" + rel; }

}  // namespace mmocap::test

// The first statement of a SharedData test: fails it where MMOCAP_SHARED_DATA names a folder that is not there,
// skips it where the default folder is not there.
#define MMOCAP_NEEDS_SHARED_DATA()                                                                            \
  do {                                                                                                        \
    const std::string mmocap_root_ = ::mmocap::test::shared_data_root();                                      \
    if (!std::filesystem::is_directory(mmocap_root_)) {                                                      \
      if (::mmocap::test::shared_data_required()) {                                                          \
        FAIL() << "MMOCAP_SHARED_DATA=" << mmocap_root_ << ": no such folder (the shared data are missing)"; \
      }                                                                                                      \
      GTEST_SKIP() << "no shared data at " << mmocap_root_ << " (set MMOCAP_SHARED_DATA to require them)";   \
    }                                                                                                         \
  } while (false)
