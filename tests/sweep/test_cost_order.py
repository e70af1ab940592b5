"""Runs on a cluster start longest first: the cost estimate and the order the executor submits in."""

from __future__ import annotations

import pytest

from tanksim.sim.config import SimulationConfig
from tanksim.sweep.cost import run_costs, simulated_time_s
from tanksim.sweep.executor import Job, Outcome, execute, longest_first


def test_longest_first_orders_by_decreasing_cost_and_keeps_ties_in_place():
    jobs = [Job(k, None, cost=c) for k, c in (("a", 1.0), ("b", 5.0), ("c", 1.0), ("d", 9.0), ("e", 5.0))]
    assert [jobs[i].key for i in longest_first(jobs)] == ["d", "b", "e", "a", "c"]


def test_a_finer_grid_and_a_longer_run_cost_more_and_an_unknown_backend_costs_its_simulated_time():
    base = dict(fill_ratio=0.5, t_end_s=10.0)
    configs = {"rigid": SimulationConfig(backend="rigid", **base),
               "vof64": SimulationConfig(backend="vof", backend_options={"grid": "64x28"}, **base),
               "vof96": SimulationConfig(backend="vof", backend_options={"grid": "96x42"}, **base),
               "vof64-long": SimulationConfig(backend="vof", backend_options={"grid": "64x28"}, fill_ratio=0.5,
                                              t_end_s=20.0),
               "unknown": SimulationConfig(backend="no-such-backend", **base)}
    cost = run_costs(configs)
    assert cost["rigid"] == pytest.approx(10.0)         # relative cost 1 times 10 s
    assert cost["unknown"] == pytest.approx(10.0)
    assert cost["vof64"] > 2.0 * cost["rigid"]          # measured 3.4x on 64x28
    assert cost["vof96"] > 2.5 * cost["vof64"]          # measured 3.7x (the estimate: 2.8x)
    assert cost["vof64-long"] == pytest.approx(2.0 * cost["vof64"])
    assert run_costs(configs, {"rigid": 2.0})["rigid"] == pytest.approx(2.0)
    assert simulated_time_s(SimulationConfig(backend="rigid", fill_ratio=0.5, t_end_s=None, max_time_s=7.0)) == 7.0


class _Future:
    def __init__(self, job):
        self.job = job

    def result(self):
        return Outcome(self.job.key, None, None)

    def release(self):
        pass


class _Client:
    """Stands in for a distributed.Client: records what is submitted, with which priority."""

    def __init__(self):
        self.submitted = []

    def submit(self, fn, job, key, pure, priority):
        self.submitted.append((job.key, priority))
        return _Future(job)

    def cancel(self, futures):
        pass


def test_the_executor_submits_the_costliest_first_with_the_highest_priority(monkeypatch):
    import distributed

    monkeypatch.setattr(distributed, "as_completed", lambda futures: list(futures))
    jobs = [Job("short", None, cost=1.0), Job("long", None, cost=30.0), Job("middle", None, cost=4.0)]
    client = _Client()
    done = [o.key for o in execute(jobs, client)]
    assert [k for k, _ in client.submitted] == ["long", "middle", "short"]
    priorities = [p for _, p in client.submitted]
    assert priorities == sorted(priorities, reverse=True) and len(set(priorities)) == 3
    assert sorted(done) == ["long", "middle", "short"]
