"""``tanksim paper``'s runner on Dask workers gives every case bit for bit what the serial runner gives."""

from __future__ import annotations

from sweep_support import assert_same_runs

from tanksim.plugins import get_plugin_manager
from tanksim.report.backends import BackendTraits
from tanksim.report.paper import PaperRun, _run_cases
from tanksim.report.studies import build_plan, unique_runs
from tanksim.sweep.executor import Job


def quick_cases(n_per_backend=1):
    """The quick plan's shortest 3 ms case per backend (rigid, pendulum): its unique runs with their configs."""
    pm = get_plugin_manager()
    traits = BackendTraits(pm)
    plan = build_plan(["pendulum", "rigid"], quick=True, traits=traits)
    runs = unique_runs(plan)
    chosen = {}
    for backend in ("rigid", "pendulum"):
        keys = sorted((k for k, c in runs.items() if c.backend == backend and c.vehicle == "semitrailer"
                       and c.dt_s == 3e-3), key=lambda k: (-runs[k].moment_Nm, runs[k].settle_s))[:n_per_backend]
        chosen.update({k: runs[k] for k in keys})
    return plan, chosen, traits, pm


def run_paper_cases(out, client):
    plan, runs, traits, pm = quick_cases()
    pr = PaperRun(plan, ["pendulum", "rigid"], True, "32x14", 0.003, traits=traits)
    jobs = [Job(k, c.config()) for k, c in runs.items()]
    _run_cases(pr, runs, jobs, {k: 1.0 for k in runs}, out, pm, None, lambda msg: None, client=client)
    return pr


def test_paper_cases_on_workers_equal_serial_runs(local_client, tmp_path):
    serial = run_paper_cases(tmp_path / "serial", None)
    workers = run_paper_cases(tmp_path / "workers", local_client)
    keys = list(serial.results)
    assert len(keys) == 2 and not serial.failures and not workers.failures
    assert set(workers.results) == set(keys)
    assert_same_runs(tmp_path / "serial", tmp_path / "workers", keys)
    for k in keys:   # the report's own metrics (slosh fits etc.) too
        a, b = ({n: v for n, v in pr.metrics[k].items() if n not in ("wall_time_s", "python_time_s",
                                                                       "realtime_factor")}
                for pr in (serial, workers))
        assert a == b
