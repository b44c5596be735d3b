#!/usr/bin/env bash
# The feet-alone targets of docs/GAIT.md, side by side with their baselines, rerunnable:
#   1. x-io Gait-Tracking loops: distance from the start at the end (x-io's own: 0.082 m and 0.421 m)
#   2. gaitmap's 2 x 20 m walk: stride length against the mocap heel, IC / TC against mocap events, path length
#   3. simulated walks and runs (foot truth from the simulator): stride length error
#   4. CMU clips (walk, runs) driving the simulator: stride length error, or mmocap's refusal
# Same parameters everywhere (the defaults). Usage: bash examples/feet/run.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
mmocap="${1:-$root/build}/mmocap"
data="$root/../shared/data/feet"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

# gaitmap's stride lengths and x-io's loops with one --param NAME=VALUE (TAG names the outputs)
param_rows() {
  local param=$1 tag=$2 f line
  "$mmocap" gait "$data/gaitmap/imu_sample.csv" --param "$param" -o "$out/gaitmap-$tag.csv" > /dev/null
  python3 "$here/compare.py" gaitmap "$out/gaitmap-$tag.csv" "$data/gaitmap" | sed -n 2p
  for f in short long; do
    line=$("$mmocap" gait "$data/xio-gait-tracking/${f}_walk.csv" --param "$param" -o "$out/$f-$tag.csv" | grep "ends")
    echo "${f}_walk.csv ${param#foot_ins.}: mmocap ${line#*: }"
  done
}

echo "== x-io Gait-Tracking loops (one foot; the walk ends where it started)"
for f in short long; do
  base=$([ $f = short ] && echo 0.082 || echo 0.421)
  line=$("$mmocap" gait "$data/xio-gait-tracking/${f}_walk.csv" -o "$out/$f.csv" | grep "ends")
  echo "${f}_walk.csv: mmocap ${line#*: }; x-io's own: $base m"
done

echo "== the same with --level-ground (an explicit assumption: each stance at the height of the one before)"
for f in short long; do
  line=$("$mmocap" gait --level-ground "$data/xio-gait-tracking/${f}_walk.csv" -o "$out/$f-level.csv" | grep "ends")
  echo "${f}_walk.csv --level-ground: mmocap ${line#*: }"
done

echo "== --level-ground on gaitmap's stairs (no truth; a landing over 0.10 m off its stance keeps its height): end heights"
for f in up down; do
  for lg in "" --level-ground; do
    "$mmocap" gait $lg "$data/gaitmap/imu_sample_healthy_stair_$f.csv" -o "$out/stair.csv" \
      --trajectory "$out/stair.traj.csv" --force > /dev/null
    echo "stair_$f ${lg:-(default)}: $(python3 -c 'import csv,sys; r=list(csv.DictReader(open(sys.argv[1])))[-1]
print("left %.2f m, right %.2f m" % (float(r["foot_l_pz"]), float(r["foot_r_pz"])))' "$out/stair.traj.csv")"
  done
done

echo "== gaitmap 2 x 20 m walk (both feet, mocap truth)"
"$mmocap" gait "$data/gaitmap/imu_sample.csv" -o "$out/gaitmap.csv" > /dev/null
python3 "$here/compare.py" gaitmap "$out/gaitmap.csv" "$data/gaitmap"

echo "== opt-in: the swing's velocity error grown with the foot's rotation (--param foot_ins.error_growth_per_rad=3;"
echo "   set looking at gaitmap, x-io held out): gaitmap's stride lengths and x-io's loops"
param_rows foot_ins.error_growth_per_rad=3 rot

echo "== before session 12's feet default: each swing's end error linear in time (--param feet.velocity_walk_m2ps3=0;"
echo "   the default 0.027: the trapezoid's miss at the impact as variance, docs/GAIT.md): gaitmap, x-io's loops"
param_rows feet.velocity_walk_m2ps3=0 lin

echo "== opt-in: the per-stride error-state smoother (--swing-smoother; set looking at gaitmap, x-io and the"
echo "   simulations held out): gaitmap's stride lengths and x-io's loops"
"$mmocap" gait --swing-smoother "$data/gaitmap/imu_sample.csv" -o "$out/gaitmap-sm.csv" > /dev/null
python3 "$here/compare.py" gaitmap "$out/gaitmap-sm.csv" "$data/gaitmap" | sed -n 2,3p
for f in short long; do
  line=$("$mmocap" gait --swing-smoother "$data/xio-gait-tracking/${f}_walk.csv" -o "$out/$f-sm.csv" | grep "ends")
  echo "${f}_walk.csv --swing-smoother: mmocap ${line#*: }"
done

echo "== opt-in: the stance-long zero-velocity filter (--zupt-filter smoothed, and its forward filter alone: causal;"
echo "   set looking at gaitmap and x-io, the simulations held out): gaitmap's stride lengths and x-io's loops"
for mode in smoothed causal; do
  "$mmocap" gait --zupt-filter $mode "$data/gaitmap/imu_sample.csv" -o "$out/gaitmap-zf-$mode.csv" > /dev/null
  echo -n "gaitmap --zupt-filter $mode:"
  python3 "$here/compare.py" gaitmap "$out/gaitmap-zf-$mode.csv" "$data/gaitmap" | sed -n 2p
  for f in short long; do
    line=$("$mmocap" gait --zupt-filter $mode "$data/xio-gait-tracking/${f}_walk.csv" -o "$out/$f-zf-$mode.csv" | grep "ends")
    echo "${f}_walk.csv --zupt-filter $mode: mmocap ${line#*: }"
  done
done

echo "== opt-in: a stance ends where the foot's own velocity leaves rest (--param foot_ins.stance_end_band_mps=0.01;"
echo "   set looking at CMU 131_01 seed 1, the rest held out): gaitmap's stride lengths and x-io's loops"
param_rows foot_ins.stance_end_band_mps=0.01 se

echo "== opt-in: the foot's own acceleration taken off before its orientation filter (--param feet.acc_compensation=1;"
echo "   set looking at x-io's loops, its 1 g gate at gaitmap; not streamed): gaitmap's stride lengths and x-io's loops"
param_rows feet.acc_compensation=1 ac

echo "== simulated (mems noise, 200 Hz; the feet only), stride length against the simulator's foot truth"
for scenario in walk-line walk-circle run; do
  for seed in 1 2 3; do
    "$mmocap" simulate "$scenario" --seed "$seed" --noise mems --rate 200 -o "$out/$scenario-$seed" > /dev/null
    "$mmocap" gait "$out/$scenario-$seed.csv" -o "$out/$scenario-$seed.strides.csv" > /dev/null
    echo -n "$scenario seed $seed: "
    python3 "$here/compare.py" truth "$out/$scenario-$seed.strides.csv" "$out/$scenario-$seed.truth.csv" | cut -d: -f2-
    "$mmocap" gait "$out/$scenario-$seed.csv" --param feet.velocity_walk_m2ps3=0 -o "$out/$scenario-$seed.lin.csv" \
      > /dev/null
    echo -n "$scenario seed $seed feet.velocity_walk_m2ps3=0: "
    python3 "$here/compare.py" truth "$out/$scenario-$seed.lin.csv" "$out/$scenario-$seed.truth.csv" | cut -d: -f2-
    "$mmocap" gait "$out/$scenario-$seed.csv" --param feet.acc_compensation=1 -o "$out/$scenario-$seed.ac.csv" \
      > /dev/null
    echo -n "$scenario seed $seed feet.acc_compensation=1: "
    python3 "$here/compare.py" truth "$out/$scenario-$seed.ac.csv" "$out/$scenario-$seed.truth.csv" | cut -d: -f2-
  done
  "$mmocap" gait --swing-smoother "$out/$scenario-1.csv" -o "$out/$scenario-1.sm.csv" > /dev/null
  echo -n "$scenario seed 1 --swing-smoother: "
  python3 "$here/compare.py" truth "$out/$scenario-1.sm.csv" "$out/$scenario-1.truth.csv" | cut -d: -f2-
  for seed in 1 2 3; do
    "$mmocap" gait --zupt-filter smoothed "$out/$scenario-$seed.csv" -o "$out/$scenario-$seed.zf.csv" > /dev/null
    echo -n "$scenario seed $seed --zupt-filter smoothed: "
    python3 "$here/compare.py" truth "$out/$scenario-$seed.zf.csv" "$out/$scenario-$seed.truth.csv" | cut -d: -f2-
  done
done

echo "== BVH-driven (CMU clips driving the simulator, docs/SIMULATOR.md; mems noise, 200 Hz; the feet only)"
for clip in cmu_16_15_walk cmu_131_01_start_walk_stop_meters cmu_09_03_run cmu_16_35_run; do
  "$mmocap" simulate --bvh "$root/../shared/data/bvh/$clip.bvh" --seed 1 --noise mems --rate 200 -o "$out/$clip" > /dev/null
  echo -n "$clip: "
  if msg=$("$mmocap" gait "$out/$clip.csv" -o "$out/$clip.strides.csv" 2>&1 > /dev/null); then
    python3 "$here/compare.py" truth "$out/$clip.strides.csv" "$out/$clip.truth.csv" | cut -d: -f2-
    "$mmocap" gait --swing-smoother "$out/$clip.csv" -o "$out/$clip.sm.csv" > /dev/null
    echo -n "$clip --swing-smoother: "
    python3 "$here/compare.py" truth "$out/$clip.sm.csv" "$out/$clip.truth.csv" | cut -d: -f2-
    "$mmocap" gait --zupt-filter smoothed "$out/$clip.csv" -o "$out/$clip.zf.csv" > /dev/null
    echo -n "$clip --zupt-filter smoothed: "
    python3 "$here/compare.py" truth "$out/$clip.zf.csv" "$out/$clip.truth.csv" | cut -d: -f2-
    "$mmocap" gait "$out/$clip.csv" --param feet.velocity_walk_m2ps3=0 -o "$out/$clip.lin.csv" > /dev/null
    echo -n "$clip feet.velocity_walk_m2ps3=0: "
    python3 "$here/compare.py" truth "$out/$clip.lin.csv" "$out/$clip.truth.csv" | cut -d: -f2-
    "$mmocap" gait "$out/$clip.csv" --param foot_ins.stance_end_band_mps=0.01 -o "$out/$clip.se.csv" > /dev/null
    echo -n "$clip stance_end_band_mps=0.01: "
    python3 "$here/compare.py" truth "$out/$clip.se.csv" "$out/$clip.truth.csv" | cut -d: -f2-
    "$mmocap" gait "$out/$clip.csv" --param feet.acc_compensation=1 -o "$out/$clip.ac.csv" > /dev/null
    echo -n "$clip feet.acc_compensation=1: "
    python3 "$here/compare.py" truth "$out/$clip.ac.csv" "$out/$clip.truth.csv" | cut -d: -f2-
  else
    echo "refused: ${msg#*: error: }" | cut -c1-200
  fi
done
