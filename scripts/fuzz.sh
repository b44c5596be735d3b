#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/, clang with ASan + UBSan; core and the readers' io sources only), makes the
# seed corpora (fuzz/seeds, cuts of the test fixtures and of the shared data) and runs every harness for a bounded
# time, as many at once as there are cores. A crash, a sanitizer report, an exception other than InputError, a hang
# (-timeout) or memory past -rss_limit_mb fails the script; the input is kept in BUILD_DIR/crashes/ (it becomes a
# regression test in tests/io, docs/RELIABILITY.md).
#   scripts/fuzz.sh [BUILD_DIR]     FUZZ_SECONDS (default 20) per harness; FUZZ_ONLY=bvh runs one harness
# The corpus each run grows is kept in BUILD_DIR/corpus/<harness>, so a longer run later starts from it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-fuzz}"
seconds="${FUZZ_SECONDS:-20}"
shared="$root/../shared/data"
fixtures="$root/tests/fixtures"
harnesses=(recording_csv trajectory_csv body_json sensors_json xsens_mt vicon_csv bvh broad_hdf5_layout
           column_map_json mapped_csv foot_csv recording_hdf5_layout)
# broad_hdf5 mutates a BROAD trial's bytes: it runs only when asked (FUZZ_ONLY=broad_hdf5), because within a minute
# it finds memory errors inside Debian's HDF5 1.10.8 itself, not in mmocap (docs/RELIABILITY.md, "Fuzzing").
extra=(broad_hdf5)
start=$SECONDS

if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz: clang++ not found: the fuzzers need Debian's clang and libfuzzer-14-dev (scripts/install-deps.sh)" >&2
  exit 1
fi
selected=("${harnesses[@]}")
if [ -n "${FUZZ_ONLY:-}" ]; then
  selected=()
  for h in "${harnesses[@]}" "${extra[@]}"; do [ "$FUZZ_ONLY" != "$h" ] || selected=("$h"); done
  if [ ${#selected[@]} -eq 0 ]; then
    echo "fuzz: FUZZ_ONLY=$FUZZ_ONLY is none of: ${harnesses[*]} ${extra[*]}" >&2
    exit 1
  fi
fi
# Only what the selected harnesses need is built (the BROAD seed maker only for broad_hdf5).
targets=()
for h in "${selected[@]}"; do targets+=("mmocap_fuzz_$h"); done
if [ "${selected[*]}" = broad_hdf5 ]; then targets+=(mmocap_fuzz_make_broad_seed); fi
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root/fuzz" -B "$build" "${generator[@]}" >/dev/null
fi
cmake --build "$build" --parallel "$(nproc)" --target "${targets[@]}"
built=$SECONDS

# Seeds: small, valid inputs of each kind (cuts of the shared data where there are some, else the fixtures).
seeds="$build/seeds"
rm -rf "$seeds"
for h in "${harnesses[@]}" "${extra[@]}"; do mkdir -p "$seeds/$h"; done
cp "$fixtures"/rec_*.csv "$seeds/recording_csv/"
cp "$fixtures"/truth_*.csv "$seeds/trajectory_csv/"
cp "$fixtures"/body_*.json "$root/examples/neura-s02/BODY.json" "$seeds/body_json/"
cp "$root/examples/neura-s02/SENSORS.json" "$seeds/sensors_json/"
cp "$root"/fuzz/seeds/column_map_json/*.json "$seeds/column_map_json/"
cp "$root"/fuzz/seeds/mapped_csv/*.csv "$seeds/mapped_csv/"
for f in "$fixtures"/feet/*.csv; do head -n 40 "$f" >"$seeds/foot_csv/$(basename "$f")"; done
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
  if [ -x "$build/mmocap_fuzz_make_broad_seed" ]; then
    "$build/mmocap_fuzz_make_broad_seed" "$(ls "$shared"/broad/*.hdf5 | head -n 1)" 20 "$seeds/broad_hdf5/cut.hdf5"
  fi
fi

# A malloc that cannot be served returns null as it does outside ASan: HDF5 then refuses a corrupt file whose
# metadata declares a terabyte. C++ `new` (all of mmocap's own allocations) that cannot be served is still reported
# as out-of-memory, and any allocation over -rss_limit_mb is a failure (libFuzzer's -malloc_limit_mb).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/fuzz/lsan.supp}"  # a leak inside HDF5 (fuzz/lsan.supp)
mkdir -p "$build/crashes"

# One harness: its log in BUILD_DIR/<harness>.log, its exit status in BUILD_DIR/<harness>.status.
run() {
  local harness="$1" max_len=16384
  if [ "$harness" = broad_hdf5 ]; then max_len=65536; fi
  mkdir -p "$build/corpus/$harness" "$build/tmp/$harness"
  local status=0
  TMPDIR="$build/tmp/$harness" "$build/mmocap_fuzz_$harness" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len="$max_len" -artifact_prefix="$build/crashes/$harness-" -print_final_stats=1 \
    "$build/corpus/$harness" "$seeds/$harness" >"$build/$harness.log" 2>&1 || status=$?
  echo "$status" >"$build/$harness.status"
  rm -rf "$build/tmp/$harness"
}

running=0
for h in "${selected[@]}"; do
  rm -f "$build/$h.status"
  run "$h" &
  running=$((running + 1))
  if [ $running -ge "$(nproc)" ]; then wait -n || true; running=$((running - 1)); fi
done
wait

status=0
for h in "${selected[@]}"; do
  log="$build/$h.log"
  if [ "$(cat "$build/$h.status" 2>/dev/null)" = 0 ]; then
    runs="$(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')"
    echo "fuzz $h: $runs inputs in ${seconds} s, no failure"
  else
    echo "fuzz $h: FAILED (input in $build/crashes/, log $log):"
    grep -A30 -m1 'ERROR:\|==ERROR\|runtime error\|deadly signal\|timeout\|out-of-memory\|uncaught' "$log" | head -n 40
    status=1
  fi
done
echo "fuzz: build $((built - start)) s, seeds and runs $((SECONDS - built)) s ($(nproc) at once)"
exit $status
