#!/usr/bin/env bash
# neura-s02 (../shared/data/neura-s02): calibrate the mountings, estimate with ours and INT, evaluate both against
# the Vicon root with the issue's alignment (start + one best constant yaw). MVN's figure on the same alignment
# (0.134 m) is pinned by tests/io_real/vicon_test.cpp (ViconReal.MvnAgainstViconRoot).
# Usage: examples/neura-s02/run.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
out="${2:-$(mktemp -d)}"
data="$root/../shared/data/neura-s02"
mmocap="$build/mmocap"
mkdir -p "$out"

"$mmocap" calibrate "$data/rawimu-mt" --sensors "$here/SENSORS.json" --body "$here/BODY.json" \
  -o "$out/s02.body.json" --force
for method in paper zupt int; do
  "$mmocap" estimate "$data/rawimu-mt" --sensors "$here/SENSORS.json" --body "$out/s02.body.json" \
    --method "$method" -o "$out/s02_$method.traj.csv" --force
done
for method in paper zupt int; do
  echo "== $method vs Vicon"
  "$mmocap" evaluate "$out/s02_$method.traj.csv" "$data/vicon/S02-Trial-Walk-1.csv" --truth-format vicon-csv \
    --align start+yaw
done
echo "== Xsens MVN vs Vicon (same alignment): 0.134 m horizontal (x 0.119, y 0.062, z 0.012), see vicon_test.cpp"
