#!/usr/bin/env python3
"""Estimates the real walk neura-s02 (../shared/data/neura-s02: seven Xsens MTw, Vicon truth) with the Python
module and plots it against the Vicon root: the top view and the horizontal error over time (matplotlib, written
as a PNG). The same numbers as `bash examples/neura-s02/run.sh` (the README's 0.059 m for zupt).

    python3 examples/python/estimate_walk.py [--data DIR] [--method zupt|paper|int] [-o walk.png] [--force]
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import mmocap  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", default=os.path.join(root, "..", "shared", "data", "neura-s02"),
                    help="the neura-s02 folder (default ../shared/data/neura-s02)")
    ap.add_argument("--method", default="zupt", choices=["zupt", "paper", "int"])
    ap.add_argument("-o", "--output", default="neura-s02.png", help="PNG to write")
    ap.add_argument("--force", action="store_true", help="overwrite the PNG if it exists")
    a = ap.parse_args()
    if os.path.exists(a.output) and not a.force:
        sys.exit(f"error: {a.output}: exists; pass --force to overwrite it")

    example = os.path.join(root, "examples", "neura-s02")
    try:
        rec = mmocap.read_recording(os.path.join(a.data, "rawimu-mt"),
                                    sensors=os.path.join(example, "SENSORS.json"))
        body = mmocap.read_body(os.path.join(example, "BODY.json"))  # no mountings: calibrated from the walk
        res = mmocap.estimate(rec, body, method=a.method)
        vicon = mmocap.read_trajectory(os.path.join(a.data, "vicon", "S02-Trial-Walk-1.csv"), format="vicon-csv")
        m = mmocap.evaluate(res, vicon, align="start+yaw")
    except mmocap.InputError as e:
        sys.exit(f"error: {e}")

    # The estimate on the truth's axes, as evaluate() aligned it: R_z(yaw) p + offset.
    c, s = np.cos(m["alignment_yaw_rad"]), np.sin(m["alignment_yaw_rad"])
    p = res.position @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]).T + m["alignment_offset_m"]
    truth_at = np.stack([np.interp(res.time, vicon.time, vicon.position[:, k]) for k in range(3)], axis=1)
    inside = (res.time >= vicon.time[0]) & (res.time <= vicon.time[-1])
    err = np.linalg.norm((p - truth_at)[:, :2], axis=1)

    fig, (top, over_time) = plt.subplots(1, 2, figsize=(11, 4.5))
    top.plot(vicon.position[:, 0], vicon.position[:, 1], "k-", label="Vicon root")
    top.plot(p[inside, 0], p[inside, 1], "C0-", label=f"mmocap ({a.method})")
    top.set_xlabel("x (m)")
    top.set_ylabel("y (m)")
    top.set_aspect("equal", adjustable="datalim")
    top.legend()
    top.set_title("neura-s02, top view")
    over_time.plot(res.time[inside], err[inside], "C0-")
    over_time.set_xlabel("time (s)")
    over_time.set_ylabel("horizontal error (m)")
    over_time.set_title(f"horizontal RMSE {m['rmse_horizontal_m']:.3f} m")
    fig.tight_layout()
    fig.savefig(a.output, dpi=100)
    print(f"{a.method}: horizontal RMSE {m['rmse_horizontal_m']:.3f} m against the Vicon root "
          f"({m['samples']} samples, start+yaw); wrote {a.output}")


if __name__ == "__main__":
    main()
