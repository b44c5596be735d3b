#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/, clang with ASan + UBSan; core and io sources only), cuts the seed corpora
# from the shared data and the test fixtures, and runs every harness for a bounded time. A crash, a sanitizer
# report, a hang (-timeout) or an allocation past -rss_limit_mb fails the script; the input is kept in
# BUILD_DIR/crashes/ (turn it into a regression test, docs/RELIABILITY.md).
#   scripts/fuzz.sh [BUILD_DIR]          FUZZ_SECONDS (default 20) per harness; FUZZ_ONLY=bvh runs one harness
# The corpus each run grows is kept in BUILD_DIR/corpus/<harness>, so a longer run later starts from it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-fuzz}"
seconds="${FUZZ_SECONDS:-20}"
shared="$root/../shared/data"
fixtures="$root/tests/fixtures"

generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root/fuzz" -B "$build" "${generator[@]}" >/dev/null
fi
cmake --build "$build" --parallel "$(nproc)"

# Seeds: small, valid inputs of each kind (cuts of the shared data where there are some, else the fixtures).
seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds"/{recording_csv,trajectory_csv,body_json,sensors_json,xsens_mt,vicon_csv,bvh,broad_hdf5}
cp "$fixtures"/rec_*.csv "$seeds/recording_csv/"
cp "$fixtures"/truth_*.csv "$seeds/trajectory_csv/"
cp "$fixtures"/body_*.json "$root/examples/neura-s02/BODY.json" "$seeds/body_json/"
cp "$root/examples/neura-s02/SENSORS.json" "$seeds/sensors_json/"
if [ -d "$shared" ]; then
  i=0
  for f in "$shared"/neura-s02/rawimu-mt/*.txt; do
    head -n 40 "$f" >"$seeds/xsens_mt/$i.txt"; i=$((i + 1)); [ $i -lt 2 ] || break
  done
  head -n 30 "$shared"/neura-s02/vicon/*.csv >"$seeds/vicon_csv/neura.csv"
  for f in "$shared"/bvh/*.bvh; do
    # The hierarchy and the first four frames, with the frame count made to match.
    awk 'm && n >= 4 {exit} /^Frames:/ {print "Frames: 4"; next} /^Frame Time:/ {print; m = 1; next}
         {print} m {n++}' "$f" >"$seeds/bvh/$(basename "$f")"
  done
  "$build/mmocap_fuzz_make_broad_seed" "$(ls "$shared"/broad/*.hdf5 | head -n 1)" 20 "$seeds/broad_hdf5/cut.hdf5"
fi

mkdir -p "$build/crashes" "$build/tmp"
export TMPDIR="$build/tmp"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
for harness in recording_csv trajectory_csv body_json sensors_json xsens_mt vicon_csv bvh broad_hdf5; do
  if [ -n "${FUZZ_ONLY:-}" ] && [ "$FUZZ_ONLY" != "$harness" ]; then continue; fi
  max_len=16384
  if [ "$harness" = broad_hdf5 ]; then max_len=65536; fi
  mkdir -p "$build/corpus/$harness"
  log="$build/$harness.log"
  if "$build/mmocap_fuzz_$harness" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" \
      -artifact_prefix="$build/crashes/$harness-" -print_final_stats=1 \
      "$build/corpus/$harness" "$seeds/$harness" >"$log" 2>&1; then
    echo "fuzz $harness: $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$') runs in ${seconds} s, no failure"
  else
    echo "fuzz $harness: FAILED (input in $build/crashes/, log $log):"
    grep -A30 -m1 'ERROR:\|==ERROR\|runtime error\|deadly signal\|timeout\|out-of-memory' "$log" | head -n 40
    status=1
  fi
  rm -rf "$build/tmp"/mmocap-fuzz-*
done
exit $status
