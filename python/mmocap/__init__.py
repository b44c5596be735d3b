"""mmocap: where a person went from seven IMUs on the lower body (pelvis, thighs, shanks, feet).

The C++ library's Python face (numpy arrays in and out; SI units, frames as in docs/CONVENTIONS.md):

    import mmocap
    rec = mmocap.read_recording("walk.csv")       # any supported format (an Xsens MT folder: sensors=...)
    body = mmocap.read_body("walk.body.json")
    res = mmocap.estimate(rec, body)               # method="zupt" (default), "paper" or "int"
    res.time, res.position                         # (N,), (N, 3): the root in W, m: what `mmocap estimate` writes
    res.phases, res.support, res.orientations      # labels per sample; q_WB per segment, (N, 4) w x y z

Also: read_trajectory (truths), evaluate, simulate, strides (gait parameters), StreamingEstimator (frame by
frame), parameters. Bad input or parameters raise mmocap.InputError (a ValueError) naming the file, the line or
the parameter.
"""

from ._mmocap import (  # noqa: F401  (the extension module, python/bindings.cpp)
    SEGMENTS,
    Body,
    Estimate,
    InputError,
    Recording,
    StreamingEstimator,
    Trajectory,
    __version__,
    estimate,
    evaluate,
    parameters,
    read_body,
    read_recording,
    read_trajectory,
    simulate,
    strides,
)
import os

from . import _mmocap


def batch_job(recording, body=None, out_dir=None, method="zupt", params=None, force=False):
    """One recording's job, exactly as `mmocap batch` runs it (report/batch.hpp): read the recording, estimate it as
    `mmocap estimate` does (the body file is `body`, else NAME.body.json beside NAME.csv), write
    OUT_DIR/NAME.traj.csv when out_dir is given (never over an existing file unless force), evaluate against
    NAME.truth.csv beside the recording where it exists. Never raises for a bad recording: returns its summary row
    as a dict (name, ok, error, samples, duration_s, distance_m, rmse_horizontal_m, rmse_3d_m, end_error_m,
    warnings; metres and seconds, None where there is no truth). out_dir is made if missing."""
    if out_dir:
        os.makedirs(out_dir, exist_ok=True)
    return _mmocap._run_batch([str(recording)], str(body or ""), str(out_dir or ""), method, dict(params or {}),
                              bool(force), 1)[0]


def batch(paths, client=None, body=None, out_dir=None, method="zupt", params=None, force=False, threads=0):
    """batch_job() for every path: without client here on `threads` threads (0: one per core, the GIL released),
    with client (a dask.distributed.Client) on its workers, which must be able to `import mmocap` and read the
    paths (and write out_dir). Returns the rows (dicts) in the order of paths; a failed recording is a row with ok
    False and its error, and the others go on. With out_dir (made if missing) it also writes OUT_DIR/summary.csv,
    the file `mmocap batch` writes; an existing summary.csv is refused before any work unless force."""
    paths = [str(p) for p in paths]
    summary = os.path.join(out_dir, "summary.csv") if out_dir else None
    if summary:
        _mmocap._check_can_write(summary, bool(force))
        os.makedirs(out_dir, exist_ok=True)
    if client is None:
        rows = _mmocap._run_batch(paths, str(body or ""), str(out_dir or ""), method, dict(params or {}),
                                  bool(force), int(threads))
    else:
        futures = client.map(batch_job, paths, pure=False, body=body, out_dir=out_dir, method=method, params=params,
                             force=force)
        rows = client.gather(futures)
    if summary:
        _mmocap._write_summary(rows, summary, bool(force))
    return rows
