"""The paper's trends (Biglarbegian & Zu 2006, section 5), checked on our model:

* stopping time falls with the brake moment until the tires saturate, then stops falling
  (the paper saw saturation beyond 7000 N m; our dry-road tires saturate at 10-25 kN m);
* after standstill the liquid keeps swinging and its force on the tank decays;
* the liquid's force while braking grows with the fill level from 1/3 to 2/3; the amplitude
  left after standstill obeys the first-mode bound 2 m_1 a instead (it depends on where in
  its swing the liquid is at the stop, so it need not grow with the fill).
"""

from __future__ import annotations

import math

import pytest

from tanksim.report.paper import run_metrics
from tanksim.report.report_md import MIN_DECREMENT
from tanksim.report.slosh_metrics import after_stop_window, first_mode_mass_kg, half_cycle_amplitudes

from report_cases import braking_case, run_case


def metrics_of(case, sim, result):
    t = sim.config.params.tank
    assert result.error is None, result.error
    return run_metrics(case, result, t.length_m, t.height_m, t.width_m, sim.config.liquid_properties().density_kgpm3)


def run_metrics_for(backend, **kw):
    case = braking_case(backend, **kw)
    sim, result = run_case(case)
    return metrics_of(case, sim, result), sim, result


# -- stopping time vs brake moment ----------------------------------------------------

SWEEP_NM = (2000.0, 5000.0, 10000.0, 20000.0, 30000.0, 45000.0)


@pytest.fixture(scope="module")
def sweep():
    return {mo: run_metrics_for("pendulum", moment_Nm=mo, settle_s=0.5)[0] for mo in SWEEP_NM}


@pytest.mark.slow
def test_stop_time_falls_with_moment_until_lockup_then_stops_improving(sweep):
    t = [sweep[mo]["stop_time_s"] for mo in SWEEP_NM]
    d = [sweep[mo]["stop_distance_m"] for mo in SWEEP_NM]
    # below the friction limit (front axle ~10 kN m, rear ~25 kN m): a = 6 M_b / (r M_eff), so
    # doubling the moment nearly halves the stop time
    for k in range(3):
        assert t[k + 1] < t[k], (SWEEP_NM[k], t)
    assert t[1] / t[0] == pytest.approx(2000.0 / 5000.0, rel=0.15)
    assert t[2] / t[1] == pytest.approx(5000.0 / 10000.0, rel=0.15)
    # beyond lock-up every wheel is at its friction limit: 30 -> 45 kN m changes the stop by
    # < 3 % (the locked stop is a little longer: sliding friction is below the peak)
    assert abs(d[5] / d[4] - 1.0) < 0.03, d
    assert abs(t[5] / t[4] - 1.0) < 0.03, t
    # ... and the limit is the tires' friction: the stop is no shorter than v0^2 / (2 g mu_peak)
    assert min(d) > 20.0 ** 2 / (2 * 9.81 * 0.87)


# -- decay after standstill -----------------------------------------------------------

@pytest.mark.slow
@pytest.mark.parametrize("backend", ["vof", "pendulum"])
def test_slosh_force_decays_after_standstill(reference_runs, backend):
    sim, result = reference_runs[backend]
    tau, f = after_stop_window(result)
    assert tau[-1] > 9.0                                  # ~3 periods in the window
    tk, ak = half_cycle_amplitudes(tau, f - f.mean())
    assert len(ak) >= 5
    m = metrics_of(braking_case(backend), sim, result)
    # still swinging: the free slosh force is a sizable fraction of the braking force
    assert m["slosh_amplitude_N"] > 0.2 * m["mean_FLx_braking_N"]
    # decaying: a measurable decrement (the fit bounds it >= 0, so > 0 alone could not fail;
    # laminar damping alone gives ~0.0035 at 1/2 fill, the coupled vehicle adds to it), and
    # the last full swing is smaller than the first
    assert m["slosh_decrement"] > MIN_DECREMENT, m["slosh_decrement"]
    assert ak[-1] < ak[0], ak
    assert m["slosh_decrement_hc"] > 0.0


# -- fill level -------------------------------------------------------------------------

FILLS = (1.0 / 3.0, 0.5, 2.0 / 3.0)


@pytest.fixture(scope="module", params=["pendulum", "vof"])
def fill_runs(request):
    runs = {}
    for f in FILLS:
        m, sim, _result = run_metrics_for(request.param, fill_ratio=f, settle_s=10.0)
        runs[f] = (m, sim.config)
    return request.param, runs


@pytest.mark.slow
def test_braking_force_grows_with_fill(fill_runs):
    backend, runs = fill_runs
    runs = {f: m for f, (m, _cfg) in runs.items()}
    peak = [runs[f]["peak_FLx_N"] for f in FILLS]
    mean = [runs[f]["mean_FLx_braking_N"] for f in FILLS]
    assert peak[0] < peak[1] < peak[2], (backend, peak)
    assert mean[0] < mean[1] < mean[2], (backend, mean)
    # the 1/3 -> 2/3 growth of the peak exceeds what the liquid mass alone would give at
    # the lower deceleration of the heavier vehicle: the sloshing mass grows too
    r = runs
    quasi_static = (r[FILLS[2]]["liquid_mass_kg"] * r[FILLS[2]]["mean_decel_mps2"]) / \
        (r[FILLS[0]]["liquid_mass_kg"] * r[FILLS[0]]["mean_decel_mps2"])
    assert peak[2] / peak[0] > 0.9 * quasi_static, (backend, peak, quasi_static)


@pytest.mark.slow
def test_after_stop_amplitude_within_first_mode_bound(fill_runs):
    """What our physics says instead of 'grows with fill': the stop releases the first mode
    from its tilted equilibrium m_1 a while it still swings from the brake step, so the
    amplitude after standstill lies between 0 and about 2 m_1 a (linear, undamped)."""
    backend, runs = fill_runs
    for f in FILLS:
        m, cfg = runs[f]
        t = cfg.params.tank
        m1 = first_mode_mass_kg(t.length_m, t.width_m, cfg.fill_ratio * t.height_m,
                                cfg.liquid_properties().density_kgpm3)
        bound = 2.0 * m1 * m["mean_decel_mps2"]
        assert 0.0 < m["slosh_amplitude_N"] < 1.1 * bound, (backend, f, m["slosh_amplitude_N"], bound)
        assert math.isfinite(m["slosh_freq_hz"])
