"""``tanksim rollover``: run the stability study's cases (serially or on Dask, through the sweep executor)
and write its output folder: ``runs/<run>/`` (series, metrics, config), ``metrics.csv``, ``figures/``,
``data/`` and ``REPORT.md``."""

from __future__ import annotations

import csv
import sys
import time
from pathlib import Path

from ..errors import InputError, UnknownBackendError
from ..report.backends import BackendTraits
from ..sweep.table import scalar_metrics
from .braking import braking_metrics, trailer_axle_names
from .plan import DEFAULT_BACKENDS, build_plan, unique_cases
from .report import write_report

DT_S = 3.0e-3
"""Coupling step of the study [s] (the paper study's; the thresholds change by < 0.5 % from 1 to 3 ms)."""


def _capabilities(pm):
    """(supports, options_for) from the backends' declared capabilities: supports(backend, shape, fill)
    (``supports_shape``, ``fill_range``) and options_for(backend, motions) (``options_for_motions``)."""
    from ..plugins import backend_registry
    classes = {name: reg.cls for name, reg in backend_registry(pm).items()}

    def options_for(backend, motions):
        return classes[backend].options_for_motions(motions)

    def ok(backend, shape, fill):
        cls = classes[backend]
        lo, hi, lo_open, hi_open = cls.fill_range
        in_range = (lo < fill if lo_open else lo <= fill) and (fill < hi if hi_open else fill <= hi)
        return cls.supports_shape(shape) and in_range
    return ok, options_for


RECORDING_RATE_HZ = 25.0
"""Frames per simulated second of the study's recordings (the paper's)."""


def record_keys(plan: dict, backends) -> list[str]:
    """Runs worth a 3-D recording: the single lane change at 1/2 fill in the box and the paper vehicle's
    tilt table at 1/2 fill in the box, each with the first backend whose liquid moves (else rigid cargo),
    and the compartments-and-baffles study's open tank at its first brake moment."""
    moving = [b for b in backends if b not in ("rigid", "quasi-static")]
    liquid = moving[0] if moving else "rigid"
    out = []
    for study, pick in (("lane", lambda c: c.shape == "box" and c.fill_ratio == 0.5),
                        ("srt", lambda c: c.vehicle == "semitrailer" and c.shape == "box" and c.fill_ratio == 0.5),
                        ("braking", lambda c: c.tank_layout == "open" and c.backend != "rigid")):
        cases = [c for c in plan.get(study, []) if pick(c)]
        if cases:
            out.append(next((c for c in cases if c.backend == liquid), cases[0]).key)
    return list(dict.fromkeys(out))


def run_rollover(out_dir, backends=None, quick: bool = False, workers: int | None = None,
                 scheduler: str | None = None, log=None, client=None, record: bool = True) -> Path:
    """Run the study for ``backends`` (None: those of :data:`~tanksim.stability.plan.DEFAULT_BACKENDS` that are
    installed) into ``out_dir``; returns REPORT.md's path. ``record``: write the
    :func:`record_keys` runs' 3-D recordings into ``recordings/`` (needs a recorder plugin)."""
    from ..plugins import backend_registry, get_plugin_manager
    from ..sweep.cost import run_costs
    from ..sweep.executor import Job, dask_client, execute

    log = log or (lambda msg: print(msg, file=sys.stderr))
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {str(out)!r} exists and is not a folder")
    pm = get_plugin_manager()
    known = set(backend_registry(pm))
    if backends is None:
        backends = [b for b in DEFAULT_BACKENDS if b in known]
    backends = tuple(dict.fromkeys(b.strip() for b in backends if b.strip()))
    if not backends:
        raise InputError("--backends is empty: give at least one backend")
    missing = [b for b in backends if b not in known]
    if missing:
        raise UnknownBackendError(f"backend(s) {missing} not installed; available: {', '.join(sorted(known))}")
    if "rigid" not in backends:
        backends = ("rigid",) + backends          # every finding is against rigid cargo
    supports, options_for = _capabilities(pm)
    flow = BackendTraits(pm).installed("flow")  # the compartments study's backend, whatever --backends says
    plan = build_plan(backends, quick=quick, supports=supports, options_for=options_for,
                      braking_backend=flow[0] if flow else None, flow_backends=flow)
    cases = unique_cases(plan)
    recordings, note = _recordings(plan, backends, pm, record)
    configs = {k: c.config(DT_S) for k, c in cases.items()}
    costs = run_costs(configs, pm=pm)
    jobs = [Job(k, configs[k], rrd_path=str(out / recordings[k]) if k in recordings else None,
                rrd_rate_hz=RECORDING_RATE_HZ, cost=costs[k]) for k in cases]
    out.mkdir(parents=True, exist_ok=True)
    metrics, failures, series = {}, {}, {}
    drawn = {c.key for study in ("lane", "dlc") for c in plan[study] if c.shape == "box" and c.fill_ratio == 0.5}
    drawn |= {c.key for c in plan["braking"]}          # the figures' runs: their series are kept
    t0 = time.perf_counter()
    with dask_client(client, workers or (None if scheduler else 0), scheduler, log=log) as c:
        for i, outcome in enumerate(execute(jobs, c, pm=pm), 1):
            case = cases[outcome.key]
            if outcome.result is not None and case.manoeuvre == "brake":
                outcome.result.metrics.update(braking_metrics(outcome.result.series, trailer_axle_names(case.vehicle)))
            if outcome.result is not None:
                outcome.result.save(out / "runs" / outcome.key)
            if outcome.error is not None:
                failures[outcome.key] = outcome.error
            elif outcome.result is not None:
                metrics[outcome.key] = dict(outcome.result.metrics)
                if outcome.key in drawn:
                    series[outcome.key] = outcome.result.series
            m = metrics.get(outcome.key, {})
            srt, stop = m.get("srt_g"), m.get("stop_distance_m")
            log(f"[{i}/{len(jobs)}] {case.label}: " + (f"FAILED: {outcome.error}" if outcome.error else
                                                       f"srt {srt:.3f} g" if srt is not None else
                                                       f"stop {stop:.2f} m" if stop is not None else "no rollover")
                + f", wall {outcome.wall_s:.1f} s")
    wall = time.perf_counter() - t0
    _write_metrics_csv(out / "metrics.csv", cases, metrics)
    recordings = {k: p for k, p in recordings.items() if (out / p).is_file()}
    return write_report(out, metrics, plan, backends, failures, wall, series,
                        recordings=recordings, recording_note=note or ("" if recordings else "no recordings were made"))


def _recordings(plan: dict, backends, pm, record: bool) -> tuple[dict, str]:
    """(key -> the recording's path relative to the output folder, the note when there are none), as
    ``tanksim paper`` makes them (a Dask cluster's workers write them on their own machines)."""
    if not record:
        return {}, "recordings were switched off (--no-record)"
    if not pm.hook.tanksim_make_recorder.get_hookimpls():
        return {}, "no recorder plugin is installed (install tanksim-viz): no recordings were made"
    return {k: f"recordings/{k}.rrd" for k in record_keys(plan, backends)}, ""


def _write_metrics_csv(path: Path, cases: dict, metrics: dict) -> None:
    rows = [{"key": k, "vehicle": c.vehicle, "shape": c.shape, "fill_ratio": c.fill_ratio, "backend": c.backend,
             "manoeuvre": c.manoeuvre, "density_kgpm3": c.density_kgpm3, **scalar_metrics(metrics.get(k, {}))}
            for k, c in cases.items()]
    names = list(dict.fromkeys(n for r in rows for n in r))
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=names)
        w.writeheader()
        w.writerows(rows)
