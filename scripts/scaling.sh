#!/usr/bin/env bash
# How the whole process's cost grows with the recording's length and the number of sensors (docs/PERFORMANCE.md):
#   scripts/scaling.sh BUILD_DIR [OUT_DIR]
# Simulates walks of 1 to 60 minutes (walk-line, mems noise), cuts each to the pelvis and feet (3 sensors) and to
# the feet alone (2), runs `mmocap estimate` on every one (CSV in, trajectory CSV out) and writes
# OUT_DIR/performance-scaling.csv (config, sensors, duration_s, cpu_s, wall_s, peak_mib) and its figure
# OUT_DIR/performance-scaling.svg (default OUT_DIR: docs/img). One run each: read it with the load it prints.
set -euo pipefail
build="${1:?usage: scripts/scaling.sh BUILD_DIR [OUT_DIR]}"
out="${2:-docs/img}"
[ -x /usr/bin/time ] || { echo "scripts/scaling.sh: /usr/bin/time is missing (apt-get install time)" >&2; exit 1; }
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The recording's time and the columns of the sensors whose names match $2 (an awk regular expression).
cut_sensors() {
  awk -F, -v keep_re="$2" 'BEGIN { OFS = "," } /^#/ { print; next }
    !h { for (i = 1; i <= NF; i++) if ($i == "time" || $i ~ keep_re) keep[++n] = i; h = 1 }
    { line = $keep[1]; for (k = 2; k <= n; k++) line = line OFS $keep[k]; print line }' "$1"
}

csv="$out/performance-scaling.csv"
echo "# scripts/scaling.sh on $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg) at the start, $(date -u +%F)" > "$csv"
echo "config,sensors,duration_s,cpu_s,wall_s,peak_mib" >> "$csv"
for d in 60 300 900 1800 3600; do
  "$build/mmocap" simulate walk-line --duration "$d" --noise mems -o "$work/w" --quiet --force > /dev/null
  cut_sensors "$work/w.csv" '^(pelvis|foot)_' > "$work/pelvis_feet.csv"
  cut_sensors "$work/w.csv" '^foot_' > "$work/feet.csv"
  for config in "full suit:7:w.csv" "pelvis + feet:3:pelvis_feet.csv" "feet alone:2:feet.csv"; do
    IFS=: read -r name sensors file <<< "$config"
    body=(--body "$work/w.body.json")
    [ "$sensors" = 2 ] && body=()
    /usr/bin/time -o "$work/time" -f "%U %S %e %M" \
      "$build/mmocap" estimate "$work/$file" "${body[@]}" -o "$work/out.traj.csv" --force --quiet > /dev/null
    read -r user sys wall kib < "$work/time"
    awk -v n="$name" -v s="$sensors" -v d="$d" -v u="$user" -v y="$sys" -v w="$wall" -v k="$kib" \
      'BEGIN { printf "%s,%s,%s,%.2f,%.2f,%.1f\n", n, s, d, u + y, w, k / 1024 }' | tee -a "$csv"
  done
done
"$build/bench/mmocap_scaling_figure" "$csv" -o "$out/performance-scaling.svg" --force
echo "wrote $csv and $out/performance-scaling.svg"
