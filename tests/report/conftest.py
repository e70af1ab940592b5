"""Shared coupled runs of tests/report: the tractor-semitrailer stopping from 20 m/s with
5000 N m per wheel, tank 1/2 full of water, dt = 3 ms (the studies' step), run 12 s past
standstill so that the free slosh can be measured. Built once per session (vof on the coarse
grid of ``tanksim paper --quick``: ~5-10 s of wall time; pendulum and rigid ~1-2 s each)."""

from __future__ import annotations

import pytest

from report_cases import braking_case, run_case


@pytest.fixture(scope="session")
def reference_runs():
    """backend -> (Simulation, RunResult) of the reference stop."""
    return {b: run_case(braking_case(b)) for b in ("vof", "pendulum", "rigid")}
