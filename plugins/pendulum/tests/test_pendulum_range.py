"""The pendulum model's range: where a liquid can move its mass centre (piled against the wall), in closed
form; past it the time is recorded; a mass centre outside the compartment stops the run with a named error
instead of loads that mean nothing."""

import math

import numpy as np
import pytest
from tanksim.fluid import LIQUID_PRESETS, FluidBackendError, TankGeometry, TankMotion
from tanksim.tank import CircularShape
from tanksim.tank.sections import CircularSection

from tanksim_pendulum import PendulumBackend
from tanksim_pendulum.backend import _reach_m

WATER = LIQUID_PRESETS["water"]
G = 9.81


def braking(ax, t=0.0):
    return TankMotion(time_s=t, acceleration_mps2=np.array([ax, 0.0, 0.0]), gravity_mps2=np.array([0.0, 0.0, -G]))


def test_reach_closed_forms():
    box = TankGeometry(11.7, 2.2, 1.55)
    b = PendulumBackend(box, WATER, 0.5)
    # the liquid of a box piled against an end wall: the front half full, its centre (1 - f) L / 2 ahead
    assert _reach_m(box, "x", b.modes["x"]) == pytest.approx(0.25 * 11.7, rel=1e-12)
    assert _reach_m(box, "y", b.modes["y"]) == pytest.approx(0.25 * 2.2, rel=1e-9)
    # a half-full circle with its surface vertical: a half disc, centroid 4 R / (3 pi) from the centre
    circle = CircularShape(CircularSection(2.0), 8.0)
    c = PendulumBackend(circle, WATER, 0.5)
    assert _reach_m(circle, "y", c.modes["y"]) == pytest.approx(4.0 / (3.0 * math.pi), rel=1e-9)


def test_a_long_shallow_liquid_braked_hard_leaves_the_range_and_stops_named():
    # tanker-5axle's 11.7 m box half full: its first pendulum is 18 m long; a 1 g stop swings the liquid's
    # mass centre past the 2.9 m it can reach (recorded), then past the 5.85 m end wall (error)
    b = PendulumBackend(TankGeometry(11.7, 2.2, 1.55), WATER, 0.5)
    b.initialize(braking(0.0))
    with pytest.raises(FluidBackendError) as exc:
        for k in range(1, 2000):
            b.advance(braking(-G, 0.01 * k), 0.01)
    assert "left the model's range" in str(exc.value) and "5.85 m half-extent" in str(exc.value)
    assert 0.0 < b.range_exceeded_s < exc.value.time_s


def test_moderate_braking_stays_in_range():
    # the paper's 4 m box half full under 0.3 g held: the first pendulum swings to twice the quasi-static
    # shift L^2 tan(theta) / (12 h) ~ 0.46 m, within the 1 m the liquid can reach
    b = PendulumBackend(TankGeometry(4.0, 1.52, 1.76), WATER, 0.5)
    b.initialize(braking(0.0))
    for k in range(1, 600):
        b.advance(braking(-0.3 * G, 0.01 * k), 0.01)
    assert b.range_exceeded_s is None and "range_exceeded_s" not in b.diagnostics()


def test_a_load_over_ten_weights_stops_the_run_named():
    # 15 g of apparent gravity straight down (the pendulums stay hanging, nothing leaves the range): the load,
    # 15 weights, is past any road manoeuvre; 9 g is not stopped
    b = PendulumBackend(TankGeometry(4.0, 1.52, 1.76), WATER, 0.5)
    b.initialize(braking(0.0))
    heave = TankMotion(time_s=0.01, acceleration_mps2=np.array([0.0, 0.0, 8.0 * G]),
                       gravity_mps2=np.array([0.0, 0.0, -G]))
    loads = b.advance(heave, 0.01)
    assert np.linalg.norm(loads.force_N) == pytest.approx(9.0 * G * b.liquid_mass_kg, rel=1e-9)
    with pytest.raises(FluidBackendError, match="over 10 times its weight, at t = 0.030 s") as exc:
        b.advance(TankMotion(time_s=0.02, acceleration_mps2=np.array([0.0, 0.0, 14.0 * G]),
                             gravity_mps2=np.array([0.0, 0.0, -G])), 0.01)
    assert "range" not in str(exc.value)   # it never left the range


def test_the_coupled_tanker_braked_past_the_models_range_stops_with_a_named_error():
    """tanker-5axle half full of water, 12000 N m per wheel: the coupled run goes unstable about 0.25 s after
    the slosh leaves the model's range (measured 1.31 s, the error at 1.56 s); it stops with the pendulum's
    error, not the solver's, and keeps the run up to then."""
    from tanksim.errors import SimulationError
    from tanksim.sim.manoeuvre import Manoeuvre
    from tanksim.sim.simulation import Simulation, SimulationConfig

    cfg = SimulationConfig(vehicle="tanker-5axle", backend="pendulum", fill_ratio=0.5, dt_s=3e-3,
                           manoeuvre=Manoeuvre.straight_braking(12000.0, 0.5), max_time_s=5.0)
    with pytest.raises(SimulationError) as exc:
        Simulation(cfg).run()
    text = str(exc.value)
    assert "over 10 times its weight" in text and "left the linear model's range at t = 1.3" in text, text
    assert exc.value.result is not None and exc.value.result["t_s"][-1] > 1.4
