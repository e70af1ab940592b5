"""The wheel kernel's implicit spin step solves its backward-Euler equation to its tolerance,
whatever the start value of its Newton iteration.

For a slipping braked wheel the kernel's end-of-step spin w must be the root of

    g(w) = m (w - w0) - T(w) - T_b,   m = I_w / dt,   T(w) = -r Fx(kappa(w)) + (1 - hold) My,
    kappa(w) = (w r - vx) / vfloor(vx),   T_b = -M_b (the brake against the forward spin),

with the wheel's load, speed and slip angle of the step (the kernel's own outputs Fz, vx, alpha).
The reference root comes from plain bisection on g with the model's force kernel, independent of
the kernel's chord Newton. The kernel stops once the correction left is below 1e-11 max(1, |w|);
its chord slope keeps the contraction well below 1/2 (dg >= m), so its error is below 2e-11
max(1, |w|): the tests allow 1e-9 relative (50x margin), far below any physical effect of the
spin (a 1e-9 relative slip change moves Fx by about 1e-9 of the peak).
"""

from __future__ import annotations

import numpy as np
import pytest

from tanksim.sim.manoeuvre import Manoeuvre
from tanksim.sim.simulation import Simulation, SimulationConfig
from tanksim.vehicle.tires.slip import vfloor
from tanksim.vehicle.wheels import ALPHA, BRAKE, DOMEGA, FZ, OMEGA, VX

DT = 1e-3
REL_TOL = 1e-9


@pytest.fixture(scope="module")
def braking():
    """A 3-axle rigid-cargo stop, run to mid-stop (wheels slipping under 5000 N m each)."""
    cfg = SimulationConfig(backend="rigid", fill_ratio=0.5, dt_s=DT, t_end_s=1.5,
                           manoeuvre=Manoeuvre.straight_braking(5000.0, 0.5))
    sim = Simulation(cfg)
    sim.run()
    return sim


def bisect_root(g, lo, hi, n=200):
    glo = g(lo)
    assert glo * g(hi) < 0.0, "the bracket must hold the root"
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        gm = g(mid)
        if gm == 0.0:
            return mid
        if (gm < 0.0) == (glo < 0.0):
            lo, glo = mid, gm
        else:
            hi = mid
    return 0.5 * (lo + hi)


def reference_spins(sim, w0, brake):
    """The backward-Euler spin of every wheel by bisection (see the module docstring)."""
    wh = sim.wheels
    force = type(sim.tire).force_kernel
    p = sim.tire.packed_coefficients
    out = []
    for i in range(wh.n):
        Fz, vx, alpha = wh.out[FZ, i], wh.out[VX, i], wh.out[ALPHA, i]
        r, nt, m = wh.radius[i], wh.ntire[i], wh.inertia[i] / DT
        d = vfloor(vx, wh.v_low)

        def g(w):
            Fx, _, My = force(p, Fz / nt, (w * r - vx) / d, alpha, vx)
            return m * (w - w0[i]) - (-r * nt * Fx + nt * My) + brake[i]
        out.append(bisect_root(g, 0.0, 2.0 * w0[i]))
    return np.array(out)


def step_from(sim, start, domega):
    wh = sim.wheels
    wh.state[:] = start
    wh.state[DOMEGA] = domega
    wh.advance_predicted(sim._axle_rot, 0.0, DT, False)
    return wh.omega.copy()


def test_spin_step_is_the_backward_euler_root(braking):
    sim = braking
    wh = sim.wheels
    sim._read_step(DT)
    start = wh.state.copy()
    w = step_from(sim, start, start[DOMEGA])
    assert np.all(np.abs(wh.out[BRAKE]) == start[2])   # every wheel slips: the brake's full torque
    ref = reference_spins(sim, start[OMEGA], start[2])
    assert np.all(w < start[OMEGA])                      # braking: the wheels slow down
    np.testing.assert_allclose(w, ref, rtol=REL_TOL, atol=0.0)


def test_spin_step_does_not_depend_on_the_start_value(braking):
    """The extrapolated start only saves iterations: no start (the last spin rate) and a poor one
    (10 % above it) give the same spin to the tolerance."""
    sim = braking
    wh = sim.wheels
    sim._read_step(DT)
    start = wh.state.copy()
    w = step_from(sim, start, start[DOMEGA])
    for domega in (np.zeros(wh.n), 0.1 * start[OMEGA]):
        np.testing.assert_allclose(step_from(sim, start, domega), w, rtol=REL_TOL, atol=0.0)
    wh.state[:] = start
