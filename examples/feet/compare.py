#!/usr/bin/env python3
"""Stride tables (mmocap gait -o STRIDES.csv) against a truth, side by side (examples/feet/run.sh).

  compare.py truth STRIDES.csv TRUTH.csv      simulator truth: foot sensor paths (foot_*_p{x,y,z}) and contacts
  compare.py gaitmap STRIDES.csv GAITMAP_DIR  gaitmap's mocap: heel (FCC) markers and mocap-derived IC / TC

Standard library only. A true stride runs from the middle of one contact (or gaitmap's min_vel event) to the
next of the same foot; ours is matched to it when both have their initial contact within 0.25 s.
"""
import csv
import math
import statistics
import sys


def read_strides(path):
    with open(path, newline="") as f:
        return [{k: (v if k == "foot" else (float(v) if v != "" else math.nan)) for k, v in row.items()}
                for row in csv.DictReader(f)]


def match(ours, truth_ic_s, foot):
    best = None
    for s in ours:
        if s["foot"] != foot:
            continue
        d = abs(s["ic_s"] - truth_ic_s)
        if d <= 0.25 and (best is None or d < abs(best["ic_s"] - truth_ic_s)):
            best = s
    return best


def truth_strides(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    out = []
    for foot, tag in (("left", "l"), ("right", "r")):
        c = [int(r[f"contact_{tag}"]) for r in rows]
        p = [(float(r[f"foot_{tag}_px"]), float(r[f"foot_{tag}_py"])) for r in rows]
        t = [float(r["time"]) for r in rows]
        contacts, i = [], 0  # (first sample, middle sample)
        while i < len(c):
            if not c[i]:
                i += 1
                continue
            a = i
            while i < len(c) and c[i]:
                i += 1
            contacts.append((a, (a + i - 1) // 2))
        for (_, a), (ic, b) in zip(contacts, contacts[1:]):
            length = math.dist(p[a], p[b])
            if length > 0.05:
                out.append({"foot": foot, "ic_s": t[ic], "length_m": length})
    return out


def cmd_truth(strides_path, truth_path):
    ours = read_strides(strides_path)
    truth = truth_strides(truth_path)
    errs, ic_errs, sum_o, sum_t = [], [], 0.0, 0.0
    for t in truth:
        s = match(ours, t["ic_s"], t["foot"])
        if s is None:
            continue
        errs.append(abs(s["stride_length_m"] - t["length_m"]) / t["length_m"])
        ic_errs.append(abs(s["ic_s"] - t["ic_s"]))
        sum_o += s["stride_length_m"]
        sum_t += t["length_m"]
    if not errs:
        print(f"{strides_path}: no stride matched the truth's {len(truth)}")
        return
    print(f"{strides_path}: {len(errs)} of {len(truth)} true strides matched; stride length error "
          f"mean {100 * statistics.mean(errs):.2f} %, max {100 * max(errs):.2f} %, "
          f"total {100 * abs(sum_o - sum_t) / sum_t:.2f} % (target <= 2 %); "
          f"IC error median {1000 * statistics.median(ic_errs):.0f} ms")


def read_two_header_csv(path):
    with open(path, newline="") as f:
        r = csv.reader(f)
        h1, h2 = next(r), next(r)
        names = [f"{a}/{b}" for a, b in zip(h1, h2)]
        return [dict(zip(names, row)) for row in r]


def gaitmap_truth(folder, rate_imu=204.8, rate_mocap=100.0):
    """gaitmap's mocap strides (stride_events_sample.csv rows) and heel(foot, sample): the heel marker (FCC) at an
    IMU sample, m, horizontal."""
    mocap = read_two_header_csv(f"{folder}/mocap_sample.csv")
    with open(f"{folder}/stride_events_sample.csv", newline="") as f:
        events = list(csv.DictReader(f))

    def heel(foot, sample):
        i = min(len(mocap) - 1, round(sample / rate_imu * rate_mocap))
        tag = "L" if foot == "left" else "R"
        return (float(mocap[i][f"{tag}_FCC/x"]) / 1000, float(mocap[i][f"{tag}_FCC/y"]) / 1000)
    return events, heel


def cmd_gaitmap(strides_path, folder):
    rate_imu = 204.8
    ours = read_strides(strides_path)
    events, heel = gaitmap_truth(folder, rate_imu)
    with open(f"{folder}/stride_borders_sample.csv", newline="") as f:
        borders = [(r["foot"], int(r["start"]), int(r["end"]), r["gsd_id"]) for r in csv.DictReader(f)]

    def bout_of(foot, sample):  # gaitmap's walking bout (gsd_id) that holds the sample
        return next((g for ft, a, b, g in borders if ft == foot and a <= sample <= b), "?")

    len_err, ic_err, tc_err, matched = [], [], [], 0
    bouts = {}  # (foot, bout) -> [ours, truth] path length
    for e in events:
        foot, start, end = e["foot"], float(e["start"]), float(e["end"])
        true_len = math.dist(heel(foot, start), heel(foot, end))
        s = match(ours, float(e["ic"]) / rate_imu, foot)
        if s is None:
            continue
        matched += 1
        len_err.append(abs(s["stride_length_m"] - true_len))
        ic_err.append(abs(s["ic_s"] - float(e["ic"]) / rate_imu))
        tc_err.append(abs(s["tc_s"] - float(e["tc"]) / rate_imu))
        bout = bout_of(foot, start)
        b = bouts.setdefault((foot, bout), [0.0, 0.0])
        b[0] += s["stride_length_m"]
        b[1] += true_len
    print(f"{strides_path}: {matched} of {len(events)} mocap strides matched")
    print(f"  stride length MAE vs mocap heel (FCC): {100 * statistics.mean(len_err):.2f} cm (target <= 2 cm); "
          f"max {100 * max(len_err):.2f} cm")
    print(f"  IC error median {1000 * statistics.median(ic_err):.1f} ms, TC error median "
          f"{1000 * statistics.median(tc_err):.1f} ms (target <= 20 ms)")
    for (foot, bout), (o, t) in sorted(bouts.items()):
        print(f"  {foot} foot, walking bout {bout}: path {o:.3f} m vs heel {t:.3f} m: "
              f"{100 * (o - t) / t:+.2f} % (target within 1 %)")


if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] not in ("truth", "gaitmap"):
        sys.exit(__doc__)
    (cmd_truth if sys.argv[1] == "truth" else cmd_gaitmap)(sys.argv[2], sys.argv[3])
