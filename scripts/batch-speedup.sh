#!/usr/bin/env bash
# The speed-up of `mmocap batch` from 1 to 2 threads (docs/SDK.md, "Many recordings"): 20 simulated 30 s walks
# (mems noise, seeds 1-20), each run with --threads 1 and --threads 2, best of three wall times each.
# Usage: scripts/batch-speedup.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mmocap="${1:-$root/build}/mmocap"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
for seed in $(seq 1 20); do
  "$mmocap" simulate walk-line --duration 30 --noise mems --seed "$seed" -o "$dir/walk$seed" > /dev/null
done
best() {
  local threads=$1 best_s=
  for _ in 1 2 3; do
    local s
    s=$("$mmocap" batch "$dir"/walk*[0-9].csv -o "$dir/out$threads" --threads "$threads" --force \
      | sed -n 's/.* failed, \([0-9.]*\) s on .*/\1/p')
    if [ -z "$best_s" ] || awk "BEGIN{exit !($s < $best_s)}"; then best_s=$s; fi
  done
  echo "$best_s"
}
one=$(best 1)
two=$(best 2)
echo "batch of 20 recordings: 1 thread ${one} s, 2 threads ${two} s, speed-up $(awk "BEGIN{printf \"%.2f\", $one / $two}") (nproc $(nproc))"
