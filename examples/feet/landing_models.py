#!/usr/bin/env python3
"""How a swing's velocity error at landing is spread over the swing, compared on gaitmap and x-io (docs/GAIT.md,
"gaitmap's stride error, session 12"). A prototype, not the library: it reruns FootIns' strapdown (the filter's
orientation while standing, from the trajectory, the gyroscope alone in the swing, trapezoids, the foot's own g)
on the stance flags that `mmocap gait --trajectory` wrote, then moves each landing by the error spread as

  linear       v_end (t - t0) / T, the library's model without the clipped samples' step (gaitmap 3.83 cm,
               x-io 0.467 / 0.449 m here against the library's 3.83 before that step, 0.471 / 0.436 m)
  J, fn        the smoothed estimate of a random walk with per-sample variance q dt + c^2 x_k, x_k the sample's
               jump (dt |f_k - f_k-1|)^2 (J, a trapezoid's uncertainty over a sharp change) or (dt |f_k|)^2 (fn);
               q and c^2 fitted per recording to its own swings' |v_end|^2 (least squares, no truth)
  J_along, ... the same for the end error's part along the weighted samples' impulse only, the rest linear
  rate, acc, acc2, speed   variance per sample |omega| dt, |a| dt, |a|^2 dt, |v| dt alone (a the foot's own
               acceleration in W, v the strapdown's velocity)

and prints gaitmap's stride length MAE against the mocap heel (our strides' ends, compare.py's matching) or x-io's
distance from the start at the end. gaitmap also gets each stride's error against its swing's forward end velocity
(the regression of docs/GAIT.md) and by how many swings the still test made of the stride.

  landing_models.py gaitmap STRIDES.csv TRAJ.csv GAITMAP_DIR
  landing_models.py xio WALK.csv TRAJ.csv

Standard library only; a few seconds a file.
"""
import bisect
import csv
import math
import statistics
import sys

import compare

RATE_HZ = 204.8  # gaitmap


def qmul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def expq(v):
    a = math.sqrt(sum(x * x for x in v))
    if a < 1e-12:
        return (1.0, 0.5 * v[0], 0.5 * v[1], 0.5 * v[2])
    s = math.sin(a / 2) / a
    return (math.cos(a / 2), v[0] * s, v[1] * s, v[2] * s)


def rotate(q, v):
    w, x, y, z = q
    tx, ty, tz = 2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])
    return (v[0] + w * tx + y * tz - z * ty, v[1] + w * ty + z * tx - x * tz, v[2] + w * tz + x * ty - y * tx)


def norm(v):
    return math.sqrt(sum(x * x for x in v))


def read_gaitmap(path):
    with open(path, newline="") as f:
        r = csv.reader(f)
        h1, h2 = next(r), next(r)
        rows = [list(map(float, x)) for x in r]
    col = {(a, b): j for j, (a, b) in enumerate(zip(h1, h2))}
    return {tag: [(i / RATE_HZ, [x[col[(sensor, "acc_" + c)]] for c in "xyz"],
                   [x[col[(sensor, "gyr_" + c)]] * math.pi / 180 for c in "xyz"]) for i, x in enumerate(rows)]
            for tag, sensor in (("l", "left_sensor"), ("r", "right_sensor"))}


def read_xio(path, traj):
    with open(path, newline="") as f:
        r = csv.reader(f)
        next(r)
        rows = [list(map(float, x)) for x in r]
    samples = [(x[0], [v * 9.80665 for v in x[4:7]], [v * math.pi / 180 for v in x[1:4]]) for x in rows]
    times = [s[0] for s in samples]
    out = []  # onto the trajectory's rows (the reader drops the files' repeated rows)
    for row in traj:
        t = float(row["time"])
        j = bisect.bisect_left(times, t - 1e-4)
        out.append(samples[j] if j < len(samples) and abs(times[j] - t) < 1e-4 else (t, out[-1][1], out[-1][2]))
    tag = "r" if "contact_r" in traj[0] else "l"
    return {tag: out}


def swings_of(samples, traj, tag):
    """Each swing of the strapdown: times, velocities (plain integration), a_W and the per-sample regressors."""
    n = min(len(samples), len(traj))
    stand = [traj[i][f"contact_{tag}"] == "1" for i in range(n)]
    q_traj = [tuple(float(traj[i][f"foot_{tag}_q" + c]) for c in "wxyz") for i in range(n)]
    g = norm(samples[0][1])
    q, a_prev, v, cur, w_prev = q_traj[0], (0.0, 0.0, 0.0), [0.0, 0.0, 0.0], None, samples[0][2]
    swings = []
    for i in range(1, n):
        t, f, w = samples[i]
        dt = t - samples[i - 1][0]
        if stand[i - 1]:
            q = q_traj[i]
        else:
            q = qmul(q, expq([0.5 * (a + b) * dt for a, b in zip(w, w_prev)]))
            q = tuple(x / norm(q) for x in q)
        w_prev = w
        fw = rotate(q, f)
        a = (fw[0], fw[1], fw[2] - g)
        if stand[i]:
            if cur is not None:
                cur["end"] = i
                swings.append(cur)
                cur = None
            v = [0.0, 0.0, 0.0]
            g += min(1.0, dt / 2.0) * (norm(f) - g)
        else:
            if cur is None:
                cur = {k: [0.0] for k in ("J", "fn", "rate", "acc", "acc2", "speed")}
                cur.update(t=[samples[i - 1][0]], v=[(0.0, 0.0, 0.0)], a=[(0.0, 0.0, 0.0)])
            v = [v[j] + 0.5 * (a[j] + a_prev[j]) * dt for j in range(3)]
            jump = norm([x - y for x, y in zip(f, samples[i - 1][1])])
            for key, x in (("t", t), ("v", tuple(v)), ("a", a), ("J", (dt * jump) ** 2), ("fn", (dt * norm(f)) ** 2),
                           ("rate", norm(w) * dt), ("acc", norm(a) * dt), ("acc2", norm(a) ** 2 * dt),
                           ("speed", norm(v) * dt)):
                cur[key].append(x)
        a_prev = a
    return n, swings


def landing_move(sw, weights, along_rate=None):
    """The swing's displacement with its end error spread by the weights (cumulated); with along_rate, only the
    end error along the impulse of the weights beyond along_rate * dt, the rest linear."""
    t, v = sw["t"], sw["v"]
    v_end = v[-1]
    W, L = [0.0], [0.0]
    for k in range(1, len(t)):
        W.append(W[-1] + weights[k])
        L.append(t[k] - t[0])
    if along_rate is None:
        e_w, e_l = v_end, (0.0, 0.0, 0.0)
    else:
        imp = [0.0, 0.0, 0.0]
        for k in range(1, len(t)):
            extra = weights[k] - along_rate * (t[k] - t[k - 1])
            imp = [imp[j] + extra * sw["a"][k][j] for j in range(3)]
        u = [x / (norm(imp) + 1e-30) for x in imp]
        c = sum(a * b for a, b in zip(v_end, u))
        e_w = [c * x for x in u]
        e_l = [a - b for a, b in zip(v_end, e_w)]
    d = [0.0, 0.0, 0.0]
    for k in range(1, len(t)):
        dt = t[k] - t[k - 1]
        for j in range(3):
            d[j] += (v[k][j] - e_w[j] * W[k] / W[-1] - e_l[j] * L[k] / L[-1]) * dt
    return d


def positions(n, swings, model):
    """The foot's position after each row: the stances' positions chained by the swings' corrected moves."""
    kind, q, c2, key = model
    by_end = {sw["end"]: sw for sw in swings}
    p, out = [0.0, 0.0, 0.0], []
    for i in range(n):
        sw = by_end.get(i)
        if sw is not None:
            t = sw["t"]
            dts = [0.0] + [t[k] - t[k - 1] for k in range(1, len(t))]
            if kind == "linear":
                d = landing_move(sw, dts)
            else:
                d = landing_move(sw, [q * dts[k] + c2 * sw[key][k] for k in range(len(t))],
                                 q if kind == "along" else None)
            p = [p[j] + d[j] for j in range(3)]
        out.append(tuple(p))
    return out


def fit(all_swings, key):
    """q and c^2 of the variance q T + c^2 sum x_k fitted to the swings' |v_end|^2 / 3 (non-negative LS)."""
    X, Y = [], []
    for sw in all_swings:
        T = sw["t"][-1] - sw["t"][0]
        if T <= 3.0:
            X.append((T, sum(sw[key])))
            Y.append(norm(sw["v"][-1]) ** 2 / 3)
    a11, a12, a22 = sum(x[0] ** 2 for x in X), sum(x[0] * x[1] for x in X), sum(x[1] ** 2 for x in X)
    b1, b2 = sum(x[0] * y for x, y in zip(X, Y)), sum(x[1] * y for x, y in zip(X, Y))
    det = a11 * a22 - a12 ** 2
    q, c2 = (b1 * a22 - b2 * a12) / det, (a11 * b2 - a12 * b1) / det
    if c2 < 0:
        q, c2 = b1 / a11, 0.0
    if q < 0:
        q, c2 = 0.0, b2 / a22
    return q, c2


def models(all_swings):
    out = [("linear", ("linear", 0, 0, None))]
    for key in ("J", "fn"):
        q, c2 = fit(all_swings, key)
        out.append((f"{key} (q {q:.3g} m^2/s^3, c^2 {c2:.3g})", ("weighted", q, c2, key)))
        out.append((f"{key}_along", ("along", q, c2, key)))
    for key in ("rate", "acc", "acc2", "speed"):
        out.append((key, ("weighted", 0.0, 1.0, key)))
    return out


def main_xio(walk_path, traj_path):
    with open(traj_path, newline="") as f:
        traj = list(csv.DictReader(f))
    ((tag, samples),) = read_xio(walk_path, traj).items()
    n, swings = swings_of(samples, traj, tag)
    for name, model in models(swings):
        e = positions(n, swings, model)[-1]
        print(f"{name}: ends {norm(e):.3f} m from the start ({math.hypot(e[0], e[1]):.3f} m horizontally)")


def main_gaitmap(strides_path, traj_path, folder):
    with open(traj_path, newline="") as f:
        traj = list(csv.DictReader(f))
    feet = read_gaitmap(f"{folder}/imu_sample.csv")
    runs = {tag: swings_of(feet[tag], traj, tag) for tag in feet}
    ours = compare.read_strides(strides_path)
    events, heel = compare.gaitmap_truth(folder, RATE_HZ)

    def strides(P):  # (error cm, stride vector, our stride's sample range, foot tag) per matched stride
        out = []
        for e in events:
            s = compare.match(ours, float(e["ic"]) / RATE_HZ, e["foot"])
            if s is None:
                continue
            tag = e["foot"][0]
            a, b = round(s["start_s"] * RATE_HZ), round(s["end_s"] * RATE_HZ)
            d = (P[tag][b][0] - P[tag][a][0], P[tag][b][1] - P[tag][a][1])
            true_len = math.dist(heel(e["foot"], float(e["start"])), heel(e["foot"], float(e["end"])))
            out.append((100 * (math.hypot(*d) - true_len), d, a, b, tag))
        return out

    all_swings = runs["l"][1] + runs["r"][1]
    for name, model in models(all_swings):
        P = {tag: positions(n, sw, model) for tag, (n, sw) in runs.items()}
        errs = [abs(x[0]) for x in strides(P)]
        print(f"{name}: stride length MAE {statistics.mean(errs):.2f} cm (max {max(errs):.2f}), {len(errs)} strides")
    P = {tag: positions(n, sw, ("linear", 0, 0, None)) for tag, (n, sw) in runs.items()}
    pts, by_count = [], {}
    for err, d, a, b, tag in strides(P):
        inside = [sw for sw in runs[tag][1] if a < sw["end"] <= b]
        by_count.setdefault(len(inside), []).append(err)
        if not inside:
            continue
        sw = max(inside, key=lambda x: x["t"][-1] - x["t"][0])
        v_end = sw["v"][-1]
        impact = max(range(len(sw["J"])), key=lambda k: sw["J"][k])
        pts.append((err, (v_end[0] * d[0] + v_end[1] * d[1]) / math.hypot(*d), sw["t"][-1] - sw["t"][0],
                    sw["t"][-1] - sw["t"][impact]))
    x, y = [p[1] for p in pts], [p[0] for p in pts]
    mx, my = statistics.mean(x), statistics.mean(y)
    slope = sum((a - mx) * (c - my) for a, c in zip(x, y)) / sum((a - mx) ** 2 for a in x)
    r = slope * math.sqrt(sum((a - mx) ** 2 for a in x)) / math.sqrt(sum((c - my) ** 2 for c in y))
    print(f"linear: error against the swing's forward end velocity: {slope:.1f} cm per m/s, r {r:+.2f} "
          f"({len(pts)} strides; forward end velocity {math.sqrt(statistics.mean(v * v for v in x)):.3f} m/s rms); "
          f"median swing {statistics.median(p[2] for p in pts):.3f} s, its largest jump of f "
          f"{statistics.median(p[3] for p in pts):.3f} s before its end")
    for k, errs in sorted(by_count.items()):
        print(f"linear: strides the still test cut into {k} swing(s): {len(errs)}, MAE "
              f"{statistics.mean(map(abs, errs)):.2f} cm, bias {statistics.mean(errs):+.2f} cm")


if __name__ == "__main__":
    if len(sys.argv) == 5 and sys.argv[1] == "gaitmap":
        main_gaitmap(*sys.argv[2:])
    elif len(sys.argv) == 4 and sys.argv[1] == "xio":
        main_xio(*sys.argv[2:])
    else:
        sys.exit(__doc__)
