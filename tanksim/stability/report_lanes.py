"""The lane-change parts of the stability report: the single lane change's load transfer and rearward
amplification, the severity ladder to rollover, and the double lane change's highest safe speed."""

from __future__ import annotations


import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import analysis as A  # noqa: E402
from .cases import LANE_AMPLITUDE_G, LANE_FREQUENCY_HZ, LANE_SPEED_MPS, SHAPES  # noqa: E402
from .plan import LANE_VEHICLE  # noqa: E402
from .report_paths import (TRACE_COLUMNS, dlc_figure, draw_traces, finish_top, off_tracking_text,  # noqa: E402
                           save_figure)


def section_number(lines) -> int:
    """The number of the next section: one more than the sections so far."""
    return 1 + sum(1 for line in lines if line.startswith("## "))


def lane_figure(out, series: dict, cases) -> tuple[str | None, list]:
    """The default lane change at 1/2 fill in the box seen from above (the tractor's path and the trailer's
    last axle) and the units' load transfer ratios over time, one line per backend; returns (the figure's
    relative path or None, [(case, the last axle's off-tracking [m])])."""
    shown = [c for c in cases if c.key in series and c.shape == "box" and c.fill_ratio == 0.5]
    if not shown:
        return None, []
    fig, (top, ltr) = plt.subplots(1, 2, figsize=(12, 4.2))
    rows, offs = [], []
    for k, c in enumerate(shown):
        s = series[c.key]
        t, x, y = (np.asarray(s[n], float) for n in ("t_s", "x_m", "y_m"))
        axle, off = draw_traces(top, s, LANE_VEHICLE, f"C{k}", c.backend)
        offs.append((c, off))
        for unit, ls in (("tractor", ":"), ("trailer", "-")):
            name = f"ltr_{unit}"
            if name in s:
                ltr.plot(t, np.asarray(s[name], float), ls, color=f"C{k}", label=f"{unit}, {c.backend}")
        rows += [[c.backend, ti, xi, yi, s["ltr_trailer"][i] if "ltr_trailer" in s else ""]
                 + ([axle[0][i], axle[1][i]] if axle else ["", ""]) for i, (ti, xi, yi) in enumerate(zip(t, x, y))]
    finish_top(top)
    ltr.set_xlabel("t [s]")
    ltr.set_ylabel("load transfer ratio [-]")
    ltr.axhline(1.0, color="0.4", lw=0.8, ls="--")
    for a in (top, ltr):
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.suptitle(f"{LANE_VEHICLE}, box, 1/2 fill: single lane change at {3.6 * LANE_SPEED_MPS:.0f} km/h, "
                 f"{LANE_FREQUENCY_HZ:g} Hz, {LANE_AMPLITUDE_G:g} g")
    return save_figure(fig, out, "lane_change", ["backend", "t_s", "x_m", "y_m", "ltr_trailer"] + TRACE_COLUMNS,
                       rows), offs


def lane_section(lines, metrics: dict, plan: dict, backends, series: dict, out) -> None:
    b = lines.append
    table = A.lane_table(metrics, plan.get("lane", []))
    if not table:
        return
    b(f"## {section_number(lines)}. Single lane change ({LANE_VEHICLE}, SAE J2179 / ISO 14791: "
      f"{3.6 * LANE_SPEED_MPS:.0f} km/h, {LANE_FREQUENCY_HZ:g} Hz, {LANE_AMPLITUDE_G:g} g)\n")
    fig, offs = lane_figure(out, series, plan["lane"])
    if fig:
        b(f"![lane change]({fig})\n\nData: `data/lane_change.csv`. " + off_tracking_text(offs) + "\n")
    fills = sorted({f for rows in table.values() for f, *_ in rows})
    b("Peak load transfer ratio (rearward amplification) by fill; the path-following driver follows the "
      "lateral-acceleration sine's path:\n")
    b("| shape | backend | " + " | ".join(f"fill {f:g}" for f in fills) + " |")
    b("| --- | --- | " + " | ".join("---:" for _ in fills) + " |")
    for shape in SHAPES:
        for be in backends:
            rows = {f: (ltr, rwa) for f, ltr, rwa in table.get((shape, be), [])}
            if rows:
                b(f"| {shape} | {be} | " + " | ".join(
                    (f"{rows[f][0]:.3f} ({rows[f][1]:.2f})" if rows[f][1] is not None else f"{rows[f][0]:.3f}")
                    if f in rows else "-" for f in fills) + " |")
    b("")
    for be in [x for x in backends if x != "rigid"]:
        ups = []
        for shape in SHAPES:
            rigid = {f: ltr for f, ltr, _ in table.get((shape, "rigid"), [])}
            for f, ltr, _ in table.get((shape, be), []):
                if f == 0.5 and f in rigid:
                    ups.append((shape, ltr / rigid[f] - 1.0))
        if ups:
            b(f"- At 1/2 fill the {be} liquid changes the peak load transfer against rigid cargo by "
              + ", ".join(f"{100 * d:+.0f} % ({s})" for s, d in ups) + ".")
    rwa = [r for rows in table.values() for *_, r in rows if r is not None]
    if rwa:
        b(f"- Rearward amplification (peak lateral acceleration of the trailer over the tractor's): "
          f"{min(rwa):.2f}-{max(rwa):.2f}"
          + (", above 1 in every run: the semitrailer swings wider than the tractor" if min(rwa) > 1.0 else "")
          + " (no published value for this vehicle found).")
    b("")


def ladder_section(lines, metrics: dict, plan: dict, backends, series: dict | None = None, out=None) -> None:
    b = lines.append
    sev = A.threshold_of(metrics, plan.get("severity", []), lambda c: c.amplitude_g)
    dlc = A.threshold_of(metrics, plan.get("dlc", []), lambda c: 3.6 * c.speed())
    if sev:
        b(f"## {section_number(lines)}. Lane-change severity until rollover ({LANE_VEHICLE}, 1/2 fill)\n")
        b("| shape | backend | largest amplitude without rollover [g] | smallest with rollover [g] |")
        b("| --- | --- | ---: | ---: |")
        for (shape, _f, be), (safe, first) in sorted(sev.items()):
            b(f"| {shape} | {be} | {_num(safe)} | {_num(first)} |")
        b("")
        b(_compare_text(sev, "g", "amplitude") + "\n")
    if dlc:
        b(f"## {section_number(lines)}. Double lane change: the highest speed without rollover ({LANE_VEHICLE})\n")
        fig, offs = dlc_figure(out, series, plan["dlc"], metrics) if out is not None and series else (None, [])
        if fig:
            b(f"![double lane change]({fig})\n\nData: `data/double_lane_change.csv`. " + off_tracking_text(offs) + "\n")
        b("| shape | fill | backend | highest speed without rollover [km/h] | lowest with rollover [km/h] |")
        b("| --- | ---: | --- | ---: | ---: |")
        for (shape, f, be), (safe, first) in sorted(dlc.items()):
            b(f"| {shape} | {f:g} | {be} | {_num(safe, '.0f')} | {_num(first, '.0f')} |")
        b("")
        b(_compare_text(dlc, "km/h", "speed") + "\n")


def _num(v, spec=".2f") -> str:
    return "not reached" if v is None else format(v, spec)


def _compare_text(ladder: dict, unit: str, what: str) -> str:
    """Liquid against rigid cargo on a ladder: where the liquid rolls over earlier."""
    earlier = []
    for (shape, f, be), (_safe, first) in ladder.items():
        if be == "rigid":
            continue
        rigid = ladder.get((shape, f, "rigid"))
        if rigid and rigid[1] is not None and first is not None:
            earlier.append((shape, f, be, first, rigid[1]))
    if not earlier:
        return "No ladder reaches rollover for both cargos."
    lower = [e for e in earlier if e[3] < e[4]]
    return (f"The sloshing liquid rolls the tanker over at a lower {what} than rigid cargo in {len(lower)} of "
            f"{len(earlier)} comparisons (" + "; ".join(f"{s}, fill {f:g}, {be}: {x:g} against {r:g} {unit}"
                                                       for s, f, be, x, r in earlier) + ").")


def turn_section(lines, metrics: dict, plan: dict, backends, failures: dict) -> None:
    """Braking in a turn, with and without ABS: stop, peak load transfer, rollover, path error."""
    from .cases import TURN_BRAKE_NM, TURN_LATERAL_G
    b = lines.append
    rows = [(c, metrics.get(c.key)) for c in plan.get("turn", [])]
    rows = [(c, m) for c, m in rows if m]
    if not rows:
        return
    b(f"## {section_number(lines)}. Braking in a turn ({LANE_VEHICLE}, 1/2 fill: a steady {TURN_LATERAL_G:g} g turn "
      f"at 20 m/s, then {TURN_BRAKE_NM:.0f} N m per wheel)\n")
    b("| shape | backend | ABS | stop [m] | peak load transfer ratio | rollover | largest path error [m] |")
    b("| --- | --- | --- | ---: | ---: | --- | ---: |")
    for c, m in rows:
        b(f"| {c.shape} | {c.backend} | {'yes' if c.abs_brakes else 'no'} | {_num(m.get('stop_distance_m'), '.2f')} | "
          f"{m['max_ltr']:.3f} | {'yes' if m.get('rollover') else 'no'} | {_num(m.get('max_path_error_m'), '.2f')} |")
    b("")
    pairs = {}
    for c, m in rows:
        pairs.setdefault((c.shape, c.backend), {})[c.abs_brakes] = m
    shorter = [(k, p[True]["stop_distance_m"], p[False]["stop_distance_m"]) for k, p in pairs.items()
               if len(p) == 2 and p[True].get("stop_distance_m") and p[False].get("stop_distance_m")]
    if shorter:
        b("With ABS the wheels keep rolling near the friction peak: the stop is "
          + ", ".join(f"{100 * (a / n - 1):+.0f} % ({s}, {be})" for (s, be), a, n in shorter)
          + " against locked wheels, and the vehicle keeps following the circle.\n")
    failed = sorted({c.backend for c in plan.get("turn", []) if c.key in failures})
    for be in failed:
        first = next(failures[c.key] for c in plan["turn"] if c.backend == be and c.key in failures)
        b(f"The {be} runs of this study did not finish ({first}): the liquid of the tanker's long tank, braked "
          "this hard, leaves that model's range; they are left out above.\n")
