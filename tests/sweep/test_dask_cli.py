"""``tanksim sweep --scheduler`` against a scheduler and workers started with the ``dask`` command
line; a sweep interrupted (SIGINT to the client) and resumed runs only the missing cases."""

from __future__ import annotations

import csv
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from sweep_support import SMALL_SPEC, STARTUP_TIMEOUT_S, assert_same_runs

from tanksim.cli.main import main

ROOT = Path(__file__).resolve().parents[2]


def write_spec(path: Path, spec: dict) -> Path:
    lines = []
    for section, table in spec.items():
        lines.append(f"[{section}]")
        lines += [f"{k} = {v!r}".replace("'", '"') for k, v in table.items()]
    path.write_text("\n".join(lines) + "\n")
    return path


def keys_of(out: Path) -> list[str]:
    if not (out / "results.csv").is_file():
        return []
    with open(out / "results.csv", newline="") as f:
        return [r["key"] for r in csv.DictReader(f)]


def test_sweep_on_a_cluster_started_from_the_command_line(dask_cli_cluster, serial_small, tmp_path, capsys):
    spec = write_spec(tmp_path / "spec.toml", SMALL_SPEC)
    out = tmp_path / "sweep"
    assert main(["sweep", str(spec), "--out", str(out), "--scheduler", dask_cli_cluster, "--no-progress"]) == 0
    assert f"connected to {dask_cli_cluster} (2 workers" in capsys.readouterr().err
    assert keys_of(out) == keys_of(serial_small)
    assert_same_runs(serial_small, out, keys_of(out))


RESUME_SPEC = {"base": {"t_end": 12.0, "dt": 0.003},
               "axes": {"backend": ["rigid", "pendulum"], "fill": [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]}}
"""Fourteen cases of 12 s simulated each (about 1 s of wall time each since the fused vehicle step): the
interrupt lands while cases remain even if this test's process is starved for several seconds between
seeing the first result and sending it (with eight, a starved run once saw all of them finish first)."""
N_RESUME = 14


def run_cli(*args, **kw):
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    return subprocess.Popen([sys.executable, "-m", "tanksim.cli.main", "sweep", *args, "--no-progress"], cwd=ROOT,
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


@pytest.mark.parametrize("signum", [signal.SIGINT], ids=["SIGINT"])
def test_interrupted_sweep_resumes_with_only_the_missing_cases(dask_cli_cluster, tmp_path, signum):
    spec = write_spec(tmp_path / "spec.toml", RESUME_SPEC)
    out = tmp_path / "sweep"
    args = (str(spec), "--out", str(out), "--scheduler", dask_cli_cluster)
    first = run_cli(*args)
    try:
        deadline = time.monotonic() + STARTUP_TIMEOUT_S   # bounded wait for the first finished case
        while not keys_of(out) and first.poll() is None and time.monotonic() < deadline:
            time.sleep(0.02)
        first.send_signal(signum)
        _, err = first.communicate(timeout=60)
    finally:
        if first.poll() is None:
            first.kill()
            first.wait(timeout=15)
    assert first.returncode == 130, err
    done = keys_of(out)
    assert 0 < len(done) < N_RESUME, f"the interrupt should land mid-sweep: {len(done)} of {N_RESUME} done\n{err}"
    stamps = {k: (out / "runs" / k / "series.csv").stat().st_mtime_ns for k in done}

    second = run_cli(*args, "--resume")
    _, err = second.communicate(timeout=300)
    assert second.returncode == 0, err
    assert f"{len(done)} of {N_RESUME} case(s) already done, {N_RESUME - len(done)} to run" in err
    assert len(re.findall(r"^\[\d+/\d+\] ", err, flags=re.M)) == N_RESUME - len(done)
    keys = keys_of(out)
    assert len(keys) == N_RESUME and len(set(keys)) == N_RESUME
    assert all((out / "runs" / k / "series.csv").stat().st_mtime_ns == t for k, t in stamps.items())
