#!/usr/bin/env bash
# The speed figures of docs/PERFORMANCE.md, a build against a baseline build in the same run:
#   scripts/speed.sh BUILD_DIR [BASELINE_BUILD_DIR] [--hour]
# Runs each Google Benchmark program of both builds interleaved (medians of 5 repetitions, CPU time), then, with
# --hour, the whole process on simulated recordings of 1, 10 and 60 minutes and a feet-only cut of the 10-minute
# one (CPU time, wall time, peak memory), and the 10 minutes as an HDF5 recording (BUILD_DIR only). The baseline is usually a build of main or of the commit before a change.
set -euo pipefail
build="${1:?usage: scripts/speed.sh BUILD_DIR [BASELINE_BUILD_DIR] [--hour]}"
baseline="${2:-}"
hour=no
for a in "$@"; do [ "$a" = "--hour" ] && hour=yes; done
[ "$baseline" = "--hour" ] && baseline=""
builds=("$build")
[ -n "$baseline" ] && builds=("$baseline" "$build")

echo "== Google Benchmark (median CPU time of 5 repetitions; $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg))"
for bench in orientation pipeline readers; do
  for round in 1 2; do
    for b in "${builds[@]}"; do
      [ -x "$b/bench/mmocap_bench_$bench" ] || continue
      "$b/bench/mmocap_bench_$bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true 2>/dev/null |
        awk -v b="$b" -v r="$round" '/_median/ { printf "%-40s %-45s %10s %s\n", b " (run " r ")", $1, $4, $5 }'
    done
  done
done

[ "$hour" = yes ] || exit 0
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo "== whole process: mmocap estimate on simulated walks (mems noise), CSV in, trajectory CSV out"
for d in 60 600 3600; do
  "$build/mmocap" simulate walk-line --duration "$d" --noise mems -o "$work/w$d" --quiet
done
"$build/mmocap" simulate walk-line --duration 600 --noise mems --recording-format hdf5 -o "$work/h600" --quiet
# The feet alone: the 10-minute recording's time and foot_* columns.
awk -F, 'BEGIN { OFS = "," } /^#/ { print; next }
         !h { for (i = 1; i <= NF; i++) if ($i == "time" || $i ~ /^foot_/) keep[++n] = i; h = 1 }
         { line = $keep[1]; for (k = 2; k <= n; k++) line = line OFS $keep[k]; print line }' \
  "$work/w600.csv" > "$work/feet600.csv"
for b in "${builds[@]}"; do
  for d in 60 600 3600; do
    /usr/bin/time -f "$b ${d} s, 7 sensors: cpu %U+%S s, wall %e s, peak %M KiB" \
      "$b/mmocap" estimate "$work/w$d.csv" --body "$work/w$d.body.json" -o "$work/out.traj.csv" --force
  done
  /usr/bin/time -f "$b 600 s, feet only: cpu %U+%S s, wall %e s, peak %M KiB" \
    "$b/mmocap" estimate "$work/feet600.csv" -o "$work/out.traj.csv" --force
done
/usr/bin/time -f "$build 600 s, 7 sensors, HDF5: cpu %U+%S s, wall %e s, peak %M KiB" \
  "$build/mmocap" estimate "$work/h600.h5" --body "$work/h600.body.json" -o "$work/out.traj.csv" --force
