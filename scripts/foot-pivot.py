#!/usr/bin/env python3
"""Where a simulated support foot turns: from a `mmocap simulate` truth, per frame of a time window, the foot's
yaw rate, its instantaneous centre of rotation in the horizontal plane (ICR, in the foot's heading frame, metres
from the ankle: x forward, y left) and how fast its slowest sole sample moves in W (0 for a foot that pivots or
rolls on a sole point; more for a foot that slides). The sole samples are the estimator's (docs/METHOD.md,
"Contact point": heel arc 3.5 cm, forefoot arc 5 cm from 75 % of the length, every 0.05 rad), from the body
file's foot geometry. Ends with the slowest sample's path length over the frames the truth has the foot down.

    scripts/foot-pivot.py PREFIX l|r T0 T1    (PREFIX.truth.csv and PREFIX.body.json from mmocap simulate)
"""
import json
import sys

import numpy as np


def rotation(w, x, y, z):
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def sole_samples(foot):
    h, heel_x, length = foot["ankle_height"], -foot["heel_to_ankle"], foot["length"]
    pts = [[heel_x + 0.027 - 0.035 * np.sin(p), 0, -h + 0.035 * (1 - np.cos(p))] for p in np.arange(15) * 0.05]
    pts += [[heel_x + 0.75 * length + 0.05 * np.sin(p), 0, -h + 0.05 * (1 - np.cos(p))] for p in np.arange(29) * 0.05]
    yaw = np.radians(foot["toe_yaw_deg"])
    rz = np.array([[np.cos(yaw), -np.sin(yaw), 0], [np.sin(yaw), np.cos(yaw), 0], [0, 0, 1]])
    return (rz @ np.array(pts).T).T


def main():
    if len(sys.argv) != 5 or sys.argv[2] not in ("l", "r"):
        sys.exit(__doc__)
    prefix, s, t0, t1 = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
    truth = np.genfromtxt(prefix + ".truth.csv", delimiter=",", names=True, dtype=None, encoding=None)
    body = json.load(open(prefix + ".body.json"))
    sole = sole_samples(body["segments"]["foot_" + s])
    p_sensor = np.array(body["sensors"]["foot_" + s]["position"])
    t = truth["time"]
    R = [rotation(*(truth["foot_%s_q%s" % (s, c)][i] for c in "wxyz")) for i in range(len(t))]
    ankle = [np.array([truth["foot_%s_p%s" % (s, c)][i] for c in "xyz"]) - R[i] @ p_sensor for i in range(len(t))]
    slide = 0.0
    print("time  down  yaw_rate_rad_s  icr_x_m  icr_y_m  slowest_sole_m_s")
    for i in range(1, len(t)):
        if not t0 <= t[i] <= t1:
            continue
        dt = t[i] - t[i - 1]
        soles = [ankle[j] + (R[j] @ sole.T).T for j in (i - 1, i)]
        slowest = np.linalg.norm(soles[1][:, :2] - soles[0][:, :2], axis=1).min()
        down = truth["contact_" + s][i] == 1
        if down:
            slide += slowest
        yaw = [np.arctan2(R[j][1, 0], R[j][0, 0]) for j in (i - 1, i)]
        wz = np.remainder(yaw[1] - yaw[0] + np.pi, 2 * np.pi) - np.pi
        wz /= dt
        v = (ankle[i] - ankle[i - 1]) / dt
        icr = "      -        -"
        if abs(wz) >= 1.0:  # below 1 rad/s the centre is far away and says little
            off = np.array([-v[1], v[0]]) / wz
            c, sn = np.cos(yaw[1]), np.sin(yaw[1])
            icr = "%7.3f  %7.3f" % (c * off[0] + sn * off[1], -sn * off[0] + c * off[1])
        print("%.2f  %d  %7.1f  %s  %6.3f" % (t[i], down, wz, icr, slowest / dt))
    print("slowest sole sample's path while down: %.3f m" % slide)


if __name__ == "__main__":
    main()
