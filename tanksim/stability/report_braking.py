"""The stability report's compartments-and-baffles section (study 6, :mod:`.braking`): the table, the F_Lx
time histories of the three tanks and the findings, each with its number, its comparison and the literature.

Literature: that transverse baffles and compartments lower the longitudinal slosh force of a braked road
tank is the finding of the baffled-tank studies such as Modaressi-Tehrani, Rakheja & Stiharu (Vehicle System
Dynamics 45(6), 2007; cited by the vof backend for its baffle's form). Its numbers were not consulted, and
no published value for this vehicle and tank was found: the comparison is qualitative (lower or not).
"""

from __future__ import annotations

import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import braking as B  # noqa: E402
from .plan import LANE_VEHICLE  # noqa: E402
from .report_lanes import section_number  # noqa: E402

LOWER_REL = 0.05
"""A tank lowers (raises) a measure against the open tank if it changes it by more than this [-]: twice the
2 % by which the open and the compartmented tanks' smoothed peak F_Lx moved from the 24x8 to the 48x12 grid."""
LITERATURE = ("baffles and compartments lower the longitudinal slosh force of a braked tank (Modaressi-Tehrani, "
              "Rakheja & Stiharu, Vehicle System Dynamics 45(6), 2007; stated qualitatively, no published value for "
              "this tank found)")
LABELS = {"open": "one open tank", "compartments": f"{B.N_COMPARTMENTS} compartments",
          "baffles": f"{B.BAFFLES} baffles ({B.BAFFLE_OPEN_AREA_RATIO:g} open)", "frozen": "rigid cargo (frozen)"}


def figure(out, series: dict, cases) -> str | None:
    """F_Lx over time of each tank (and the frozen liquid), one panel per brake moment; returns its path."""
    shown = [c for c in cases if c.key in series]
    moments = sorted({c.brake_Nm for c in shown})
    if not moments:
        return None
    fig, axes = plt.subplots(1, len(moments), figsize=(6.5 * len(moments), 4.2), squeeze=False)
    rows = []
    for ax, mo in zip(axes[0], moments):
        for k, c in enumerate(c for c in shown if c.brake_Nm == mo):
            s = series[c.key]
            layout = "frozen" if c.backend == "rigid" else c.tank_layout
            t, f = np.asarray(s["t_s"], float), np.asarray(s["FLx_N"], float)
            ax.plot(t, f / 1e3, "--" if layout == "frozen" else "-", color="0.4" if layout == "frozen" else f"C{k}",
                    lw=1.0, label=LABELS[layout])
            rows += [[mo, layout, ti, fi] for ti, fi in zip(t, f)]
        ax.set_title(f"{mo:.0f} N m per wheel", fontsize=10)
        ax.set_xlabel("t [s] (brake at 0.5 s)")
        ax.set_ylabel("longitudinal slosh force F_Lx [kN]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"{LANE_VEHICLE}, 20 m/s, 1/2 fill: open tank, compartments, baffles (vof, x-z)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "figures" / "compartments_flx.png", dpi=100)
    plt.close(fig)
    with open(out / "data" / "compartments_flx.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["brake_Nm", "tank", "t_s", "FLx_N"])
        w.writerows(rows)
    return "figures/compartments_flx.png"


def regime(rows: dict) -> str:
    """'rolling' if no run at this moment locked a wheel, else 'friction-limited'."""
    return "friction-limited" if any(m.get("locked_axles") for m in rows.values()) else "rolling"


def verdict(rel: float | None) -> str:
    """A tank's peak force against the open tank's, held against the literature's 'lower'."""
    if rel is None:
        return "not measured"
    if rel < -LOWER_REL:
        return f"lower by {-100 * rel:.1f} %: **agrees** with the literature (lower)"
    if rel > LOWER_REL:
        return f"higher by {100 * rel:.1f} %: **disagrees** with the literature (lower)"
    return f"within {100 * LOWER_REL:g} % ({100 * rel:+.1f} %): **disagrees** with the literature (lower)"


def _kn(v) -> str:
    return "-" if v is None else f"{v / 1e3:.1f}"


def section(lines, metrics: dict, plan: dict, series: dict, out) -> None:
    b = lines.append
    cases = plan.get("braking", [])
    table = B.compare(metrics, cases)
    if not cases:
        b(f"## {section_number(lines)}. Compartments and baffles\n\nNot run: the study needs the vof backend "
          "(install tanksim-vof).\n")
        return
    grid = dict(next(c.options for c in cases if c.backend != "rigid")).get("grid", "")
    b(f"## {section_number(lines)}. Compartments and baffles ({LANE_VEHICLE} braking from 20 m/s, 1/2 fill)\n")
    b(f"vof in the x-z plane on {grid} cells over the {LANE_VEHICLE} tank; one open tank, {B.N_COMPARTMENTS} equal "
      f"compartments (two bulkheads), and the open tank with {B.BAFFLES} baffles of open-area ratio "
      f"{B.BAFFLE_OPEN_AREA_RATIO:g} where the bulkheads would stand. The brake moment per wheel is a step at "
      f"{B.BRAKE_START_S:g} s: " + "; ".join(
          {B.BRAKE_ROLLING_NM: f"{B.BRAKE_ROLLING_NM:.0f} N m, chosen below every axle's lock-up (rolling wheels: the "
                               "brake torque sets the stop)",
           B.BRAKE_LIMITED_NM: f"{B.BRAKE_LIMITED_NM:.0f} N m, chosen past the trailer axles' lock-up "
                               "(friction-limited)"}[mo] for mo in sorted({c.brake_Nm for c in cases}))
      + "; each moment's regime below is the runs' own (a wheel with slip below -0.9 above 2 m/s is locked). "
      f"Literature: {LITERATURE}. Measures "
      f"from the brake to {B.SETTLE_S:g} s after standstill; peak F_Lx both of the samples and of their "
      f"{B.SMOOTH_S:g} s moving mean (the flow solver's wall load carries single-step spikes).\n")
    fig = figure(out, series, cases)
    if fig:
        b(f"![compartments and baffles]({fig})\n\nData: `data/compartments_flx.csv`.\n")
    b("| brake [N m] | tank | peak F_Lx [kN] | peak F_Lx, smoothed [kN] | stop [m] | peak trailer pitch [deg] | "
      "trailer axle load swing [kN] | locked axles |")
    b("| ---: | --- | ---: | ---: | ---: | ---: | ---: | --- |")
    for mo, rows in sorted(table.items()):
        for layout in B.TANK_LAYOUTS + ("frozen",):
            m = rows.get(layout)
            if m is None:
                continue
            pitch = m.get("peak_trailer_pitch_rad")
            b(f"| {mo:.0f} | {LABELS[layout]} | {_kn(m.get('peak_FLx_all_N'))} | {_kn(m.get('peak_FLx_smooth_N'))} | "
              f"{m['stop_distance_m']:.2f} | {'-' if pitch is None else f'{np.degrees(pitch):.2f}'} | "
              f"{_kn(m.get('trailer_axle_load_swing_N'))} | {', '.join(m.get('locked_axles') or []) or '-'} |")
    b("")
    for mo, rows in sorted(table.items()):
        b(f"**{mo:.0f} N m per wheel ({regime(rows)})**:\n")
        for layout in ("compartments", "baffles"):
            if layout not in rows or "open" not in rows:
                continue
            rel = B.change(rows, layout, "peak_FLx_smooth_N")
            b(f"- {LABELS[layout]}: peak F_Lx (smoothed) {_kn(rows[layout].get('peak_FLx_smooth_N'))} kN against the "
              f"open tank's {_kn(rows['open'].get('peak_FLx_smooth_N'))} kN, {verdict(rel)}.")
            parts = []
            for name, what in (("stop_distance_m", "stop"), ("peak_trailer_pitch_rad", "peak trailer pitch"),
                               ("trailer_axle_load_swing_N", "trailer axle load swing")):
                d = B.change(rows, layout, name)
                if d is not None:
                    parts.append(f"{what} {100 * d:+.1f} %")
            if parts:
                b(f"  Against the open tank: {', '.join(parts)} (no published value found).")
        if "frozen" in rows and "open" in rows:
            o, fr = rows["open"].get("peak_FLx_smooth_N"), rows["frozen"].get("peak_FLx_smooth_N")
            if o and fr:
                b(f"- The open tank's smoothed peak F_Lx is {o / fr:.2f} times the frozen liquid's ({_kn(fr)} kN): the "
                  "slosh overshoot the internal walls are there to cut.")
        if "frozen" in rows and "open" in rows:
            fr = rows["frozen"]
            d = rows["open"]["stop_distance_m"] / fr["stop_distance_m"] - 1.0
            wheels = "" if regime(rows) == "rolling" else (
                "; the rigid cargo's wheels lock too" if fr.get("locked_axles") else
                "; the rigid cargo's wheels keep rolling: the liquid's surge unloads the trailer axles, which lock")
            b(f"- The open tank's stop against the rigid cargo's ({fr['stop_distance_m']:.2f} m): {100 * d:+.1f} %"
              f"{wheels}.")
        stops = [m["stop_distance_m"] for k, m in rows.items() if k in B.TANK_LAYOUTS]
        if len(stops) > 1:
            spread = max(stops) / min(stops) - 1.0
            b(f"- The stops differ by up to {100 * spread:.1f} %" + (
                ": with every wheel rolling the brake torque sets the braking force, so the tank's walls change the "
                "stop only through where the liquid sits when the tractor stops." if regime(rows) == "rolling" else
                ": at the friction limit the trailer axles' normal loads set the force of their locked wheels, and "
                "the liquid's surge, which the walls change, moves those loads."))
        b("")
    b("The baffles are zero-thickness plates with no orifice loss: in a 0.1 g braking step of a circular tank one "
      "baffle of open ratio 0.3 lowered the peak F_x by 7.3 %, at 0.3 g not at all (plugins/vof/tests/"
      "test_vof_baffles.py): the model's baffle redirects the flow; a real orifice's losses are not in it.\n")
