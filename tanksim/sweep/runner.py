"""A whole sweep: expand the spec, skip what a resumed sweep already has, run the rest, write the table.

Output folder (``tanksim sweep SPEC --out DIR``)::

    results.csv        one row per case: key, status, error, parameters, summary metrics
    results.parquet    the same table (if pyarrow is installed; written when the sweep ends)
    runs/<key>/        series.csv, metrics.json, config.json of each case (RunResult.save)
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ..errors import InputError
from ..sim.results import to_jsonable
from .cost import run_costs
from .executor import Job, cluster_threads, dask_client, execute
from .progress import CaseProgress
from .spec import load_spec
from .table import ResultsTable

RESULTS_CSV = "results.csv"
RUNS_DIR = "runs"


def run_sweep(spec, client=None, out_dir=None, resume: bool = False, workers: int | None = None,
              scheduler: str | None = None, progress: bool | None = None, log=None):
    """Run the sweep ``spec`` (a TOML path, a dict or a SweepSpec) and return its table: a
    pandas.DataFrame if pandas is installed, else a list of dicts (one per case, see
    :mod:`tanksim.sweep.table`). ``client``: a ``distributed.Client`` to run on (e.g. a notebook's);
    without one, ``scheduler`` (address of an existing cluster) or a local cluster of ``workers``
    processes (default one per core; 0: in this process). ``out_dir``: write results.csv and
    runs/<key>/ there (None: nothing is written); ``resume``: keep the cases ``out_dir`` already
    has whose saved config equals this spec's, run the others."""
    return sweep(spec, client, out_dir, resume, workers, scheduler, progress, log).frame()


def sweep(spec, client=None, out_dir=None, resume=False, workers=None, scheduler=None, progress=None,
          log=None) -> ResultsTable:
    """:func:`run_sweep`, returning the :class:`~tanksim.sweep.table.ResultsTable` itself."""
    log = log or (lambda msg: print(msg, file=sys.stderr))
    spec = load_spec(spec)
    cases = spec.expand()
    out = Path(out_dir) if out_dir is not None else None
    table = ResultsTable(out / RESULTS_CSV if out else None, [c.key for c in cases], spec.param_names())
    if out is not None:
        if out.exists() and not out.is_dir():
            raise InputError(f"--out {str(out)!r} exists and is not a folder")
        if (out / RESULTS_CSV).exists() and not resume:
            raise InputError(f"--out {str(out)!r} already holds a sweep ({RESULTS_CSV}): give --resume to "
                             "continue it, or another folder")
        (out / RUNS_DIR).mkdir(parents=True, exist_ok=True)
    kept = _finished(table, cases, out) if resume else {}
    for row in kept.values():
        table.rows[row["key"]] = row
    todo = [c for c in cases if c.key not in kept]
    for case in todo:
        if case.config is None:   # rejected by run's checks: a failed case, nothing to run
            table.add(case.key, case.params, case.error, None)
    costs = run_costs({c.key: c.config for c in todo if c.config is not None})
    jobs = [Job(c.key, c.config, cost=costs[c.key]) for c in todo if c.config is not None]
    params = {c.key: c.params for c in cases}
    if resume:
        log(f"sweep: {len(kept)} of {len(cases)} case(s) already done, {len(jobs)} to run")
    table.write_csv()
    bar = CaseProgress(len(cases), skipped=len(kept) + len(todo) - len(jobs), enabled=progress)
    try:
        if jobs:
            with dask_client(client, workers, scheduler, log=bar.write) as c:
                slots = cluster_threads(c)
                in_flight = len(jobs)
                bar.set_running(min(in_flight, slots))
                for i, outcome in enumerate(execute(jobs, c), 1):
                    in_flight -= 1
                    if outcome.result is not None and out is not None:
                        outcome.result.save(out / RUNS_DIR / outcome.key)
                    metrics = outcome.result.metrics if outcome.result is not None else None
                    table.add(outcome.key, params[outcome.key], outcome.error, metrics)
                    bar.finished(outcome.ok, min(in_flight, slots))
                    bar.write(f"[{i}/{len(jobs)}] {outcome.key}: "
                              + ("ok" if outcome.ok else f"FAILED: {outcome.error}") + f" ({outcome.wall_s:.1f} s)")
    finally:
        bar.close()
        table.write_parquet()
    return table


def _finished(table: ResultsTable, cases, out: Path | None) -> dict:
    """Rows of an earlier sweep in ``out`` to keep: finished without error, and the run saved in
    runs/<key>/ with the same configuration as this spec's case (failed cases run again)."""
    if out is None:
        raise InputError("--resume needs --out (the folder of the sweep to continue)")
    old = table.read_existing()
    keep = {}
    for case in cases:
        row = old.get(case.key)
        if row is None or row.get("status") != "ok" or case.config is None:
            continue
        saved = out / RUNS_DIR / case.key / "config.json"
        try:
            config = json.loads(saved.read_text())["config"]
        except (OSError, ValueError, KeyError):
            continue
        if config == json.loads(json.dumps(to_jsonable(case.config.as_dict()))):
            keep[case.key] = {**row, **case.params}
    return keep
