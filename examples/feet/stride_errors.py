#!/usr/bin/env python3
"""gaitmap's per-stride length errors (mmocap gait -o STRIDES.csv on imu_sample.csv) split up (docs/GAIT.md,
"gaitmap's stride error, session 12"): bias and scatter, by foot, against the stride's length, speed, the foot's
rotation in the swing (the integral of |omega| from 50 ms before TC to 150 ms after IC), its peak |f|, a clipped
sample there, its turning and its place in the walk, and the lag-1 correlation of a foot's errors.

  stride_errors.py STRIDES.csv GAITMAP_DIR [--list]

Standard library only; the matching to the mocap strides is compare.py's.
"""
import csv
import math
import statistics
import sys

import compare

RATE_HZ = 204.8
CLIP_MPS2 = 150.0  # foot_ins.saturation_mps2


def corr(x, y):
    mx, my = statistics.mean(x), statistics.mean(y)
    sx = math.sqrt(sum((a - mx) ** 2 for a in x))
    sy = math.sqrt(sum((b - my) ** 2 for b in y))
    return sum((a - mx) * (b - my) for a, b in zip(x, y)) / (sx * sy)


def line(name, errs):
    return (f"{name}: n {len(errs)}, MAE {statistics.mean(map(abs, errs)):.2f} cm, "
            f"bias {statistics.mean(errs):+.2f} cm, SD {statistics.stdev(errs):.2f} cm")


def main(strides_path, folder, listing):
    ours = compare.read_strides(strides_path)
    with open(f"{folder}/imu_sample.csv", newline="") as f:
        r = csv.reader(f)
        h1, h2 = next(r), next(r)
        rows = [list(map(float, x)) for x in r]
    col = {(a, b): j for j, (a, b) in enumerate(zip(h1, h2))}
    events, heel = compare.gaitmap_truth(folder, RATE_HZ)

    out, count = [], {"left": 0, "right": 0}
    for e in events:
        foot = e["foot"]
        true_len = math.dist(heel(foot, float(e["start"])), heel(foot, float(e["end"])))
        s = compare.match(ours, float(e["ic"]) / RATE_HZ, foot)
        if s is None:
            continue
        sensor = foot + "_sensor"
        rot = peak = 0.0
        clipped = 0
        for i in range(max(0, int(s["tc_s"] * RATE_HZ) - 10), min(len(rows), int(s["ic_s"] * RATE_HZ) + 31)):
            w = [rows[i][col[(sensor, "gyr_" + c)]] * math.pi / 180 for c in "xyz"]
            f = [rows[i][col[(sensor, "acc_" + c)]] for c in "xyz"]
            rot += math.hypot(*w) / RATE_HZ
            peak = max(peak, math.hypot(*f))
            clipped |= max(abs(x) for x in f) >= CLIP_MPS2
        count[foot] += 1
        out.append({"foot": foot, "n": count[foot], "err": 100 * (s["stride_length_m"] - true_len), "length": true_len,
                    "speed": true_len / s["stride_time_s"], "rotation": rot, "peak_g": peak / 9.81,
                    "clipped": int(clipped), "turning": abs(s["turning_deg"])})
    errs = [o["err"] for o in out]
    print(line("all", errs))
    for foot in ("left", "right"):
        e = [o["err"] for o in out if o["foot"] == foot]
        print(line(foot, e) + f", lag-1 correlation {corr(e[:-1], e[1:]):+.2f}")
    print(line("straight (turning < 20 deg)", [o["err"] for o in out if o["turning"] < 20]))
    print(line("a clipped sample in the swing", [o["err"] for o in out if o["clipped"]]))
    print(line("no clipped sample", [o["err"] for o in out if not o["clipped"]]))
    print(line("each foot's first 3", [o["err"] for o in out if o["n"] <= 3]))
    for key in ("length", "speed", "rotation", "peak_g", "clipped", "turning", "n"):
        x = [o[key] for o in out]
        print(f"correlation with {key}: error {corr(errs, x):+.2f}, |error| {corr([abs(e) for e in errs], x):+.2f}")
    if listing:
        for o in out:
            print("{foot} {n:2d} error {err:+6.2f} cm, length {length:.3f} m, speed {speed:.2f} m/s, "
                  "rotation {rotation:.2f} rad, peak {peak_g:.1f} g, clipped {clipped}, turning {turning:.0f} deg"
                  .format(**o))


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4) or (len(sys.argv) == 4 and sys.argv[3] != "--list"):
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], len(sys.argv) == 4)
