#!/usr/bin/env bash
# The README's first command: installs what is needed, builds mmocap, and runs the main job on a bundled default:
# simulate a compound movement (squat, walk about, jump forward and backward), estimate the displacement, evaluate
# it against the simulator's truth, print the table, and write the plot and the HTML report into out/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
bash scripts/build.sh build -DMMOCAP_BUILD_TESTS=OFF -DMMOCAP_BUILD_BENCHMARKS=OFF
bash scripts/python-path.sh build  # `import mmocap` for the system python3 (docs/SDK.md, "Python")
mmocap=./build/mmocap
mkdir -p out
# Each run starts afresh in out/, which holds only what this script writes.
"$mmocap" simulate compound -o out/demo --seed 1 --force
"$mmocap" estimate out/demo.csv --body out/demo.body.json -o out/demo.traj.csv --force
"$mmocap" estimate out/demo.csv --body out/demo.body.json --method int -o out/demo.int.traj.csv --force
"$mmocap" evaluate out/demo.traj.csv out/demo.truth.csv
"$mmocap" plot out/demo.traj.csv --truth out/demo.truth.csv --compare INT=out/demo.int.traj.csv -o out/demo.svg --force
"$mmocap" report out/demo.csv --body out/demo.body.json --truth out/demo.truth.csv -o out/demo.html --force
echo
echo "demo: trajectory out/demo.traj.csv, figure out/demo.svg, report out/demo.html"
