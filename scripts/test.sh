#!/usr/bin/env bash
# The README's second command: installs what is needed, builds with warnings as errors, runs every test, then
# builds and runs the whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer, then fuzzes every reader. CI runs this.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh

# The tests that read the shared real data (SharedData in their names) fail, not skip, where these are missing.
export MMOCAP_SHARED_DATA="${MMOCAP_SHARED_DATA:-$(cd "$root/.." && pwd)/shared/data}"

echo "== build (warnings are errors) and test"
bash scripts/build.sh build-test -DMMOCAP_WERROR=ON
ctest --test-dir build-test --output-on-failure --parallel "$(nproc)"

echo "== install, and build a project that uses the installed package (examples/consumer)"
bash scripts/consumer.sh build-test

echo "== build with ASan + UBSan and test"
# -O1, as the sanitizers' authors advise: it compiles in less than half the time of -O3
# (streaming_estimator.cpp 29 s against 73 s), and the sanitizers see the same code paths.
bash scripts/build.sh build-sanitize -DMMOCAP_WERROR=ON -DMMOCAP_SANITIZE=ON -DMMOCAP_BUILD_BENCHMARKS=OFF \
  "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure --parallel "$(nproc)"

echo "== fuzz every reader (libFuzzer + ASan + UBSan; budget: build and runs within 6 minutes on 2 cores)"
# Fails, never skips, when clang or libFuzzer is missing. Longer runs: scripts/fuzz.sh (docs/RELIABILITY.md).
FUZZ_SECONDS=20 bash scripts/fuzz.sh build-fuzz
