"""Running independent cases: in this process, or on Dask workers (a local cluster or an existing one).

A :class:`Job` is one case (its key and :class:`~tanksim.sim.config.SimulationConfig`, optionally a
recording); :func:`run_job` runs it and always returns an :class:`Outcome` (a failed run carries its
message and any result up to then), so one bad case never stops the others. :func:`execute` yields
the outcomes as they finish; :func:`dask_client` gives the client to run on.

Each case is deterministic and independent of the others, so where it runs does not change its
numbers (``tests/sweep`` compares worker results with serial runs bit for bit). The results travel
back to the client, which writes them: workers need no shared file system (recordings excepted: a
worker writes its ``.rrd`` at the path given, on its own machine).
"""

from __future__ import annotations

import math
import os
import sys
import time
import uuid
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Iterable, Iterator

from ..errors import InputError, SimulationError, Terminated

WORKER_ENV = {"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
"""Environment of local worker processes: one thread each for numba and BLAS, so that one
single-threaded worker per core does not oversubscribe the cores."""

WORKER_DASK_CONFIG = {
    "distributed.worker.profile.enabled": False,            # default on: samples the task's stack every 10 ms
    "distributed.admin.tick.interval": "1s",                # default 20 ms (the event loop's watchdog)
    "distributed.worker.memory.monitor-interval": "1s",     # default 100 ms
    "distributed.admin.system-monitor.interval": "2s",      # default 500 ms
}
"""Dask settings of the local cluster's processes: fewer wake-ups of a worker's event loop. Each
wake-up takes the GIL from the running case (a thread switch, and the case's caches evicted): with
Dask's defaults a 64x28 vof run made about 750 thread switches and took 1.15-1.25x its time in a
plain process; with these, about 55 and the plain process's time (``benchmarks/bench_paper.py
--compare-dask-config`` compares). The cost: no statistical profile in the dashboard, memory limits
checked once a second."""


@dataclass(frozen=True)
class Job:
    """One case to run: ``key``, ``config`` (a SimulationConfig); ``rrd_path``: write a recording
    there at ``rrd_rate_hz`` frames per simulated second (needs a recorder plugin); ``cost``: a rough
    estimate of its wall time in any unit (:func:`tanksim.sweep.cost.run_costs`), which orders the runs
    on a cluster."""

    key: str
    config: object
    rrd_path: str | None = None
    rrd_rate_hz: float = 25.0
    cost: float = 1.0


@dataclass
class Outcome:
    """How a job ended: ``result`` (a RunResult, None if the run did not start or was lost),
    ``error`` (None: it finished), ``wall_s`` (time the job took where it ran) [s]."""

    key: str
    result: object | None
    error: str | None
    wall_s: float = math.nan

    @property
    def ok(self) -> bool:
        return self.error is None


def run_job(job: Job, pm=None, progress=None) -> Outcome:
    """Run ``job`` (``pm``: plugin manager, default the installed plugins; ``progress``: passed to
    ``Simulation.run``). A failed run becomes the outcome's ``error``; a termination request
    (SIGTERM to a serial command) is re-raised, as are KeyboardInterrupt and SystemExit."""
    from ..sim.simulation import Simulation

    t0 = time.perf_counter()
    try:
        sim = Simulation(job.config, plugin_manager=pm)
        observers = []
        if job.rrd_path:
            from ..plugins.recording import make_recorder

            os.makedirs(os.path.dirname(os.path.abspath(job.rrd_path)), exist_ok=True)
            observers = [make_recorder(sim.pm, job.rrd_path, job.rrd_rate_hz, job.config.as_dict())]
        result = sim.run(progress=progress, observers=observers)
        return Outcome(job.key, result, None, time.perf_counter() - t0)
    except SimulationError as exc:   # blow-up or terminated run: keeps the result up to then
        return Outcome(job.key, exc.result, str(exc), time.perf_counter() - t0)
    except Terminated:
        raise
    except Exception as exc:         # a case that cannot run (bad combination): recorded, the sweep goes on
        return Outcome(job.key, None, f"{type(exc).__name__}: {exc}", time.perf_counter() - t0)


def execute(jobs: Iterable[Job], client=None, pm=None, progress_for=None, on_submit=None) -> Iterator[Outcome]:
    """Run ``jobs`` and yield their outcomes as they finish. ``client``: a ``distributed.Client``
    (None: one after the other in this process, in the order given, with ``pm`` and
    ``progress_for(job)`` -> the run's progress object). On a cluster the costliest jobs start
    first (their ``cost``; equal costs in the order given): longest-processing-time-first, so that
    no long run starts while the others are nearly done and the workers idle to the end.
    ``on_submit(n)``: called with the number of jobs handed to the cluster. Jobs not finished when
    the caller stops iterating (or is interrupted) are cancelled."""
    jobs = list(jobs)
    if client is None:
        for job in jobs:
            yield run_job(job, pm=pm, progress=progress_for(job) if progress_for else None)
        return
    from distributed import as_completed

    token = uuid.uuid4().hex[:8]
    order = longest_first(jobs)
    # a higher priority starts first; submitting in that order too keeps it on any scheduler
    futures = {client.submit(run_job, jobs[i], key=f"tanksim-case-{token}-{i}", pure=False,
                             priority=len(order) - rank): jobs[i].key
               for rank, i in enumerate(order)}
    if on_submit is not None:
        on_submit(len(futures))
    try:
        for future in as_completed(futures):
            key = futures.pop(future)
            try:
                outcome = future.result()
            except Exception as exc:   # the task itself was lost (e.g. its worker died)
                outcome = Outcome(key, None, f"{type(exc).__name__}: {exc}")
            future.release()           # the result lives on in the caller, not in cluster memory
            yield outcome
    finally:
        if futures:
            client.cancel(list(futures))


def longest_first(jobs) -> list[int]:
    """Indices of ``jobs`` by decreasing ``cost`` (a stable order: equal costs keep their places)."""
    return sorted(range(len(jobs)), key=lambda i: -float(jobs[i].cost))


def cluster_threads(client) -> int:
    """Task slots of ``client``'s cluster (threads over all workers; 1 without a client)."""
    if client is None:
        return 1
    return max(1, sum(client.nthreads().values()))


@contextmanager
def dask_client(client=None, workers: int | None = None, scheduler: str | None = None, log=None):
    """The client to run on: ``client`` as given; else ``scheduler`` (an address: connect to that
    cluster, start nothing); else ``workers`` == 0: None (run in this process); else a local cluster
    of ``workers`` (default: one per core) single-threaded worker processes, closed on exit.
    ``log(msg)``: where the dashboard link goes (default stderr)."""
    log = log or (lambda msg: print(msg, file=sys.stderr))
    if client is not None:
        yield client
        return
    if scheduler and workers is not None:
        raise InputError("give --scheduler (an existing cluster) or --workers (a local one), not both")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 0):
        raise InputError(f"--workers = {workers!r} is not allowed: must be a whole number >= 0 "
                         "(0: run in this process)")
    if not scheduler and workers == 0:
        yield None
        return
    from distributed import Client

    if scheduler:
        with Client(scheduler, timeout="30s") as c:
            log(f"sweep: connected to {scheduler} ({len(c.nthreads())} workers, {cluster_threads(c)} threads)")
            yield c
        return
    import dask
    from distributed import LocalCluster

    n = workers or os.cpu_count() or 1
    bokeh = _has_bokeh()
    dashboard = "127.0.0.1:8787" if bokeh else "127.0.0.1:0"   # loopback only (8787 taken: Dask picks a free port)
    with dask.config.set(WORKER_DASK_CONFIG):   # the nannies hand the workers the config of their start
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1", env=WORKER_ENV,
                               dashboard_address=dashboard)
    with cluster, Client(cluster) as c:
        link = c.dashboard_link if bokeh else "not available (pip install bokeh for the Dask dashboard)"
        log(f"sweep: local cluster of {n} worker process(es); dashboard: {link}")
        yield c


def _has_bokeh() -> bool:
    try:
        import bokeh  # noqa: F401
    except ImportError:
        return False
    return True
