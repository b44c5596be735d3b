#!/usr/bin/env bash
# What the progress line costs: whole-process CPU time (user + sys) of `mmocap estimate` on a 20-minute simulated
# walk (120 001 samples), the line drawn on a pseudo-terminal (util-linux script, shown from the first second
# with MMOCAP_PROGRESS_AFTER_S=0) against --quiet on the same terminal, alternating, N runs each (docs/REPORTS.md).
# Usage: scripts/progress-overhead.sh [BUILD_DIR] [N]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
mmocap="${1:-$root/build}/mmocap"
n="${2:-8}"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
"$mmocap" simulate walk-circle --duration 1200 -o "$dir/walk" --quiet > /dev/null
for _ in $(seq "$n"); do
  for mode in shown quiet; do
    q=""
    if [ "$mode" = quiet ]; then q="--quiet"; fi
    MMOCAP_PROGRESS_AFTER_S=0 script -qec "bash -c \"TIMEFORMAT='CPU %3U %3S'; time '$mmocap' estimate '$dir/walk.csv' \
      --body '$dir/walk.body.json' -o '$dir/walk.$mode.traj.csv' --force $q\"" /dev/null 2>&1 |
      tr '\r' '\n' | awk -v m="$mode" '/^CPU/ {print m, $2 + $3}'
  done
done | awk '{s[$1] += $2; n[$1]++} END {printf "progress shown: %.3f s, --quiet: %.3f s (mean CPU of %d runs): %+.2f %%\n",
  s["shown"] / n["shown"], s["quiet"] / n["quiet"], n["quiet"], 100 * (s["shown"] / s["quiet"] - 1)}'
