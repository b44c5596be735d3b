"""mmocap.batch: the CLI's per-recording job, here on threads and on a two-worker dask.distributed LocalCluster."""

import csv
import subprocess

import distributed  # Debian python3-distributed (scripts/install-deps.sh)
import pytest

import mmocap

from conftest import run


@pytest.fixture(scope="module")
def recordings(cli, tmp_path_factory):
    d = tmp_path_factory.mktemp("batch")
    paths = []
    for seed in (1, 2, 3):
        prefix = str(d / f"walk{seed}")
        run([cli, "simulate", "walk-line", "-o", prefix, "--seed", str(seed), "--duration", "8"])
        paths.append(prefix + ".csv")
    bad = d / "broken.csv"
    bad.write_text("time,pelvis_acc_x\n0,oops\n")
    (d / "broken.body.json").write_text((d / "walk1.body.json").read_text())
    paths.append(str(bad))
    return d, paths


def test_batch_here_is_the_cli_summary_and_reports_failures(recordings, cli):
    d, paths = recordings
    rows = mmocap.batch(paths, out_dir=str(d / "here"), threads=2)
    assert [r["name"] for r in rows] == ["walk1", "walk2", "walk3", "broken"]
    assert [r["ok"] for r in rows] == [True, True, True, False]
    assert "broken.csv" in rows[3]["error"]
    for r in rows[:3]:
        assert r["samples"] == 801
        assert r["distance_m"] > 1.0  # 8 s, after a still start
        assert 0.0 < r["rmse_horizontal_m"] < 0.3
        assert (d / "here" / (r["name"] + ".traj.csv")).exists()
    # The CLI's summary of the same recordings (it exits 1: one failed) has the same numbers (to its 3 and 4 decimals).
    assert subprocess.run([cli, "batch", *paths, "-o", str(d / "cli")], capture_output=True).returncode == 1
    with open(d / "cli" / "summary.csv") as f:
        table = list(csv.DictReader(f))
    assert [t["name"] for t in table] == [r["name"] for r in rows]
    for t, r in zip(table[:3], rows[:3]):
        assert float(t["distance_m"]) == pytest.approx(r["distance_m"], abs=5e-4)
        assert float(t["rmse_horizontal_m"]) == pytest.approx(r["rmse_horizontal_m"], abs=5e-5)
    assert mmocap.batch_job(paths[0]) == dict(rows[0])
    # Its summary.csv is the CLI's, byte for byte.
    assert (d / "here" / "summary.csv").read_bytes() == (d / "cli" / "summary.csv").read_bytes()


def test_batch_refuses_an_existing_summary_before_any_work(recordings):
    d, paths = recordings
    out = d / "again"
    out.mkdir()
    (out / "summary.csv").write_text("keep me\n")
    with pytest.raises(mmocap.InputError, match="summary.csv"):
        mmocap.batch(paths[:1], out_dir=str(out))
    assert (out / "summary.csv").read_text() == "keep me\n"
    assert not (out / "walk1.traj.csv").exists()
    rows = mmocap.batch(paths[:1], out_dir=str(out), force=True)
    with open(out / "summary.csv") as f:
        table = list(csv.DictReader(f))
    assert [(t["name"], t["status"], t["samples"]) for t in table] == [("walk1", "ok", "801")]
    assert rows[0]["ok"]


def test_batch_on_a_two_worker_local_cluster_is_the_same(recordings):
    d, paths = recordings
    here = mmocap.batch(paths)
    # Threads in this process (processes=False): the workers import the same mmocap, and start in well under a
    # second.
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            assert len(client.scheduler_info()["workers"]) == 2
            there = mmocap.batch(paths, client=client, out_dir=str(d / "dask"))
    assert there == here
    # The rows come back from the workers as dicts; the summary written from them is the threads' one.
    mmocap.batch(paths, out_dir=str(d / "threads"))
    assert (d / "dask" / "summary.csv").read_bytes() == (d / "threads" / "summary.csv").read_bytes()
