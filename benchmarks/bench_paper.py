"""Wall time of ``tanksim paper`` (the default study) on local Dask workers, and where it goes.

Runs :func:`tanksim.report.paper.run_paper` as ``tanksim paper --workers 2`` does (the default
backends, grid and recordings) into a temporary folder and prints:

- the whole call's wall time, split into the runs (the cluster's start included) and the outputs
  (figures, data, REPORT.md);
- the sum of the runs' own wall times (by backend), the longest run, and the lower bound of the
  runs' part on N workers, max(sum / N, longest): how close the schedule came to it;
- the load average before and after (the machine may be shared).

``--order given`` starts the runs in the plan's order instead of longest first (the executor's
default, :func:`tanksim.sweep.executor.longest_first`), for a before/after comparison of the
schedule; ``--repeat`` runs the whole study several times and prints the median.

    python benchmarks/bench_paper.py [--workers 2] [--order cost|given] [--quick] [--repeat 1]

The kernels' numba caches are warmed first (one short run per backend in this process; the
workers load them from disk).

Measured, the two orders one after the other on the 2-core machine shared with other jobs (load
average 1.4 -> 4.7, so the runs themselves took about 1.4x a quiet machine's time), 98 runs:

    order           whole call  runs part  outputs  sum of runs  longest  bound  runs / bound
    plan order         208.9 s    204.7 s    4.2 s      357.2 s   27.6 s  178.6 s    1.15
    longest first      186.9 s    184.2 s    2.7 s      348.5 s   38.5 s  174.3 s    1.06

Started longest first, the 96x42 run no longer ends alone: 10.5 % less wall time; what is left
above the bound is the cluster's start and the runs' transfer.

With the 2-D solve's plane kernels (``tanksim_vof.mgflat``: the same numbers), back to back on a quiet
machine (load average 1.0 -> 2.6), the code before them, then after:

    code            whole call  runs part  sum of runs  vof runs  longest  bound  runs / bound
    before             108.6 s    106.7 s      201.9 s   189.6 s   24.7 s  100.9 s    1.06
    after               97.8 s     95.8 s      181.2 s   167.5 s   22.4 s   90.6 s    1.06

(96.8 s in a run just before, load 0.9 -> 2.2).

A case ran 1.15-1.25x slower on a Dask worker than in a plain process (a 64x28 vof stop: 2.0-2.2 s
against 1.7-1.85 s), its thread switching about 750 times per run: each wake-up of the worker's event
loop (Dask's statistical profiler every 10 ms, the 20 ms tick, the 100 ms memory monitor) takes the GIL
from the case and evicts its caches. The local cluster's workers now start with those slowed or off
(``tanksim.sweep.executor.WORKER_DASK_CONFIG``): about 55 switches, the plain process's time.
``--compare-dask-config --repeat 2``, alternately (load 0.5 -> 2.3):

    worker settings     whole call          sum of the runs' walls
    Dask's defaults        106.9 s (112.3, 101.5)      199.8 s
    tanksim's               90.5 s (89.9, 91.2)        168.9 s      ratio 1.18 (whole call and sum)

Then, one after the other (``--repeat 2`` each, load 0.5-0.7 -> 1.9-2.2; not alternated, so read the
steps, not the decimals):

    code                                         whole call  sum of runs  vof runs  longest  bound
    the worker settings                              89.1 s      164.9 s   153.0 s   19.3 s  82.4 s
    + the 2-D operator and CG's dot in one pass      78.5 s      145.7 s   134.1 s   18.7 s  72.8 s
    + the step size's maxima in one call             75.1 s      139.6 s   128.4 s   17.9 s  69.8 s

(each study 76.0 and 74.1 s for the last row.) Every result is bit-identical throughout: the paper
regression's vof case (tests/report/test_paper_regression.py) gives the very numbers of the code before
these changes (stop 87.63266540428256 m, peak F_Lx 18532.817594029842 N, mean 12307.061640932021 N).

A later session, this VM an AMD EPYC with AVX-512 that day, the code of the round above and the code after
the wheel step's and the vof backend's leaner Python, alternately (``--repeat 1`` each, load 0.6 -> 2.1):

    code            whole call   sum of runs  vof runs  longest  bound  runs / bound
    before          51.0, 50.2 s   93.1, 91.8 s  85.3, 84.5 s  11.3 s  46.5 s  1.07
    after           51.3, 50.2 s   93.5, 92.1 s  86.0, 84.9 s  11.5 s  46.8 s  1.07

The same within the noise: a coupled 64x28 stop alone ran 2.6 % faster and the vehicle step 7-8 %, too
little of the study to show. This machine ran the study 1.5x faster than the 75.1 s above; a new
clone's first ``make demo`` compiles the kernels as well (see README).
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from collections import defaultdict


def warm_up(backends) -> None:
    """One short run per backend (numba's on-disk caches compiled before the workers load them)."""
    from tanksim.sim.simulation import Simulation, SimulationConfig

    for backend in ("rigid", *backends):
        opts = {"grid": "16x8"} if backend == "vof" else {}
        Simulation(SimulationConfig(backend=backend, backend_options=opts, t_end_s=0.05, dt_s=0.003)).run()


def one_study(args) -> dict:
    import tanksim.sweep.executor as executor
    from tanksim.report.cases import DEFAULT_BACKENDS
    from tanksim.report.paper import run_paper

    backends = args.backends.split(",") if args.backends else list(DEFAULT_BACKENDS)
    original, original_config = executor.longest_first, executor.WORKER_DASK_CONFIG
    if args.order == "given":
        executor.longest_first = lambda jobs: list(range(len(jobs)))
    if getattr(args, "dask_defaults", False):
        executor.WORKER_DASK_CONFIG = {}
    try:
        with tempfile.TemporaryDirectory() as out:
            t0 = time.perf_counter()
            pr = run_paper(out, backends=backends, quick=args.quick, workers=args.workers, progress=False,
                           log=lambda msg: None)
            total = time.perf_counter() - t0
    finally:
        executor.longest_first, executor.WORKER_DASK_CONFIG = original, original_config
    walls = defaultdict(float)
    longest = ("", 0.0)
    for key, m in pr.metrics.items():
        w = float(pr.results[key].metrics.get("wall_time_s") or 0.0)
        walls[m.get("backend")] += w
        if w > longest[1]:
            longest = (key, w)
    run_sum = sum(walls.values())
    return {"total": total, "runs": pr.wall_s, "outputs": total - pr.wall_s, "sum": run_sum, "by_backend": walls,
            "longest": longest, "bound": max(run_sum / args.workers, longest[1]), "n": len(pr.metrics),
            "failures": len(pr.failures)}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--order", choices=("cost", "given"), default="cost",
                    help="start the runs longest first (cost, the default) or in the plan's order (given)")
    ap.add_argument("--backends", default=None, help="comma-separated (default: the paper's default backends)")
    ap.add_argument("--quick", action="store_true", help="the reduced (CI) study")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--compare-dask-config", action="store_true",
                    help="alternate the study with Dask's default worker settings and with tanksim's "
                         "(tanksim.sweep.executor.WORKER_DASK_CONFIG), --repeat rounds; print both and their ratio")
    args = ap.parse_args(argv)
    from tanksim.report.cases import DEFAULT_BACKENDS

    warm_up(args.backends.split(",") if args.backends else DEFAULT_BACKENDS)
    if args.compare_dask_config:
        compare_dask_config(args)
        return
    load0 = os.getloadavg()[0]
    rows = [one_study(args) for _ in range(args.repeat)]
    load1 = os.getloadavg()[0]
    med = {k: statistics.median(r[k] for r in rows) for k in ("total", "runs", "outputs", "sum", "bound")}
    last = rows[-1]
    print(f"tanksim paper{' --quick' if args.quick else ''} on {args.workers} local worker(s), runs started "
          f"{'longest first' if args.order == 'cost' else 'in the plan order'}; {last['n']} runs "
          f"({last['failures']} failed), {args.repeat} repeat(s), medians; load average {load0:.1f} -> {load1:.1f}")
    each = ", ".join(f"{r['total']:.1f}" for r in rows)
    print(f"whole call            {med['total']:7.1f} s   (each: {each})")
    print(f"  runs (cluster start) {med['runs']:7.1f} s")
    print(f"  outputs              {med['outputs']:7.1f} s   (figures, data, REPORT.md)")
    by_backend = ", ".join(f"{b} {w:.1f} s" for b, w in sorted(last["by_backend"].items()))
    print(f"sum of the runs' walls {med['sum']:7.1f} s   ({by_backend})")
    print(f"longest run            {last['longest'][1]:7.1f} s   ({last['longest'][0]})")
    print(f"lower bound of the runs' part on {args.workers} workers: {med['bound']:.1f} s; "
          f"the schedule took {med['runs'] / med['bound']:.2f}x that")


def compare_dask_config(args) -> None:
    """The whole study with Dask's default worker settings and with tanksim's, alternately."""
    load0 = os.getloadavg()[0]
    runs = {True: [], False: []}
    for _ in range(args.repeat):
        for defaults in (True, False):
            args.dask_defaults = defaults
            runs[defaults].append(one_study(args))
    load1 = os.getloadavg()[0]
    print(f"tanksim paper{' --quick' if args.quick else ''} on {args.workers} local worker(s), {args.repeat} "
          f"round(s) alternating, medians; load average {load0:.1f} -> {load1:.1f}")
    med = {d: {k: statistics.median(r[k] for r in rows) for k in ("total", "sum")} for d, rows in runs.items()}
    for d, name in ((True, "Dask's defaults"), (False, "tanksim's worker settings")):
        each = ", ".join(f"{r['total']:.1f}" for r in runs[d])
        print(f"  {name:26s} whole call {med[d]['total']:6.1f} s (each: {each}), sum of the runs' walls "
              f"{med[d]['sum']:6.1f} s")
    print(f"  ratio defaults / tanksim's: whole call {med[True]['total'] / med[False]['total']:.3f}, "
          f"sum of runs {med[True]['sum'] / med[False]['sum']:.3f}")


if __name__ == "__main__":
    main()
