"""The reference case of tests/report and how it is run: imported by the tests and by conftest.py (a module of
its own name, so that tests of several folders on one command line import the right one)."""

from __future__ import annotations

from tanksim.report.studies import QUICK_GRID, Case
from tanksim.sim.simulation import Simulation

SETTLE_S = 12.0
VOF_GRID = QUICK_GRID


def braking_case(backend, moment_Nm=5000.0, fill_ratio=0.5, settle_s=SETTLE_S, dt_s=3e-3, vehicle="semitrailer"):
    options = (("grid", VOF_GRID),) if backend == "vof" else ()
    return Case(vehicle, backend, float(moment_Nm), float(fill_ratio), float(dt_s), float(settle_s), options)


def run_case(case):
    sim = Simulation(case.config())
    return sim, sim.run()
