"""The wheel kernel's implicit spin step solves its backward-Euler equation to its tolerance, braked
or not, and an unbraked turning wheel (whose stick test the kernel skips) gets exactly what the
stick test would have given.

For a slipping braked wheel the kernel's end-of-step spin w must be the root of

    g(w) = m (w - w0) - T(w) - T_b,   m = I_w / dt,   T(w) = -r Fx(kappa(w)) + (1 - hold) My,
    kappa(w) = (w r - vx) / vfloor(vx),   T_b = -M_b (the brake against the forward spin),

with the wheel's load, speed and slip angle of the step (the kernel's own outputs Fz, vx, alpha);
T_b = 0 for an unbraked wheel.
The reference root comes from plain bisection on g with the model's force kernel, independent of
the kernel's chord Newton. The kernel stops after a correction below 1e-11 max(1, |w|);
its chord slope keeps the contraction well below 1/2 (dg >= m), so its error is below 2e-11
max(1, |w|): the tests allow 1e-9 relative (50x margin), far below any physical effect of the
spin (a 1e-9 relative slip change moves Fx by about 1e-9 of the peak).
"""

from __future__ import annotations

import numpy as np
import pytest

from tanksim.sim.manoeuvre import Manoeuvre
from tanksim.sim.simulation import Simulation, SimulationConfig
from tanksim.vehicle.tires import MagicFormulaTire
from tanksim.vehicle.tires.slip import vfloor
from tanksim.vehicle.wheels import ALPHA, BRAKE, BRAKE_CMD, FX, FY, FZ, KAPPA, MY, OMEGA, VX, wheel_step_kernel_for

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

        def g(w, Fz=Fz, vx=vx, alpha=alpha, r=r, nt=nt, m=m, d=d, w_start=w0[i], b=brake[i]):
            Fx, _, My = force(p, Fz / nt, (w * r - vx) / d, alpha, vx)
            return m * (w - w_start) - (-r * nt * Fx + nt * My) + b
        out.append(bisect_root(g, 0.0, 2.0 * w0[i]))
    return np.array(out)


def step_from(sim, start, brake=None):
    """One wheel step from the state ``start`` (its brake commands, or ``brake``); the new spins."""
    wh = sim.wheels
    wh.state[:] = start
    if brake is not None:
        wh.brake[:] = brake
    wh.advance_predicted(sim._axle_rot, 0.0, DT, False)
    return wh.omega.copy()


@pytest.mark.parametrize("brake_Nm", [None, 0.0], ids=["braked", "unbraked"])
def test_spin_step_is_the_backward_euler_root(braking, brake_Nm):
    sim = braking
    wh = sim.wheels
    sim._read_step(DT)
    start = wh.state.copy()
    w = step_from(sim, start, brake_Nm)
    brake = wh.brake.copy()
    assert np.all(np.abs(wh.out[BRAKE]) == brake)   # every wheel slips: the brake's full torque
    ref = reference_spins(sim, start[OMEGA], brake)
    if brake_Nm is None:
        assert np.all(brake > 0.0) and np.all(w < start[OMEGA])   # braking: the wheels slow down
    np.testing.assert_allclose(w, ref, rtol=REL_TOL, atol=0.0)
    wh.state[:] = start


def test_unbraked_wheel_skips_the_stick_test_exactly(braking):
    """A brake of 1e-300 N m makes the kernel run its stick test, and changes nothing else (it vanishes
    against the torques of order 1e3 N m): every output must be the same to the last bit."""
    sim = braking
    wh = sim.wheels
    sim._read_step(DT)
    start = wh.state.copy()
    results = []
    for brake in (0.0, 1e-300):
        step_from(sim, start, brake)
        results.append((wh.state.copy(), wh.out.copy(), wh.axle_loads.copy()))
    (s0, o0, a0), (s1, o1, a1) = results
    assert np.all(s0[OMEGA] > 0.0)
    rows = [r for r in range(o0.shape[0]) if r != BRAKE]
    assert np.array_equal(o0[rows], o1[rows]) and np.array_equal(a0, a1)
    s0[BRAKE_CMD] = s1[BRAKE_CMD]
    assert np.array_equal(s0, s1)
    assert np.all(o0[FX] != 0.0)
    wh.state[:] = start


class PlainMagicFormula(MagicFormulaTire):
    """The pac2002 tire without its split force kernel: the wheel step calls force_kernel each time."""

    prepare_kernel = None
    prepared_force_kernel = None
    prepared_longitudinal_kernel = None
    prepared_lateral_kernel = None


class WholePreparedMagicFormula(MagicFormulaTire):
    """The pac2002 tire with its prepared force kernel but not its halves (Fx and My alone, Fy alone):
    the spin solve takes them from the whole prepared kernel."""

    prepared_longitudinal_kernel = None
    prepared_lateral_kernel = None


@pytest.mark.parametrize("other", [PlainMagicFormula, WholePreparedMagicFormula], ids=["plain", "whole-prepared"])
@pytest.mark.parametrize("brake_Nm", [None, 0.0], ids=["braked", "unbraked"])
def test_split_force_kernel_gives_the_plain_kernels_numbers(braking, brake_Nm, other):
    """The wheel step with the model's split kernels (load, slip angle and speed prepared once per
    wheel; Fx and My alone while the spin solve iterates, Fy once) gives exactly what it gives with
    the plain force kernel at every evaluation, and with the whole prepared kernel."""
    sim = braking
    wh = sim.wheels
    plain = wheel_step_kernel_for(other())
    assert plain is not wheel_step_kernel_for(sim.tire)
    sim._read_step(DT)
    start = wh.state.copy()
    results = []
    for kernel in (wh._step, plain):
        wh.state[:] = start
        if brake_Nm is not None:
            wh.brake[:] = brake_Nm
        kernel(sim.tire.packed_coefficients, wh.pred, sim._axle_rot, wh.const, wh.state, wh.out, wh.axle_loads,
               0.02, 0.0, wh.v_low, DT)
        results.append((wh.state.copy(), wh.out.copy(), wh.axle_loads.copy()))
    for a, b in zip(*results):
        assert np.array_equal(a, b)
    assert np.all(results[0][1][FX] != 0.0)
    wh.state[:] = start


@pytest.mark.parametrize("brake_Nm", [None, 0.0, 1e8], ids=["braked", "unbraked", "held"])
def test_wheel_outputs_are_the_force_kernels_at_the_final_slip(braking, brake_Nm):
    """Fx, Fy and My of the wheel step are the force kernel's at the slip the step ends with (its
    output kappa), the load, slip angle and speed of the step, to the last bit: slipping under the
    brake, rolling free, and held at rest by a brake that can hold it (the stick branch)."""
    sim = braking
    wh = sim.wheels
    force = type(sim.tire).force_kernel
    p = sim.tire.packed_coefficients
    sim._read_step(DT)
    start = wh.state.copy()
    step_from(sim, start, brake_Nm)
    out = wh.out
    if brake_Nm == 1e8:
        assert np.all(wh.omega == 0.0)   # every wheel held
    for i in range(wh.n):
        nt = wh.ntire[i]
        Fx, Fy, My = force(p, out[FZ, i] / nt, out[KAPPA, i], out[ALPHA, i], out[VX, i])
        assert (out[FX, i], out[FY, i], out[MY, i]) == (nt * Fx, nt * Fy, nt * My)
    assert np.all(out[FX] != 0.0) and np.all(out[MY] != 0.0)
    wh.state[:] = start
