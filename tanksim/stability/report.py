"""The stability study's REPORT.md, figures and data files, from its runs' metrics.

Each finding states the number, what it is compared with, and the literature value it is held against
(with the source) or that none was found. Literature: the 0.40 g minimum static roll threshold that
regulators use for tank trucks, and the 0.3-0.5 g range of tilt tests of real tank trucks (Billing &
Patten, National Research Council Canada, "An assessment of tank truck roll stability").
"""

from __future__ import annotations

import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from . import analysis as A  # noqa: E402
from ..fluid.contract import LIQUID_PRESETS  # noqa: E402
from .cases import SHAPES, STEER_RATE_DEG_S, TILT_RATE_DEG_S, VEHICLE_LIQUIDS  # noqa: E402
from .plan import PAYLOAD_FILL, VEHICLES  # noqa: E402
from .report_braking import section as braking_section  # noqa: E402
from .report_lanes import ladder_section, lane_section, section_number, turn_section  # noqa: E402

NRC_MIN_SRT_G = 0.40
"""Minimum static roll threshold regulators use for tank trucks [g] (Billing & Patten, NRC)."""
QUASI_STATIC_REL = 0.05
"""A sloshing backend's tilt-table threshold agrees with the quasi-static load shift within this [-]."""
FULL_TANK_REL = 0.005
"""With the tank full the quasi-static liquid is frozen: thresholds equal to this [-] (the run's lift
detection resolves about 0.1 % of srt_g at 1 deg/s)."""


def write_figures(out: Path, curves: dict, backends) -> dict[str, str]:
    """The figures and their data files (line style: each backend's declared ``plot_style``); returns figure
    id -> relative path."""
    from ..report.backends import BackendTraits
    traits = BackendTraits()
    (out / "figures").mkdir(parents=True, exist_ok=True)
    (out / "data").mkdir(parents=True, exist_ok=True)
    paths = {}
    for payload, fid in ((False, "srt_vs_fill"), (True, "srt_payload")):
        vehicles = [v for v in VEHICLES if any(k[0] == v and k[4] == payload for k in curves)]
        if not vehicles:
            continue
        fig, axes = plt.subplots(1, len(vehicles), figsize=(6 * len(vehicles), 4.4), squeeze=False)
        rows = []
        for ax, veh in zip(axes[0], vehicles):
            for k, shape in enumerate(SHAPES):
                for b in backends:
                    pts = curves.get((veh, shape, b, "tilt-table", payload))
                    if not pts:
                        continue
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], traits.plot_style(b), marker="o", ms=3,
                            color=f"C{k}", label=f"{shape}, {b}")
                    rows += [[veh, shape, b, int(payload), f, v] for f, v in pts]
            ax.axhline(NRC_MIN_SRT_G, color="0.4", lw=0.8, ls="--", label="0.40 g (NRC minimum for tank trucks)")
            ax.set_xlabel("fill ratio [-]" + (f" (constant payload: petrol at {PAYLOAD_FILL:g})" if payload else ""))
            ax.set_ylabel("static rollover threshold [g]")
            ax.set_title(veh, fontsize=10)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=6, ncol=2)
        fig.suptitle(f"Tilt-table static rollover threshold ({TILT_RATE_DEG_S:g} deg/s)")
        fig.tight_layout()
        fig.savefig(out / "figures" / f"{fid}.png", dpi=100)
        plt.close(fig)
        with open(out / "data" / f"{fid}.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["vehicle", "shape", "backend", "constant_payload", "fill_ratio", "srt_g"])
            w.writerows(rows)
        paths[fid] = f"figures/{fid}.png"
    return paths


def _srt_section(lines, curves, backends, figures) -> None:
    b = lines.append
    b(f"## {section_number(lines)}. Static rollover threshold vs fill (tilt table)\n")
    if "srt_vs_fill" in figures:
        b(f"![srt vs fill]({figures['srt_vs_fill']})\n\nData: `data/srt_vs_fill.csv`.\n")
    moving = [x for x in backends if x not in ("rigid", "quasi-static")]
    for veh in VEHICLES:
        shapes = [s for s in SHAPES if (veh, s, "rigid", "tilt-table", False) in curves]
        if not shapes:
            continue
        fills = sorted({f for s in shapes for b_ in backends
                        for f, _ in curves.get((veh, s, b_, "tilt-table", False), [])})
        b(f"**{veh}** (srt_g, tilt-table at {TILT_RATE_DEG_S:g} deg/s):\n")
        b("| shape | backend | " + " | ".join(f"fill {f:g}" for f in fills) + " |")
        b("| --- | --- | " + " | ".join("---:" for _ in fills) + " |")
        for s in shapes:
            for b_ in backends:
                pts = dict(curves.get((veh, s, b_, "tilt-table", False), []))
                if pts:
                    b(f"| {s} | {b_} | " + " | ".join(f"{pts[f]:.3f}" if f in pts else "-" for f in fills) + " |")
        b("")
        for x in moving:
            worst = [(s, A.worst_fill(curves, veh, s, x)) for s in shapes]
            worst = [(s, w) for s, w in worst if w]
            if worst:
                b(f"Where the {x} liquid costs the most threshold against rigid cargo: "
                  + "; ".join(f"{s} at fill {w[0]:g} ({w[1]:.3f} g, {100 * w[2]:.1f} %)" for s, w in worst) + ".\n")
    for x in moving:
        agree = A.quasi_static_agreement(curves, x)
        if agree:
            rel, (veh, s, f) = agree
            b(f"- **{x} vs the quasi-static load shift**: within {100 * rel:.2f} % over every vehicle, shape and fill "
              f"(largest: {veh}, {s}, fill {f:g}); "
              + (f"**agree** (within {100 * QUASI_STATIC_REL:g} %): the tilt is slow against the slosh, so the "
                 "sloshing liquid sits where the quasi-static calculation puts it." if rel < QUASI_STATIC_REL else
                 f"**disagree** (more than {100 * QUASI_STATIC_REL:g} %) there: a linear model's liquid does not "
                 "see the roof or floor that the tilted surface of a nearly full or nearly empty tank reaches, "
                 "the quasi-static calculation does."))
    full = A.full_tank_agreement(curves)
    if full is not None:
        b(f"- **A full tank** (no free surface) has the rigid cargo's threshold: quasi-static and rigid within "
          f"{100 * full:.3f} % " + ("(**agree**)" if full < FULL_TANK_REL else "(**disagree**)") + ".")
    for veh in VEHICLES:
        design = curves.get((veh, "box", "rigid", "tilt-table", False))
        if design:
            lo, hi = min(v for _, v in design), max(v for _, v in design)
            b(f"- **{veh}**, rigid cargo, box: srt_g {lo:.3f}-{hi:.3f} over the fills; regulators' minimum for tank "
              f"trucks {NRC_MIN_SRT_G:.2f} g, tilt tests of real tank trucks 0.3-0.5 g (Billing & Patten, NRC): "
              + ("within that range" if 0.3 <= lo and hi <= 0.5 else "outside that range in part")
              + " (our vehicles' loadings differ from the tested trucks': read it as a plausibility check).")
    b("")


def _payload_section(lines, curves, backends, figures) -> None:
    b = lines.append
    rows = [(s, x, A.payload_comparison(curves, "tanker-5axle", s, x)) for s in SHAPES for x in backends
            if x != "rigid"]
    rows = [r for r in rows if r[2]]
    if not rows:
        return
    b(f"## {section_number(lines)}. Partly filled vs full at the same payload (tanker-5axle)\n")
    if "srt_payload" in figures:
        b(f"![payload]({figures['srt_payload']})\n\nData: `data/srt_payload.csv`.\n")
    rho = LIQUID_PRESETS[VEHICLE_LIQUIDS["tanker-5axle"]].density_kgpm3
    b(f"The payload is the tanker's design load (petrol at fill {PAYLOAD_FILL:g}); at fill f the liquid's density "
      f"is {PAYLOAD_FILL:g} x {rho:.0f} / f kg/m^3, and the full tank carries it at {PAYLOAD_FILL * rho:.0f} kg/m^3. A "
      "partly filled tank carries the mass lower, which raises its threshold, but its liquid shifts, which "
      "lowers it; the tank-vehicle literature (Rakheja, Sankar and Ranganathan's quasi-static roll-plane "
      "studies of partly filled tank vehicles) finds the partly filled tank the less stable one over a range "
      "of fills. No published value for this vehicle was found, so the comparison is with our own full tank.\n")
    for s, x, r in rows:
        worse = r["worse"]
        b(f"- {s}, {x}: full tank {r['full']:.3f} g; partly filled "
          + ", ".join(f"{f:g}: {v:.3f}" for f, v in r["fills"])
          + (f"; worse than the full tank at fill {', '.join(f'{f:g}' for f in worse)}" if worse else
             "; never worse than the full tank over these fills") + ".")
    b("")


def _ramp_section(lines, curves, backends) -> None:
    b = lines.append
    rows = [(v, s, x, A.ramp_vs_tilt(curves, v, s, x)) for v in VEHICLES for s in SHAPES for x in backends]
    rows = [r for r in rows if r[3]]
    if not rows:
        return
    b(f"## {section_number(lines)}. Ramp steer beside the tilt table (1/2 fill, {STEER_RATE_DEG_S:g} deg/s of "
      "front-wheel angle)\n")
    b("The ramp steer's srt_g is the rolling unit's lateral acceleration at rollover; the tilt table's "
      "tan(tilt angle). A slow ramp is a quasi-static turn, so they measure the same threshold.\n")
    b("| vehicle | shape | backend | ramp steer [g] | tilt table [g] | difference |")
    b("| --- | --- | --- | ---: | ---: | ---: |")
    for v, s, x, (ramp, tilt) in rows:
        b(f"| {v} | {s} | {x} | {ramp:.3f} | {tilt:.3f} | {100 * (ramp / tilt - 1):+.1f} % |")
    b("")


def _recordings_section(lines, recordings: dict, note: str, plan: dict) -> None:
    labels = {c.key: c.label for cs in plan.values() for c in cs}
    lines.append("## Recordings\n")
    if recordings:
        lines.append("Open with `rerun FILE.rrd` (the moving vehicle, wheels, tank and liquid):\n")
        lines += [f"- [`{rel}`]({rel}): {labels.get(k, k)}" for k, rel in recordings.items()]
    else:
        lines.append(note or "none")
    lines.append("")


def write_report(out: Path, metrics: dict, plan: dict, backends, failures: dict, wall_s: float,
                 series: dict | None = None, recordings: dict | None = None, recording_note: str = "") -> Path:
    """REPORT.md (and its figures) for the runs in ``metrics`` (``series``: key -> series of the runs the
    figures draw over time; ``recordings``: key -> a run's .rrd path relative to ``out``, else
    ``recording_note`` says why there are none); returns its path."""
    cases = [c for cs in plan.values() for c in cs]
    curves = A.srt_curves(metrics, cases)
    figures = write_figures(out, curves, backends)
    lines = ["# Tanker stability: rollover threshold, shapes and fills\n",
             f"{len({c.key for c in cases})} runs ({wall_s / 60:.1f} min of run wall time); backends: "
             + ", ".join(backends) + ". Every run's series, metrics and configuration are in `runs/<run>/`; "
             "every srt_g in `metrics.csv`.\n"]
    _srt_section(lines, curves, backends, figures)
    _payload_section(lines, curves, backends, figures)
    _ramp_section(lines, curves, backends)
    lane_section(lines, metrics, plan, backends, series or {}, out)
    ladder_section(lines, metrics, plan, backends, series or {}, out)
    turn_section(lines, metrics, plan, backends, failures)
    if "braking" in plan:
        braking_section(lines, metrics, plan, series or {}, out)
    _recordings_section(lines, recordings or {}, recording_note, plan)
    if failures:
        lines.append(f"{len(failures)} run(s) did not finish: "
                     + "; ".join(f"`{k}`: {v}" for k, v in list(failures.items())[:5]) + "\n")
    path = out / "REPORT.md"
    path.write_text("\n".join(lines) + "\n")
    return path
