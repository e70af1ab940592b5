"""Helpers of the sweep tests: the small sweep, the Dask command line, comparing saved runs. Imported by the tests
and by conftest.py (a module of its own name: with tests of several folders on one command line, ``conftest``
would be whichever folder's came first)."""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
from pathlib import Path

SMALL_SPEC = {"base": {"t_end": 1.0, "dt": 0.003, "brake_moment": 3000},
              "axes": {"backend": ["rigid", "pendulum"], "fill": [0.3, 0.6]}}
"""Four short runs (1 s simulated, 3 ms steps): a frozen and a sloshing liquid at two fills."""
TIMING_METRICS = ("wall_time_s", "python_time_s", "realtime_factor")
"""Metrics that measure the computer, not the run: the only ones allowed to differ between runs."""
STARTUP_TIMEOUT_S = 120   # bounded waits for processes on a shared, loaded machine


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def dask_command(*args) -> list[str]:
    exe = Path(sys.executable).with_name("dask")
    return [str(exe), *args] if exe.exists() else [shutil.which("dask") or "dask", *args]


def _stop(procs) -> None:
    for p in procs:
        if p.poll() is None:
            try:
                os.killpg(p.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
    for p in procs:
        try:
            p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(timeout=15)


def assert_same_runs(a: Path, b: Path, keys) -> None:
    """The saved runs of ``keys`` in sweeps ``a`` and ``b`` are identical: series bit for bit (the
    CSV holds repr() of every float, which round-trips exactly), metrics all equal but the timings."""
    import json

    assert keys
    for key in keys:
        sa, sb = (d / "runs" / key / "series.csv" for d in (a, b))
        assert sa.read_bytes() == sb.read_bytes(), f"{key}: series differ"
        ma, mb = (json.loads((d / "runs" / key / "metrics.json").read_text()) for d in (a, b))
        for m in (ma, mb):
            for t in TIMING_METRICS:
                m.pop(t, None)
        assert ma == mb, f"{key}: metrics differ"
