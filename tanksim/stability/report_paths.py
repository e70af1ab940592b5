"""The stability report's paths from above: the tractor's path and the semitrailer's last axle (the units'
traces, :mod:`.traces`) in the single and the double lane change, so that the off-tracking shows."""

from __future__ import annotations

import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .plan import LANE_VEHICLE  # noqa: E402
from .traces import off_tracking_m, series_traces  # noqa: E402

TRACE_COLUMNS = ["x_trailer_axle_m", "y_trailer_axle_m"]
"""The data files' columns of the trailer's last axle's trace."""


def draw_traces(ax, series: dict, vehicle: str, colour: str, label: str):
    """The tractor's path (solid) and the trailer's last axle's (dashed) on ``ax``; returns (the axle's
    (x, y) arrays, the largest off-tracking [m]) or (None, None) without a trailer."""
    ax.plot(series["x_m"], series["y_m"], "-", color=colour, label=f"tractor, {label}")
    traces = series_traces(series, vehicle)
    if traces is None:
        return None, None
    ax.plot(*traces["trailer_last_axle"], "--", color=colour, label=f"trailer's last axle, {label}")
    return traces["trailer_last_axle"], off_tracking_m(traces)


def finish_top(ax) -> None:
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("from above: the tractor's path (solid), the trailer's last axle (dashed)", fontsize=9)


def dlc_shown(cases, metrics: dict, series: dict) -> list:
    """Per backend, the double lane change at 1/2 fill in the box drawn: its fastest run without rollover (its
    slowest if every run rolled over)."""
    by_backend: dict = {}
    for c in cases:
        if c.shape == "box" and c.fill_ratio == 0.5 and c.key in series and c.key in metrics:
            by_backend.setdefault(c.backend, []).append(c)
    out = []
    for runs in by_backend.values():
        safe = [c for c in runs if not metrics[c.key].get("rollover")]
        out.append(max(safe, key=lambda c: c.speed()) if safe else min(runs, key=lambda c: c.speed()))
    return out


def dlc_figure(out, series: dict, cases, metrics: dict) -> tuple[str | None, list]:
    """The double lane change from above (:func:`dlc_shown`); returns (the figure's relative path or None,
    [(case, off-tracking [m])])."""
    shown = dlc_shown(cases, metrics, series)
    if not shown:
        return None, []
    fig, top = plt.subplots(figsize=(12, 3.8))
    rows, offs = [], []
    for k, c in enumerate(shown):
        s = series[c.key]
        label = f"{c.backend}, {3.6 * c.speed():.0f} km/h" + (", rolled over" if metrics[c.key].get("rollover") else "")
        axle, off = draw_traces(top, s, LANE_VEHICLE, f"C{k}", label)
        offs.append((c, off))
        for i, (ti, xi, yi) in enumerate(zip(s["t_s"], s["x_m"], s["y_m"])):
            rows.append([c.backend, 3.6 * c.speed(), ti, xi, yi] + ([axle[0][i], axle[1][i]] if axle else ["", ""]))
    finish_top(top)
    top.grid(alpha=0.3)
    top.legend(fontsize=7)
    fig.suptitle(f"{LANE_VEHICLE}, box, 1/2 fill: double lane change (ISO 3888-1 path), the fastest run without "
                 "rollover per backend")
    return save_figure(fig, out, "double_lane_change", ["backend", "speed_kmh", "t_s", "x_m", "y_m"] + TRACE_COLUMNS,
                       rows), offs


def save_figure(fig, out, name: str, header: list, rows: list) -> str:
    """Write ``fig`` to figures/<name>.png and its data (``header``, ``rows``) to data/<name>.csv under ``out``;
    returns the figure's path relative to ``out``."""
    fig.tight_layout()
    fig.savefig(out / "figures" / f"{name}.png", dpi=100)
    plt.close(fig)
    with open(out / "data" / f"{name}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    return f"figures/{name}.png"


def off_tracking_text(offs) -> str:
    """The off-tracking in words."""
    offs = [(c, o) for c, o in offs if o is not None]
    if not offs:
        return ""
    return ("The trailer's last axle leaves the tractor's path by up to " + ", ".join(
        f"{o:.2f} m ({c.backend}, {3.6 * c.speed():.0f} km/h)" for c, o in offs)
            + " (its largest lateral distance from the tractor's path at the same x; no published value for this "
              "vehicle found).")
