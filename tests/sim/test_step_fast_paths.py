"""The coupled step's shortcuts give exactly what the general path gives.

Two shortcuts skip Python work per step: an unmodified OpenLoopDriver's tables are read directly
(the per-wheel brake array rebuilt only when the table's value changes) instead of calling its
``inputs``; the unmodified rigid backend is not called (its loads are its frozen cargo's, which the
step's state kernel has already computed). Each run here is repeated with the shortcut switched off
on the same Simulation before the run (the general path: ``inputs`` and ``backend.advance`` every
step); every series column and metric must agree bit for bit (the same floating-point operations).
"""

from __future__ import annotations

import numpy as np
import pytest

from tanksim.sim.driver import OpenLoopDriver
from tanksim.sim.manoeuvre import Manoeuvre, Profile
from tanksim.sim.simulation import Simulation, SimulationConfig

DT = 2e-3
TIMING = ("wall_time_s", "python_time_s", "realtime_factor")


def config():
    """Braking on a ramp in a turn, some wheels braked less: the brake table's value changes, holds
    and changes again, the steer moves."""
    man = Manoeuvre(brake_Nm=Profile((0.0, 0.4, 0.8, 1.2), (0.0, 0.0, 4000.0, 4000.0)),
                    steer_rad=Profile((0.0, 0.3, 1.5), (0.0, 0.03, 0.03)),
                    braked_wheels=(1.0, 1.0, 0.5, 0.5, 1.0, 1.0))
    return SimulationConfig(backend="rigid", dt_s=DT, t_end_s=1.6, record_interval_s=DT, speed_mps=15.0,
                            manoeuvre=man)


def run(general_driver=False, general_backend=False):
    sim = Simulation(config())
    if general_driver:
        sim._tables = None
    if general_backend:
        sim.fluid._loads_are_frozen = False
    return sim, sim.run()


def assert_same(a, b):
    assert a.series.keys() == b.series.keys()
    for k in a.series:
        assert np.array_equal(a.series[k], b.series[k]), k
    for k in a.metrics:
        if k not in TIMING:
            assert a.metrics[k] == b.metrics[k] or (a.metrics[k] != a.metrics[k] and b.metrics[k] != b.metrics[k]), k


@pytest.fixture(scope="module")
def fast():
    sim, result = run()
    assert isinstance(sim._tables, OpenLoopDriver) and sim.fluid._loads_are_frozen   # both shortcuts taken
    return result


def test_open_loop_table_read_is_the_drivers_inputs(fast):
    sim, general = run(general_driver=True)
    assert sim._tables is None
    assert_same(fast, general)
    s = fast.series   # the table's 4000 N m, and the mask's half of it on the rear axle
    assert s["brake_Nm_front_left"].max() == 4000.0 and s["brake_Nm_rear_left"].max() == 2000.0


def test_rigid_backend_shortcut_is_the_backends_loads(fast):
    _, general = run(general_backend=True)
    assert_same(fast, general)


def test_a_modified_driver_or_backend_takes_the_general_path():
    class Driver(OpenLoopDriver):
        pass
    cfg = config()
    cfg.driver = Driver(cfg.manoeuvre)
    sim = Simulation(cfg)
    assert sim._tables is None
    cfg = config()
    cfg.driver = OpenLoopDriver(cfg.manoeuvre)
    cfg.driver.inputs = cfg.driver.inputs   # an instance attribute shadowing the method
    assert Simulation(cfg)._tables is None
