"""Fixtures of the sweep tests: a serial reference sweep, a LocalCluster, and a scheduler with
workers started from the ``dask`` command line as separate processes (127.0.0.1 only, free ports,
stopped by process group on teardown whatever happened)."""

from __future__ import annotations

import os
import subprocess

import pytest

from tanksim.sweep.executor import WORKER_ENV

from sweep_support import SMALL_SPEC, STARTUP_TIMEOUT_S, _stop, dask_command, free_port


@pytest.fixture(scope="session")
def serial_small(tmp_path_factory):
    """The small sweep run in this process (no Dask): the reference of the distributed runs."""
    from tanksim.sweep.runner import sweep

    out = tmp_path_factory.mktemp("serial") / "sweep"
    sweep(SMALL_SPEC, out_dir=out, workers=0, progress=False)
    return out


@pytest.fixture(scope="session")
def local_client():
    """A real LocalCluster as ``--workers 2`` starts it: 2 single-threaded worker processes."""
    from tanksim.sweep.executor import dask_client

    with dask_client(workers=2, log=lambda msg: None) as client:
        yield client


@pytest.fixture(scope="session")
def dask_cli_cluster(tmp_path_factory, request):
    """``dask scheduler`` and two ``dask worker`` processes on 127.0.0.1; yields the scheduler address."""
    from distributed import Client

    logs = tmp_path_factory.mktemp("dask-logs")
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = {**os.environ, **WORKER_ENV}
    procs = []
    request.addfinalizer(lambda: _stop(procs))

    def start(name, *args):
        log = open(logs / f"{name}.log", "w")
        procs.append(subprocess.Popen(dask_command(*args), stdout=log, stderr=subprocess.STDOUT, env=env,
                                      start_new_session=True))   # own process group: killed as a whole

    start("scheduler", "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard")
    for i in range(2):
        start(f"worker{i}", "worker", address, "--host", "127.0.0.1", "--nthreads", "1", "--no-nanny",
              "--no-dashboard", "--name", f"w{i}")
    try:
        with Client(address, timeout=f"{STARTUP_TIMEOUT_S}s") as c:
            c.wait_for_workers(2, timeout=STARTUP_TIMEOUT_S)
    except Exception:
        text = "\n".join(f"--- {p.name}\n{p.read_text()[-2000:]}" for p in sorted(logs.iterdir()))
        raise RuntimeError(f"the dask cluster did not start:\n{text}") from None
    return address
