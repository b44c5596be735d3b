#!/usr/bin/env bash
# neura-s02 (../shared/data/neura-s02): calibrate the mountings from the recording, estimate with our three
# methods (zupt: the chain re-anchored on the feet; paper: the paper's chain; int: the paper's INT baseline), and
# evaluate each, and Xsens MVN's own estimate (its BVH export), against the Vicon root with the issue's alignment
# (start + one best constant yaw). tests/real_walk pins the result.
# Usage: examples/neura-s02/run.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
out="${2:-$(mktemp -d)}"
data="$root/../shared/data/neura-s02"
mmocap="$build/mmocap"
vicon="$data/vicon/S02-Trial-Walk-1.csv"
mkdir -p "$out"

"$mmocap" calibrate "$data/rawimu-mt" --sensors "$here/SENSORS.json" --body "$here/BODY.json" \
  -o "$out/s02.body.json" --force
for method in zupt paper int; do
  "$mmocap" estimate "$data/rawimu-mt" --sensors "$here/SENSORS.json" --body "$out/s02.body.json" \
    --method "$method" -o "$out/s02_$method.traj.csv" --force
done
for method in zupt paper int; do
  echo "== $method vs Vicon"
  "$mmocap" evaluate "$out/s02_$method.traj.csv" "$vicon" --truth-format vicon-csv --align start+yaw
done
echo "== Xsens MVN vs Vicon"
"$mmocap" evaluate "$data/xsens/S02-Trial-Walk-1.bvh" "$vicon" --traj-format bvh --truth-format vicon-csv \
  --align start+yaw
echo
echo "horizontal RMSE against the Vicon root (m):"
for f in "$out"/s02_zupt "$out"/s02_paper "$out"/s02_int; do
  printf '  %-6s %s\n' "${f##*_}" "$("$mmocap" evaluate "$f.traj.csv" "$vicon" --truth-format vicon-csv \
    --align start+yaw | sed -n 's/^rmse *horizontal \([0-9.]*\) m.*/\1/p')"
done
printf '  %-6s %s\n' "MVN" "$("$mmocap" evaluate "$data/xsens/S02-Trial-Walk-1.bvh" "$vicon" --traj-format bvh \
  --truth-format vicon-csv --align start+yaw | sed -n 's/^rmse *horizontal \([0-9.]*\) m.*/\1/p')"
