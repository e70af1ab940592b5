"""Sweeps on a real LocalCluster (2 worker processes): the same numbers as serial runs; failures recorded."""

from __future__ import annotations

import csv

from sweep_support import SMALL_SPEC, assert_same_runs

from tanksim.sweep import run_sweep
from tanksim.sweep.runner import sweep


def rows(out):
    with open(out / "results.csv", newline="") as f:
        return list(csv.DictReader(f))


def test_local_cluster_results_equal_serial_runs(local_client, serial_small, tmp_path):
    out = tmp_path / "sweep"
    frame = run_sweep(SMALL_SPEC, client=local_client, out_dir=out, progress=False)
    keys = [r["key"] for r in rows(serial_small)]
    assert len(keys) == 4 and [r["key"] for r in rows(out)] == keys
    assert list(frame["key"]) == keys and set(frame["status"]) == {"ok"}
    assert_same_runs(serial_small, out, keys)
    # the table's parameters are the spec's, its metrics the run's
    assert list(frame["backend"]) == ["rigid", "rigid", "pendulum", "pendulum"]
    assert list(frame["fill_ratio"]) == [0.3, 0.6, 0.3, 0.6]
    assert (out / "results.parquet").is_file()


def test_a_failing_case_is_recorded_and_the_others_complete(local_client, tmp_path):
    spec = {"base": {"t_end": 0.5, "dt": 0.003},
            "cases": [{"backend": "pendulum", "option": {"modes": 2}},
                      {"backend": "pendulum", "option": {"modes": 0}},    # out of range: fails on the worker
                      {"backend": "rigid", "option": {"modes": 2}},       # an option rigid does not take
                      {"backend": "rigid", "fill": 1.5}]}                 # rejected by run's checks
    table = sweep(spec, client=local_client, out_dir=tmp_path / "s", progress=False)
    by_key = {r["key"]: r for r in rows(tmp_path / "s")}
    assert len(by_key) == 4
    assert [r["status"] for r in by_key.values()] == ["ok", "failed", "failed", "failed"]
    errors = [r["error"] for r in by_key.values()]
    assert errors[0] == ""
    assert "modes" in errors[1] and "not allowed" in errors[1]
    assert "modes" in errors[2]
    assert "fill_ratio = 1.5 is not allowed" in errors[3]
    assert len(table.failed) == 3
    assert (tmp_path / "s" / "runs" / "backend=pendulum,option.modes=2" / "series.csv").is_file()


def _worker_settings(keys):
    import os

    import dask
    import numba

    return {k: dask.config.get(k) for k in keys}, os.environ.get("NUMBA_NUM_THREADS"), numba.config.NUMBA_NUM_THREADS


def test_the_local_workers_run_with_one_thread_and_a_quiet_event_loop(local_client):
    """Every worker of the local cluster has the settings it was started with: one numba thread,
    and Dask's profiler and frequent monitors off (they take the GIL from the running case)."""
    from tanksim.sweep.executor import WORKER_DASK_CONFIG

    got = local_client.run(_worker_settings, list(WORKER_DASK_CONFIG))
    assert len(got) == 2
    for config, env_threads, numba_threads in got.values():
        assert config == WORKER_DASK_CONFIG
        assert env_threads == "1" and numba_threads == 1
