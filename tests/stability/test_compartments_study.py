"""Study 6 of ``tanksim rollover``, compartments and baffles: the tanks it builds, the measures it takes from a
run's series, and verdicts computed from the runs (a changed input changes the verdict)."""

import numpy as np
import pytest

from tanksim.params import VehicleParams
from tanksim.stability import braking as B
from tanksim.stability.cases import StabilityCase
from tanksim.stability.plan import build_plan
from tanksim.stability.report import write_report
from tanksim.tank import tank_from_params


def test_the_three_tanks():
    box = VehicleParams.load(vehicle="tanker-5axle")
    L = box.tank.length_m
    tanks = {lay: tank_from_params(box.replace(tank=B.layout_overrides(box, lay)).tank) for lay in B.TANK_LAYOUTS}
    assert len(tanks["open"].compartments) == 1 and not tanks["open"].compartments[0].baffles
    bulkheads = [c.x_end_m for c in tanks["compartments"].compartments[:-1]]
    assert bulkheads == pytest.approx([-L / 6, L / 6], abs=1e-12)         # three equal parts of 11.7 m
    baffles = tanks["baffles"].compartments[0].baffles
    assert [b.x_m for b in baffles] == pytest.approx(bulkheads, abs=1e-12)   # where the bulkheads would stand
    assert all(b.open_area_ratio == 0.3 for b in baffles)
    # every tank holds the same liquid: the same volume
    vols = {lay: t.volume_m3 for lay, t in tanks.items()}
    assert max(vols.values()) == pytest.approx(min(vols.values()), rel=1e-12)


def test_the_plan_runs_each_tank_on_the_flow_backend_and_rigid_cargo():
    quick = build_plan(("rigid",), quick=True, braking_backend="vof")["braking"]
    assert {(c.backend, c.tank_layout) for c in quick} == {("vof", "open"), ("vof", "compartments"),
                                                           ("vof", "baffles"), ("rigid", "open")}
    assert {c.brake_Nm for c in quick} == {B.BRAKE_ROLLING_NM}
    assert all(dict(c.options)["grid"] == B.QUICK_GRID for c in quick if c.backend == "vof")
    full = build_plan(("rigid",), braking_backend="vof")["braking"]
    assert {c.brake_Nm for c in full} == {B.BRAKE_ROLLING_NM, B.BRAKE_LIMITED_NM} and len(full) == 8
    assert build_plan(("rigid",), quick=True)["braking"] == []             # no flow backend: no study
    assert len({c.key for c in full}) == len(full)


def test_measures_from_a_series():
    t = np.arange(0.0, 4.0, 0.02)
    flx = 1e4 * np.sin(np.pi * t / 4.0)                   # peak 10 kN at t = 2 s
    flx[150] = 5e4                                        # one single-sample spike at t = 3 s
    pitch = np.where(t >= 0.5, 0.01 * (t - 0.5), 0.003)   # from 0.003 rad at the brake to 0.003 + 0.035
    series = {"t_s": t, "FLx_N": flx, "trailer_pitch_rad": pitch, "speed_mps": np.full_like(t, 10.0),
              "Fz_N_trailer1_left": 1e4 + 2e3 * np.sin(t), "Fz_N_trailer1_right": 1e4 + 2e3 * np.sin(t),
              "Fz_N_front_left": 5e4 * t, "kappa_trailer1_left": np.zeros_like(t)}
    m = B.braking_metrics(series, ["trailer1"])
    assert m["peak_FLx_all_N"] == 5e4
    # the 0.1 s (5-sample) mean spreads the spike: its largest is the 5-sample window holding the spike and the
    # largest neighbours (~7.1 kN each, the window reaching back towards the sine's crest)
    best = max(flx[k:k + 5].sum() / 5 for k in range(146, 151))
    assert m["peak_FLx_smooth_N"] == pytest.approx(best, rel=1e-12) and 15e3 < best < 16e3
    assert m["peak_trailer_pitch_rad"] == pytest.approx(0.01 * (t[-1] - 0.5), rel=1e-12)
    # two wheels of 2 kN sin(t) each over t in [0.5, 3.98] (the front axle's load is not the trailer's): from
    # sin(pi / 2) = 1 to sin(3.98), sampled
    assert m["trailer_axle_load_swing_N"] == pytest.approx(4e3 * np.ptp(np.sin(t[t >= 0.5])), rel=1e-12)
    assert m["trailer_axle_load_swing_N"] == pytest.approx(4e3 * (1.0 - np.sin(3.98)), rel=1e-3)
    assert m["locked_axles"] == []
    assert B.moving_mean([1.0, 2.0, 3.0, 4.0], 3) == pytest.approx([1.5, 2.0, 3.0, 3.5])


def fake(peaks, locked=()):
    """A plan and metrics of the study at the rolling moment: layout -> smoothed peak F_Lx [N]."""
    cases, metrics = [], {}
    for lay, peak in peaks.items():
        c = StabilityCase("tanker-5axle", "box", 0.5, "rigid" if lay == "frozen" else "vof", manoeuvre="brake",
                          options=(("grid", "24x8"),) if lay != "frozen" else (), brake_Nm=B.BRAKE_ROLLING_NM,
                          tank_layout="open" if lay == "frozen" else lay)
        cases.append(c)
        metrics[c.key] = {"stop_distance_m": 72.0, "peak_FLx_all_N": peak, "peak_FLx_smooth_N": peak,
                          "peak_trailer_pitch_rad": 0.01, "trailer_axle_load_swing_N": 5e4,
                          "locked_axles": ["trailer3"] if lay in locked else []}
    return {"braking": cases}, metrics


def test_verdicts_follow_the_runs(tmp_path):
    peaks = {"open": 66e3, "compartments": 55e3, "baffles": 64e3, "frozen": 42e3}
    plan, metrics = fake(peaks)
    text = write_report(tmp_path, metrics, plan, ("rigid",), {}, 1.0, {}).read_text()
    assert "3 compartments: peak F_Lx (smoothed) 55.0 kN against the open tank's 66.0 kN, lower by 16.7 %: **agrees**" \
        in text
    assert "2 baffles (0.3 open): peak F_Lx (smoothed) 64.0 kN against the open tank's 66.0 kN, within 5 % (-3.0 %): " \
           "**disagrees**" in text
    assert "(rolling)" in text and "1.57 times the frozen liquid's" in text
    # change the inputs: the compartments no longer lower the peak, the baffles do; a wheel locks
    plan, metrics = fake({**peaks, "compartments": 70e3, "baffles": 50e3}, locked=("open",))
    text = write_report(tmp_path, metrics, plan, ("rigid",), {}, 1.0, {}).read_text()
    assert "3 compartments: peak F_Lx (smoothed) 70.0 kN against the open tank's 66.0 kN, higher by 6.1 %: " \
           "**disagrees**" in text
    assert "lower by 24.2 %: **agrees**" in text and "(friction-limited)" in text
    assert "the rigid cargo's wheels keep rolling" in text
