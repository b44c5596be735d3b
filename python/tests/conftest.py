"""Shared fixtures: the built command line (MMOCAP_CLI, set by ctest), one simulated walk written by it, and the
shared real data (tests that use it say SharedData in their names)."""

import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("MMOCAP_CLI")
    assert path and os.path.exists(path), "MMOCAP_CLI must name the built mmocap program (ctest sets it)"
    return path


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, " ".join(cmd) + "\n" + r.stdout + r.stderr
    return r


@pytest.fixture(scope="session")
def walk(cli, tmp_path_factory):
    """A 20 s simulated walk (mems noise, seed 4) and the CLI's own estimate of it: the files' prefix."""
    prefix = str(tmp_path_factory.mktemp("walk") / "walk")
    run([cli, "simulate", "walk-line", "-o", prefix, "--seed", "4", "--noise", "mems", "--duration", "20"])
    run([cli, "estimate", prefix + ".csv", "--body", prefix + ".body.json", "-o", prefix + ".traj.csv",
         "--orientations"])
    return prefix


@pytest.fixture(scope="session")
def shared_data():
    """../shared/data: MMOCAP_SHARED_DATA where set (then it must exist: a missing folder fails, not skips),
    else the default beside the source tree (skipped where it is not there)."""
    path = os.environ.get("MMOCAP_SHARED_DATA")
    if path:
        assert os.path.isdir(path), f"MMOCAP_SHARED_DATA={path}: no such folder (the shared data are missing)"
        return path
    path = os.environ.get("MMOCAP_DEFAULT_SHARED_DATA", "")
    if not os.path.isdir(path):
        pytest.skip(f"no shared data at '{path}' (set MMOCAP_SHARED_DATA to require them)")
    return path
