"""Study 6 of the stability study, compartments and baffles: tanker-5axle braking from 20 m/s at 1/2 fill
(the vof backend in the x-z plane) with one open tank, with the tank divided by two bulkheads into three
equal compartments, and with two baffles in the open tank where the bulkheads would stand.

The brake moment is chosen on purpose: :data:`BRAKE_ROLLING_NM` keeps every wheel rolling with each tank
(the stop is set by the brake torque, momentum balance), :data:`BRAKE_LIMITED_NM` (full study only) is past
the trailer axles' lock-up (the stop is friction-limited: the trailer axles' normal loads set it). Whether
a run's wheels locked is measured (``locked_axles``), not assumed.

:func:`braking_metrics` adds what the study compares to a run's metrics, from its series.
"""

from __future__ import annotations

import numpy as np

from ..validation import require_choice

TANK_LAYOUTS = ("open", "compartments", "baffles")
"""The tanks compared: one open tank, three equal compartments, the open tank with baffles."""
N_COMPARTMENTS = 3
BAFFLES = 2
"""Baffles in the open tank, evenly spaced: at the two bulkheads' places of the compartmented tank."""
BAFFLE_OPEN_AREA_RATIO = 0.3
"""The baffles' open-area ratio [-] (that of plugins/vof/tests/test_vof_baffles.py)."""
BRAKE_ROLLING_NM = 4000.0
"""Brake moment per wheel [N m] below every axle's lock-up with each tank (measured at 1/2 fill of petrol:
no wheel locks at 4000 N m; at 5000 N m the open tank's surge already locks the last trailer axle), about
0.27 g mean deceleration."""
BRAKE_LIMITED_NM = 8000.0
"""Brake moment per wheel [N m] past the trailer axles' lock-up (about 0.45 g): a friction-limited stop."""
BRAKE_START_S = 0.5
SETTLE_S = 3.0
"""Time simulated after standstill [s]: the liquid's surge after the stop still moves the load."""
QUICK_GRID = "24x8"
FULL_GRID = "72x18"
"""x-z grids of the vof runs (cells along x, z over the 11.7 m x 1.55 m tank): the quick form's ~0.5 m cells,
the full study's ~0.16 m x 0.09 m; both put the bulkheads on cell faces (NX divisible by 3)."""
SMOOTH_S = 0.1
"""Width of the centred moving mean of F_Lx [s] for its smoothed peak: the flow solver's wall load carries
single-step spikes (one 3 ms coupling step) whose impulse cannot move the vehicle (its pitch modes ~2 Hz)."""


def layout_overrides(params, layout: str) -> dict:
    """``[tank]`` entries of ``layout`` (one of :data:`TANK_LAYOUTS`) on ``params``' tank."""
    require_choice("tank layout", layout, TANK_LAYOUTS)
    if layout == "compartments":
        return {"compartment_lengths_m": [params.tank.length_m / N_COMPARTMENTS] * N_COMPARTMENTS}
    if layout == "baffles":
        return {"baffles_per_compartment": BAFFLES, "baffle_open_area_ratio": BAFFLE_OPEN_AREA_RATIO}
    return {}


def braking_config(cfg, brake_Nm: float):
    """``cfg`` (a SimulationConfig) as the study's straight stop: ``brake_Nm`` [N m] per wheel from
    :data:`BRAKE_START_S`, :data:`SETTLE_S` simulated after standstill."""
    import dataclasses

    from ..sim.manoeuvre import Manoeuvre
    return dataclasses.replace(cfg, manoeuvre=Manoeuvre.straight_braking(float(brake_Nm), BRAKE_START_S),
                               settle_after_stop_s=SETTLE_S)


def moving_mean(x, n: int):
    """Centred moving mean of ``x`` over ``n`` samples (shorter windows at the ends)."""
    x = np.asarray(x, float)
    n = max(1, int(n))
    c = np.concatenate([[0.0], np.cumsum(x)])
    i = np.arange(len(x))
    lo, hi = np.maximum(0, i - n // 2), np.minimum(len(x), i - n // 2 + n)
    return (c[hi] - c[lo]) / (hi - lo)


def braking_metrics(series: dict, trailer_axles, brake_start_s: float = BRAKE_START_S) -> dict:
    """The study's measures from a run's ``series``, from the brake application to the run's end:
    peak_FLx_all_N (largest |F_Lx| sample), peak_FLx_smooth_N (of its :data:`SMOOTH_S` moving mean),
    peak_trailer_pitch_rad (largest |trailer pitch - its value at the brake|), trailer_axle_load_swing_N
    (peak-to-peak of the summed normal loads of ``trailer_axles``' wheels), locked_axles (axles with a
    locked wheel above 2 m/s)."""
    from ..report.paper import locked_axles

    t = np.asarray(series["t_s"], float)
    sel = t >= brake_start_s
    if not sel.any():
        return {}
    dt = float(np.median(np.diff(t))) if len(t) > 1 else SMOOTH_S
    flx = np.asarray(series["FLx_N"], float)
    smooth = moving_mean(flx, round(SMOOTH_S / dt))
    pitch = np.asarray(series["trailer_pitch_rad"], float)
    names = [n for n in series if n.startswith("Fz_N_") and n[len("Fz_N_"):].rsplit("_", 1)[0] in set(trailer_axles)]
    load = sum(np.asarray(series[n], float) for n in names)
    p0 = pitch[np.argmax(sel)]
    return {"peak_FLx_all_N": float(np.max(np.abs(flx[sel]))),
            "peak_FLx_smooth_N": float(np.max(np.abs(smooth[sel]))),
            "peak_trailer_pitch_rad": float(np.max(np.abs(pitch[sel] - p0))),
            "trailer_axle_load_swing_N": float(np.ptp(load[sel])) if names else None,
            "locked_axles": locked_axles(series)}


def trailer_axle_names(vehicle: str) -> list[str]:
    """The names of ``vehicle``'s trailer axles (its preset's)."""
    from ..params import VehicleParams
    ap = VehicleParams.load(vehicle=vehicle).axles
    return [ap.name[i] for i in ap.indices("trailer")]


def compare(metrics: dict, cases) -> dict:
    """brake moment -> layout -> the run's metrics (finished runs of the braking study's vof cases), and
    'frozen' -> the rigid cargo's run at that moment if any."""
    out: dict = {}
    for c in cases:
        m = metrics.get(c.key)
        if m is not None and m.get("stop_distance_m") is not None:
            out.setdefault(c.brake_Nm, {})["frozen" if c.backend == "rigid" else c.tank_layout] = m
    return out


def change(rows: dict, layout: str, name: str) -> float | None:
    """``layout``'s ``name`` against the open tank's, relative [-], or None."""
    a, o = rows.get(layout, {}).get(name), rows.get("open", {}).get(name)
    return None if a is None or not o else a / o - 1.0
