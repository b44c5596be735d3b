"""The Python module against the command line and the C++ contract (python/bindings.cpp)."""

import os
import subprocess
import sys

import numpy as np
import pytest

import mmocap

from conftest import run


def test_estimate_is_what_the_cli_writes(walk):
    rec = mmocap.read_recording(walk + ".csv")
    body = mmocap.read_body(walk + ".body.json")
    res = mmocap.estimate(rec, body)
    cli = mmocap.read_trajectory(walk + ".traj.csv")
    assert res.time.shape == (len(rec),)
    assert res.position.shape == (len(rec), 3)
    np.testing.assert_array_equal(res.time, rec.time)
    np.testing.assert_allclose(res.time, cli.time, rtol=0, atol=5e-10)  # written with 9 decimals
    np.testing.assert_allclose(res.position, cli.position, rtol=0, atol=5.01e-7)  # written with 6 decimals (m)
    assert res.phases == cli.phases
    assert res.support == cli.support
    assert set(res.orientations) == set(mmocap.SEGMENTS)
    for seg, q in res.orientations.items():
        assert q.shape == (len(rec), 4), seg
        np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-6)
        # Written with 9 decimals, normalised again on reading.
        np.testing.assert_allclose(q, cli.orientations[seg], rtol=0, atol=1e-9)
    assert np.ptp(res.position[:, 0]) > 5.0  # it walked: 20 s along a line
    assert not res.feet_only and res.feet == {}


def test_methods_differ_and_a_bad_method_is_named(walk):
    rec = mmocap.read_recording(walk + ".csv")
    body = mmocap.read_body(walk + ".body.json")
    zupt = mmocap.estimate(rec, body, orientations=False)
    integ = mmocap.estimate(rec, body, method="int", orientations=False)
    assert zupt.orientations == {}
    assert not np.allclose(zupt.position, integ.position)
    with pytest.raises(mmocap.InputError, match="method: expected zupt, paper or int, got 'nope'"):
        mmocap.estimate(rec, body, method="nope")
    with pytest.raises(mmocap.InputError, match="a full suit: a body file is needed"):
        mmocap.estimate(rec)


@pytest.mark.parametrize("value", [0.0, float("nan"), -1.0])
def test_a_bad_parameter_is_refused_naming_it_and_its_range(walk, value):
    rec = mmocap.read_recording(walk + ".csv")
    body = mmocap.read_body(walk + ".body.json")
    with pytest.raises(ValueError, match=r"ckf\.acc_noise = .* is not allowed: expected a finite number in \(0, inf\)"):
        mmocap.estimate(rec, body, params={"ckf.acc_noise": value})


def test_parameters_list_names_defaults_and_ranges():
    params = {name: (default, note, allowed) for name, default, note, allowed in mmocap.parameters()}
    assert params["foot_anchoring.observation_m"][2] == "(0, inf)"
    assert params["support.still_switch"][2] == "[0, 1]"


def test_read_errors_name_the_file_and_line(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("time,pelvis_acc_x\n0,zero\n")
    with pytest.raises(mmocap.InputError, match="bad.csv"):
        mmocap.read_recording(str(bad))
    with pytest.raises(mmocap.InputError, match="nowhere.body.json"):
        mmocap.read_body(str(tmp_path / "nowhere.body.json"))


def test_recording_arrays(walk):
    rec = mmocap.read_recording(walk + ".csv")
    assert rec.sensors == mmocap.SEGMENTS
    acc = rec.acc("pelvis")
    assert acc.shape == (len(rec), 3)
    # Standing still at the start: the pelvis reads about +g.
    assert abs(np.linalg.norm(acc[:50], axis=1).mean() - 9.81) < 0.2
    assert rec.gyr("foot_l").shape == (len(rec), 3)
    with pytest.raises(mmocap.InputError, match="no sensor 'hand'"):
        rec.acc("hand")


def test_repr_says_what_an_object_holds(walk):
    rec = mmocap.read_recording(walk + ".csv")
    text = repr(rec)
    assert text.startswith("<mmocap.Recording '") and walk in text
    assert f"{len(rec)} samples, {rec.time[-1] - rec.time[0]:.2f} s" in text and "7 sensors (pelvis, " in text
    body = mmocap.read_body(walk + ".body.json")
    assert repr(body) == f"<mmocap.Body: hip width {body.hip_width_m:.3f} m, every mounting known>"
    res = mmocap.estimate(rec, body)
    assert repr(res).startswith(f"<mmocap.Estimate: {len(res)} samples") and "; root" in repr(res)
    assert ("orientations" in repr(res)) == bool(res.orientations)
    truth = mmocap.read_trajectory(walk + ".truth.csv")
    assert repr(truth).startswith("<mmocap.Trajectory: ") and "foot_l, foot_r" in repr(truth)


def test_streaming_gives_the_offline_positions_frame_by_frame(walk):
    rec = mmocap.read_recording(walk + ".csv")
    body = mmocap.read_body(walk + ".body.json")
    offline = mmocap.estimate(rec, body, orientations=False)
    est = mmocap.StreamingEstimator(body)
    acc = np.stack([rec.acc(s) for s in mmocap.SEGMENTS], axis=1)
    gyr = np.stack([rec.gyr(s) for s in mmocap.SEGMENTS], axis=1)
    mag = np.stack([rec.mag(s) for s in mmocap.SEGMENTS], axis=1)
    first = None
    for i, t in enumerate(rec.time):
        f = est.update(t, acc[i], gyr[i], mag[i])
        if f is None:
            assert first is None
            continue
        first = i if first is None else first
        np.testing.assert_array_equal(f["position"], offline.position[i])
        assert f["support"] == offline.support[i]
    assert first is not None and first < 300
    assert est.frames == len(rec)
    d = est.diagnostics()
    assert [x["sensor"] for x in d] == mmocap.SEGMENTS
    assert all(x["initialised"] for x in d)
    assert all(x["gyro_bias"].shape == (3,) for x in d)
    with pytest.raises(mmocap.InputError, match="time"):
        est.update(rec.time[-1], acc[0], gyr[0], mag[0])
    est.reset()
    assert est.frames == 0
    with pytest.raises(mmocap.InputError, match="expected a 7 x 3 array"):
        est.update(0.0, acc[0][:3], gyr[0])
    # A sensor without a sample this frame (a NaN row) is a dropped sample, not a crash.
    gap = gyr[0].copy()
    gap[3] = np.nan
    est.update(0.0, acc[0], gap, mag[0])
    assert est.diagnostics()[3]["dropped"] == 1


def test_simulate_and_evaluate(walk):
    rec, truth, body = mmocap.simulate("walk-line", seed=4, noise="mems", duration=20.0)
    assert len(rec) == len(truth) == 2001
    assert body.has_all_mountings()
    res = mmocap.estimate(rec, body)
    m = mmocap.evaluate(res, truth, align="start")
    assert m["samples"] == len(rec)
    assert 0.0 < m["rmse_3d_m"] < 0.5, m
    assert m["distance_m"] > 5.0
    assert m["support_agreement"] > 0.9
    # The same as the CLI's files of the same simulation.
    np.testing.assert_allclose(truth.position, mmocap.read_trajectory(walk + ".truth.csv").position, rtol=0,
                               atol=5.01e-7)
    np.testing.assert_allclose(res.position, mmocap.read_trajectory(walk + ".traj.csv").position, rtol=0,
                               atol=5.01e-7)
    with pytest.raises(mmocap.InputError, match="unknown 'moonwalk'"):
        mmocap.simulate("moonwalk")
    # Interval means by default, as the CLI; point samples on request, the same motion and truth.
    rec_p, truth_p, _ = mmocap.simulate("walk-line", seed=4, noise="mems", duration=20.0, sampling="point")
    assert "sampling=mean" in rec.metadata and "sampling=point" in rec_p.metadata
    np.testing.assert_array_equal(truth.position, truth_p.position)
    assert not np.array_equal(rec.acc("pelvis"), rec_p.acc("pelvis"))
    with pytest.raises(mmocap.InputError, match="sampling: expected mean or point"):
        mmocap.simulate("walk-line", sampling="integrating")
    with pytest.raises(mmocap.InputError, match="align: expected none, start or start"):
        mmocap.evaluate(res, truth, align="best")


def test_feet_alone_and_strides_are_what_the_cli_writes(walk, cli, tmp_path):
    # The feet's columns of the walk alone: the CLI's feet estimate and stride table of the same file.
    import csv
    with open(walk + ".csv") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    keep = [i for i, name in enumerate(rows[0]) if name == "time" or name.startswith("foot_")]
    feet_csv = str(tmp_path / "feet.csv")
    with open(feet_csv, "w", newline="") as f:
        csv.writer(f).writerows([[r[i] for i in keep] for r in rows])
    run([cli, "estimate", feet_csv, "-o", str(tmp_path / "feet.traj.csv")])
    run([cli, "gait", feet_csv, "-o", str(tmp_path / "feet.strides.csv")])
    rec = mmocap.read_recording(feet_csv)
    res = mmocap.estimate(rec)
    assert res.feet_only and res.position.shape == (0, 3)
    assert set(res.feet) == {"foot_l", "foot_r"}
    with open(tmp_path / "feet.traj.csv") as f:
        written = list(csv.DictReader(f))
    for side in ("foot_l", "foot_r"):
        p = np.array([[float(r[f"{side}_p{a}"]) for a in "xyz"] for r in written])
        np.testing.assert_allclose(res.feet[side], p, rtol=0, atol=5.01e-7)
    assert np.ptp(res.feet["foot_l"][:, 0]) > 5.0
    g = mmocap.strides(rec)
    with open(tmp_path / "feet.strides.csv") as f:
        table = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    assert len(g["strides"]) == len(table) > 10
    lengths = [s["length_m"] for s in g["strides"]]
    np.testing.assert_allclose(lengths, [float(r["stride_length_m"]) for r in table], rtol=0, atol=5.01e-4)
    assert 0.5 < g["summary"]["stride_length_m"]["mean"] < 2.0


def test_example_estimates_the_real_walk_SharedData(shared_data, tmp_path):
    root = os.environ.get("MMOCAP_SOURCE_DIR") or os.path.join(os.path.dirname(__file__), "..", "..")
    png = tmp_path / "walk.png"
    r = subprocess.run([sys.executable, os.path.join(root, "examples", "python", "estimate_walk.py"),
                        "--data", os.path.join(shared_data, "neura-s02"), "-o", str(png)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert png.stat().st_size > 10000
    rmse = float(r.stdout.split("horizontal RMSE ")[1].split(" m")[0])
    assert rmse < 0.08, r.stdout  # the README's 0.059 m (examples/neura-s02/run.sh)
