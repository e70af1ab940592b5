"""The three backends on the same coupled stop (5000 N m, 1/2 fill, dt 3 ms; conftest.py):
vof (the paper's method, coarse grid) against the pendulum model, and the rigid backend as
the no-slosh limit. Metrics are computed by the report's own code (tanksim.report.paper)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tanksim.fluid import STANDARD_GRAVITY_MPS2
from tanksim.report.paper import run_metrics
from tanksim.report.slosh_metrics import first_mode_mass_kg, omega_theory_radps

from report_cases import braking_case

pytestmark = pytest.mark.slow


def metrics(runs, backend):
    sim, result = runs[backend]
    assert result.error is None, result.error
    t = sim.config.params.tank
    return run_metrics(braking_case(backend), result, t.length_m, t.height_m, t.width_m,
                       sim.config.liquid_properties().density_kgpm3)


@pytest.fixture(scope="module")
def m(reference_runs):
    return {b: metrics(reference_runs, b) for b in reference_runs}


@pytest.fixture(scope="module")
def cfg(reference_runs):
    """The reference stop's configuration (tank, fill, liquid)."""
    return reference_runs["rigid"][0].config


def test_vof_and_pendulum_stop_alike(m):
    d_v, d_p = m["vof"]["stop_distance_m"], m["pendulum"]["stop_distance_m"]
    # issue 6: within 2 % (measured ~0.02 %: the stop is set by the brake torques, below)
    assert d_v == pytest.approx(d_p, rel=0.02), (d_v, d_p)
    assert m["vof"]["stop_time_s"] == pytest.approx(m["pendulum"]["stop_time_s"], rel=0.02)


def test_vof_and_pendulum_mean_braking_force_alike(m):
    # the time mean of F_Lx while braking is the liquid mass x the mean deceleration (the
    # slosh swings about it): within 3 %
    f_v, f_p = m["vof"]["mean_FLx_braking_N"], m["pendulum"]["mean_FLx_braking_N"]
    assert f_v == pytest.approx(f_p, rel=0.03), (f_v, f_p)
    for b in ("vof", "pendulum", "rigid"):
        expected = m[b]["liquid_mass_kg"] * m[b]["mean_decel_mps2"]
        assert m[b]["mean_FLx_braking_N"] == pytest.approx(expected, rel=0.05), \
            (b, m[b]["mean_FLx_braking_N"], expected)


def test_vof_and_pendulum_ring_at_the_same_frequency_after_standstill(m, cfg):
    f_v, f_p = m["vof"]["slosh_freq_hz"], m["pendulum"]["slosh_freq_hz"]
    assert f_v is not None and f_p is not None
    # issue 6: within 3 % (measured: vof about +1 %, pendulum about -1 % from linear theory:
    # a shallow fill h/a = 0.22 stiffens at large amplitude, the pendulum model softens)
    assert f_v == pytest.approx(f_p, rel=0.03), (f_v, f_p)
    t = cfg.params.tank
    f_theory = omega_theory_radps(t.length_m, cfg.fill_ratio * t.height_m) / (2 * math.pi)
    for f in (f_v, f_p):
        assert f == pytest.approx(f_theory, rel=0.03), (f, f_theory)   # a wrong depth (1/3 fill) is 12 % off


def test_rigid_is_the_no_slosh_limit(m, cfg, reference_runs):
    r, p, v = m["rigid"], m["pendulum"], m["vof"]
    # same mass, same brake torques: the same stop. Sloshing only shifts the stopping point by
    # (liquid / total mass) x the liquid's surge in the tank, ~0.2 x a few dm on ~88 m, i.e.
    # ~0.1 % (measured < 0.1 %); 0.3 % leaves room for the coarse vof grid, while counting the
    # liquid's inertia twice (slosh force on top of a frozen liquid) would be off by about the
    # liquid / total mass, ~20 %
    for b in (p, v):
        assert b["stop_distance_m"] == pytest.approx(r["stop_distance_m"], rel=0.003)
    # no swing: the frozen liquid's force while braking stays at mass x deceleration; the
    # sloshing backends swing by about the first mode's m_1 x deceleration on top of it
    t = cfg.params.tank
    m1a = first_mode_mass_kg(t.length_m, t.width_m, cfg.fill_ratio * t.height_m,
                             cfg.liquid_properties().density_kgpm3) * r["mean_decel_mps2"]
    assert r["slosh_swing_braking_N"] < 0.1 * m1a, (r["slosh_swing_braking_N"], m1a)
    for b in (p, v):
        assert b["slosh_swing_braking_N"] > 0.3 * m1a, (b["slosh_swing_braking_N"], m1a)
        assert b["peak_FLx_N"] > 1.2 * r["peak_FLx_N"]
    # after standstill the rigid cargo only follows the vehicle's rocking on its tires
    # (~2.2 Hz, decaying in a few periods), far above the slosh frequency and far smaller
    assert r["slosh_freq_hz"] > 4 * p["slosh_freq_hz"]
    assert r["slosh_amplitude_N"] < 0.2 * p["slosh_amplitude_N"]
    assert r["slosh_amplitude_N"] < 0.2 * v["slosh_amplitude_N"]
    # the physical bound: a frozen liquid's force is its mass times the tank's acceleration
    sim, res = reference_runs["rigid"]
    assert np.max(np.abs(res["FLx_N"])) < r["liquid_mass_kg"] * STANDARD_GRAVITY_MPS2
