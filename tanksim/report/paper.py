"""Runner of the paper's studies: every run once, then figures, data and REPORT.md.

Output folder (``tanksim paper --out DIR``)::

    REPORT.md            figures, metrics table, the paper's conclusions vs ours
    figures/<study>.png  one figure per study (matplotlib)
    data/<study>.csv     the numbers plotted in that figure
    metrics.csv          one row of metrics per run (also in summary.json)
    runs/<key>/          series.csv, metrics.json, config.json of every run
    recordings/<key>.rrd 3-D recordings of a few runs (if a recorder plugin is installed)
"""

from __future__ import annotations

import csv
import json
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import InputError, UnknownBackendError
from .backends import BackendTraits
from .cases import DEFAULT_BACKENDS
from .slosh_metrics import braking_swing_N, first_mode_mass_kg, omega_theory_radps, slosh_after_stop
from .studies import build_plan, representative_keys, unique_runs

RECORDING_RATE_HZ = 25.0
"""Frames per simulated second of the paper's recordings."""
METRIC_COLUMNS = ("stop_time_s", "stop_distance_m", "mean_decel_mps2", "max_decel_mps2", "peak_FLx_N",
                  "mean_FLx_braking_N", "slosh_freq_hz", "slosh_freq_theory_hz", "slosh_decrement",
                  "slosh_amplitude_N", "slosh_swing_braking_N", "first_mode_force_theory_N", "total_mass_kg",
                  "liquid_mass_kg", "wall_time_s")


@dataclass
class PaperRun:
    """Everything the figures and the report need."""

    plan: list
    backends: list
    quick: bool
    grid: str
    dt_s: float
    results: dict = field(default_factory=dict)     # key -> RunResult
    metrics: dict = field(default_factory=dict)     # key -> dict (run metrics + slosh metrics)
    recordings: dict = field(default_factory=dict)  # key -> relative path
    recording_note: str = ""
    wall_s: float = 0.0
    failures: dict = field(default_factory=dict)    # key -> message
    traits: BackendTraits | None = None             # the backends' declared traits (None: read when needed)

    def case_metrics(self, case) -> dict | None:
        return self.metrics.get(case.key)

    def study(self, sid):
        return next(s for s in self.plan if s.id == sid)


def run_metrics(case, result, tank_length_m: float, tank_height_m: float, tank_width_m: float,
                density_kgpm3: float, traits: BackendTraits | None = None) -> dict:
    """The run's metrics plus the after-standstill slosh measurements and theory (tank
    dimensions [m], liquid density [kg/m^3]; ``traits``: the backends' declared traits)."""
    m = dict(result.metrics)
    depth = case.fill_ratio * tank_height_m
    higher = (omega_theory_radps(tank_length_m, depth, 2),) if depth > 0 else ()
    # at least 1.5 periods of the expected first mode
    period = 2 * math.pi / omega_theory_radps(tank_length_m, depth) if depth > 0 else 1.0
    # a sloshing backend rings at its first mode: seed the fit there; a frozen liquid only
    # follows the vehicle's own rocking, whose frequency the zero crossings give
    sloshing = depth > 0 and not (traits or BackendTraits()).is_frozen(case.backend)
    m.update(slosh_after_stop(result, omega_higher_radps=higher, min_window_s=1.5 * period,
                              omega_first_guess_radps=omega_theory_radps(tank_length_m, depth) if sloshing else None))
    m["slosh_freq_theory_hz"] = omega_theory_radps(tank_length_m, depth) / (2 * math.pi) if depth > 0 else None
    m["slosh_swing_braking_N"] = braking_swing_N(result)
    m1 = first_mode_mass_kg(tank_length_m, tank_width_m, depth, density_kgpm3) if depth > 0 else 0.0
    m["first_mode_mass_kg"] = m1
    a = m.get("mean_decel_mps2")
    m["first_mode_force_theory_N"] = m1 * a if a is not None else None
    m["locked_axles"] = locked_axles(result.series)
    m["key"], m["moment_Nm"] = case.key, case.moment_Nm
    return m


LOCKED_SLIP = -0.9
"""A wheel whose longitudinal slip falls below this is locked (sliding at mu_sliding) [-]."""
LOCK_MIN_SPEED_MPS = 2.0
"""... counted only above this speed: near standstill every braked wheel's slip tends to -1."""


def locked_axles(series) -> list[str]:
    """The axles (by name, in the vehicle's order) with a wheel that locked while the vehicle was still
    above LOCK_MIN_SPEED_MPS (its slip below LOCKED_SLIP)."""
    speed = np.asarray(series.get("speed_mps", ()), float)
    out = []
    for name in series:
        if not name.startswith("kappa_"):
            continue
        axle = name[len("kappa_"):].rsplit("_", 1)[0]
        k = np.asarray(series[name], float)
        if axle not in out and len(k) == len(speed) and np.any(k[speed > LOCK_MIN_SPEED_MPS] < LOCKED_SLIP):
            out.append(axle)
    return out


class _RunProgress:
    """The ``progress`` object of one Simulation.run: advances the overall bar, at most to
    ``limit`` (the run's estimated end; tqdm drops a total that ``n`` overshoots)."""

    def __init__(self, bar, limit):
        self.bar, self.limit = bar, limit

    def update(self, seconds):
        if self.bar is not None:
            self.bar.update(max(0.0, min(seconds, self.limit - self.bar.n)))


def _estimate_sim_s(case, cfg) -> float:
    """Simulated time a case will take [s]: brake start + v0 / a + settle, with a from
    the brake force (2 wheels per axle: the tractor's 2 axles, or all 3) against the
    loaded mass (``cfg.params``), capped by friction."""
    p, t = cfg.params, cfg.params.tank
    n_axles = 2 if case.vehicle == "tractor" else len(p.tire.radius_m)
    sprung = p.tractor.mass_kg + (0.0 if case.vehicle == "tractor" else p.trailer.mass_kg)
    liquid = cfg.liquid_properties().density_kgpm3 * t.length_m * t.width_m * t.height_m * case.fill_ratio
    mass = sprung + liquid + sum(p.axles.mass_kg[:n_axles])
    force_per_Nm = sum(2.0 / r for r in p.tire.radius_m[:n_axles])
    a = min(0.75 * p.gravity_mps2, case.moment_Nm * force_per_Nm / mass + 0.06)
    return cfg.manoeuvre.brake_start_s + cfg.speed_mps / a + case.settle_s


def run_paper(out_dir, backends=DEFAULT_BACKENDS, quick=False, grid=None, dt_s=None, record=True,
              progress: bool | None = None, log=None, report_only=False, workers: int | None = None,
              scheduler: str | None = None, client=None) -> PaperRun:
    """Run every study for ``backends`` and write the output folder ``out_dir``.
    ``report_only``: rerun nothing; rebuild figures, data and REPORT.md from the runs
    saved in ``out_dir/runs`` by an earlier call with the same options. Where the runs go
    (:func:`tanksim.sweep.executor.dask_client`): ``client``, else ``scheduler`` (an existing
    Dask cluster), else ``workers`` local worker processes (None or 0: one after the other in
    this process); each run is independent and deterministic, so the results are the same."""
    from ..plugins import backend_registry, get_plugin_manager
    from .studies import DEFAULT_DT_S, DEFAULT_GRID, QUICK_GRID

    log = log or (lambda msg: print(msg, file=sys.stderr))
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {str(out)!r} exists and is not a folder")
    backends = [b.strip() for b in backends if b.strip()]
    pm = get_plugin_manager()
    known = set(backend_registry(pm))
    missing = [b for b in backends if b not in known]
    if missing:
        raise UnknownBackendError(f"backend(s) {missing} not installed; available: {', '.join(sorted(known))}")
    traits = BackendTraits(pm)
    grid = grid or (QUICK_GRID if quick else DEFAULT_GRID)
    dt_s = DEFAULT_DT_S if dt_s is None else float(dt_s)
    plan = build_plan(backends, quick=quick, grid=grid, dt_s=dt_s, traits=traits)
    runs = unique_runs(plan)
    pr = PaperRun(plan, backends, quick, grid, dt_s, traits=traits)
    configs = {k: c.config() for k, c in runs.items()}
    for cfg in configs.values():
        cfg.validate()
    _check_backend_options(pm, configs.values())
    if report_only:
        return _report_from_saved(pr, runs, configs, out)
    (out / "runs").mkdir(parents=True, exist_ok=True)
    record_keys = representative_keys(plan, backends) if record else []
    recorder_ok = record and pm.hook.tanksim_make_recorder.get_hookimpls()
    if record and not recorder_ok:
        pr.recording_note = "no recorder plugin is installed (install tanksim-viz): no recordings were made"
        record_keys = []
    elif not record:
        pr.recording_note = "recordings were switched off (--no-record)"

    est = {k: _estimate_sim_s(runs[k], configs[k]) for k in runs}
    bar = None
    if progress is None:
        progress = sys.stderr.isatty()
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=round(sum(est.values()), 1), unit="sim s", desc="tanksim paper", file=sys.stderr,
                   dynamic_ncols=True, mininterval=0.5,
                   bar_format="{l_bar}{bar}| {n:.0f}/{total:.0f} sim s [{elapsed}<{remaining}]{postfix}")
    from ..sweep.cost import run_costs
    from ..sweep.executor import Job
    costs = run_costs(configs, est, pm)
    jobs = []
    for key in runs:
        rrd = None
        if key in record_keys:
            pr.recordings[key] = f"recordings/{key}.rrd"
            rrd = str(out / pr.recordings[key])
        jobs.append(Job(key, configs[key], rrd_path=rrd, rrd_rate_hz=RECORDING_RATE_HZ, cost=costs[key]))
    wall0 = time.perf_counter()
    try:
        _run_cases(pr, runs, jobs, est, out, pm, bar, log, client=client, workers=workers, scheduler=scheduler)
    finally:
        if bar is not None:
            bar.close()
    pr.wall_s = time.perf_counter() - wall0
    write_outputs(pr, out)
    return pr


def _run_cases(pr: PaperRun, runs: dict, jobs: list, est: dict, out: Path, pm, bar, log, client=None,
               workers=None, scheduler=None) -> None:
    """Run ``jobs`` (one per unique case of ``runs``) through the sweep executor and keep each
    result (saved in ``out/runs/<key>``) and its metrics in ``pr``; ``est``: each case's estimated
    simulated time [s], the unit of the bar ``bar`` (None: log one line per run)."""
    from ..sweep.executor import dask_client, execute

    density = {j.key: j.config.liquid_properties().density_kgpm3 for j in jobs}
    tanks = {j.key: j.config.params.tank for j in jobs}     # each run's vehicle's tank
    starts: dict = {}   # serial: the bar's position when a run began (it advances during the run)

    def progress_for(job):
        case = runs[job.key]
        starts[job.key] = bar.n if bar is not None else 0.0
        if bar is not None:
            bar.set_postfix_str(f"run {len(starts)}/{len(runs)}: {case.vehicle} {case.label}")
        return _RunProgress(bar, starts[job.key] + est[job.key])

    with dask_client(client, workers or (None if scheduler else 0), scheduler, log=log) as c:
        for i, outcome in enumerate(execute(jobs, c, pm=pm, progress_for=progress_for), 1):
            key, case, result = outcome.key, runs[outcome.key], outcome.result
            if bar is not None:   # the estimate was only an estimate: account the real length
                bar.update(max(0.0, starts.get(key, bar.n) + est[key] - bar.n))
                if c is not None:
                    bar.set_postfix_str(f"{i}/{len(runs)} runs done")
            if outcome.error is not None:
                pr.failures[key] = outcome.error
            if result is None:
                continue
            result.save(out / "runs" / key)
            pr.results[key] = result
            t = tanks[key]
            m = run_metrics(case, result, t.length_m, t.height_m, t.width_m, density[key], pr.traits)
            pr.metrics[key] = m
            stop = (f"stop {m['stop_time_s']:.2f} s / {m['stop_distance_m']:.2f} m"
                    if m.get("stop_distance_m") is not None else "no standstill")
            msg = f"[{i}/{len(runs)}] {case.vehicle} {case.label}: {stop}, wall {outcome.wall_s:.1f} s"
            if key in pr.failures:
                msg += f"  FAILED: {pr.failures[key]}"
            (bar.write if bar is not None else log)(msg)


def _report_from_saved(pr, runs, configs, out: Path) -> PaperRun:
    from ..sim.results import RunResult

    missing = [k for k in runs if not (out / "runs" / k / "series.csv").is_file()]
    if missing:
        raise InputError(f"--report-only: {len(missing)} run(s) missing in {out / 'runs'} "
                         f"(e.g. {missing[0]}); run without --report-only first")
    for key, case in runs.items():
        r = RunResult.load(out / "runs" / key)
        pr.results[key] = r
        t = configs[key].params.tank
        pr.metrics[key] = run_metrics(case, r, t.length_m, t.height_m, t.width_m,
                                      configs[key].liquid_properties().density_kgpm3, pr.traits)
        pr.wall_s += r.metrics.get("wall_time_s") or 0.0
        if r.error:
            pr.failures[key] = r.error
    rec = out / "recordings"
    for key in runs:
        if (rec / f"{key}.rrd").is_file():
            pr.recordings[key] = f"recordings/{key}.rrd"
    if not pr.recordings:
        pr.recording_note = "no recordings in this folder"
    write_outputs(pr, out)
    return pr


def _check_backend_options(pm, configs) -> None:
    """Build each distinct backend once (cheap) so that bad options fail before any run."""
    from ..plugins import create_backend
    from ..tank import tank_from_params

    seen = set()
    for cfg in configs:
        sig = (cfg.backend, tuple(sorted(cfg.backend_options.items())))
        if sig in seen:
            continue
        seen.add(sig)
        create_backend(cfg.backend, tank_from_params(cfg.params.tank, pm), cfg.liquid_properties(),
                       cfg.fill_ratio, pm=pm, **cfg.backend_options)


def write_outputs(pr: PaperRun, out: Path) -> None:
    from .figures import make_figures
    from .report_md import write_report

    out.mkdir(parents=True, exist_ok=True)
    (out / "figures").mkdir(exist_ok=True)
    (out / "data").mkdir(exist_ok=True)
    make_figures(pr, out, pr.traits)
    with open(out / "metrics.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["key", "vehicle", "backend", "moment_Nm", "fill_ratio", "dt_s", *METRIC_COLUMNS])
        for key, m in pr.metrics.items():
            w.writerow([key, m.get("vehicle"), m.get("backend"), m.get("moment_Nm"), m.get("fill_ratio"),
                        m.get("dt_s"), *[_csv(m.get(c)) for c in METRIC_COLUMNS]])
    from ..sim.results import to_jsonable
    summary = {"backends": pr.backends, "quick": pr.quick, "grid": pr.grid, "dt_s": pr.dt_s, "wall_s": pr.wall_s,
               "runs": pr.metrics, "failures": pr.failures, "recordings": pr.recordings}
    (out / "summary.json").write_text(json.dumps(to_jsonable(summary), indent=2) + "\n")
    write_report(pr, out, pr.traits)


def _csv(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return repr(v)
    return v
