"""Parameter sweeps: many independent runs of one base configuration, in this process or on Dask.

- :mod:`~tanksim.sweep.spec`: the spec (``tanksim run``'s options as keys: a base, axes, cases)
  and its expansion into cases, each configured through ``tanksim run``'s parser;
- :mod:`~tanksim.sweep.keys`: case keys from the varying parameters;
- :mod:`~tanksim.sweep.executor`: running jobs serially or on a Dask cluster (also used by
  ``tanksim paper``);
- :mod:`~tanksim.sweep.cost`: each run's estimated cost, which orders the runs on a cluster;
- :mod:`~tanksim.sweep.table`: results.csv / results.parquet;
- :mod:`~tanksim.sweep.progress`: the bar over cases;
- :mod:`~tanksim.sweep.runner`: :func:`run_sweep`, the whole sweep.

``run_sweep`` and ``load_spec`` are importable from here (loaded on first use, so that the
executor can be imported without the CLI's parser).
"""

from __future__ import annotations

__all__ = ["run_sweep", "load_spec"]


def __getattr__(name):
    if name == "run_sweep":
        from .runner import run_sweep

        return run_sweep
    if name == "load_spec":
        from .spec import load_spec

        return load_spec
    raise AttributeError(f"module 'tanksim.sweep' has no attribute {name!r}")
