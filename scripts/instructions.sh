#!/usr/bin/env bash
# Instructions per filter update and per streamed frame, counted by valgrind's callgrind (deterministic, so
# independent of the machine's load; this virtual machine has no hardware counters for `perf stat -e instructions`):
#   scripts/instructions.sh BUILD_DIR
# Runs each orientation benchmark of BUILD_DIR/bench/mmocap_bench_orientation alone under callgrind and prints the
# inclusive instruction count of the filter's update() divided by its number of calls; then the pipeline's
# simulated walk (mmocap_bench_pipeline's BM_StreamingEstimatorSimulatedWalk): StreamingEstimator::update per
# frame, and inside it the seven CKFs, Pipeline::update and the rest of the frame (docs/PERFORMANCE.md).
set -euo pipefail
build="${1:?usage: scripts/instructions.sh BUILD_DIR}"
command -v valgrind >/dev/null || { echo "valgrind is not installed (apt-get install valgrind)" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# per_call OUT FUNCTION LABEL: the function's inclusive instructions over its calls in callgrind's OUT.
per_call() {
  callgrind_annotate --tree=caller --inclusive=yes "$1" 2>/dev/null | awk -v fn="$2" -v b="$3" '
    # A caller line "  N (p%)  < file:caller (Cx) []" precedes the function line "N (p%)  *  file:function".
    /^ *[0-9,]+ .*< / { c = $0; sub(/.*\(/, "", c); sub(/x\).*/, "", c); gsub(",", "", c); calls += c; next }
    /\*  / && index($0, fn) { ir = $1; gsub(",", "", ir); if (!done) printf "%-34s %8.0f instructions per call (%d calls)\n", b, ir / calls, calls; done = 1 }
    /^$/ { calls = 0 }'
}

for bench in BM_CkfUpdate BM_CkfUpdateNoMag BM_MadgwickUpdate; do
  case "$bench" in BM_Madgwick*) fn='mmocap::MadgwickFilter::update(' ;; *) fn='mmocap::CkfFilter::update(' ;; esac
  valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" "$build/bench/mmocap_bench_orientation" \
    --benchmark_filter="^$bench\$" --benchmark_min_time=0.5 >/dev/null 2>&1
  per_call "$work/cg.out" "$fn" "$bench"
done

valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" "$build/bench/mmocap_bench_pipeline" \
  --benchmark_filter='^BM_StreamingEstimatorSimulatedWalk$' --benchmark_min_time=0.3 >/dev/null 2>&1
per_call "$work/cg.out" 'mmocap::pipeline::StreamingEstimator::update(' 'StreamingEstimator::update (frame)'
per_call "$work/cg.out" 'mmocap::CkfFilter::update(' '  of it: CkfFilter::update (x7)'
per_call "$work/cg.out" 'mmocap::pipeline::Pipeline::update(' '  of it: Pipeline::update'
