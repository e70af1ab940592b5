"""Speed of the ``vof`` backend (issues 4 and 13): prints figures, asserts nothing.

Cases: box tank 4 m long, 2 m wide, 1.76 m high, half full of water, driven in 10 ms vehicle steps:

- 2-D x-z 128x56 over 8 s and 3-D 64x24x28 over 2 s: a 4 m/s^2 deceleration (ax = -4) held for
  3 s, then released; the 3-D case with the exact projection (mgcg, the default) and, beside it,
  the Dodd-Ferrante split solver (``split``), with the ratio of their wall times;
- 2-D y-z 64x64 (the cross-section) over 4 s: a 3 m/s^2 lateral acceleration (ay = 3) held for 2 s,
  in the box and in a circular tank of the box's section area (d = 2.121 m, cut cells).

    python benchmarks/bench_vof.py [--repeat 3]    # all cases, median wall time of --repeat runs
    python benchmarks/bench_vof.py --skip-3d       # 2-D only
    python benchmarks/bench_vof.py --solver split  # force one solver for every case

Prints wall seconds (median over --repeat), time steps taken (internal sub-steps), cell-updates
per second (cells x steps / wall s), wall seconds per simulated second and milliseconds per
step. The first call compiles the numba kernels (cached on disk); a warm-up run on a small grid
is done first so compile time is not counted.

Measured on the shared 2-core machine under a load average of ~6 (other jobs: about 3x an idle
machine's wall times; medians of 3, ``--repeat 3``):

      grid plane solver  sim s  wall s  steps  ms/step  cell-upd/s  PCG it  F max N
    128x56    xz   mgcg    8.0   51.56   4080    12.64   5.672e+05    16.6    44596
     64x64    yz   mgcg    4.0    4.98    879     5.66   7.232e+05    14.6    29514
  64x24x28   3-D   mgcg    2.0   56.79    517   109.85   3.915e+05    21.5    44428
  64x24x28   3-D  split    2.0   48.32    890    54.30   7.921e+05       -   100121

The circular tank in y-z 64x64 (cut cells, load ~3): 107.6 s wall, 24384 steps, 4.41 ms per step,
9.3e5 cell-updates/s, peak F_y 30.2 kN, volume error 3e-14: per step as cheap as the box's (4.08 ms),
but 28x as many steps, the smallest cut cells' Courant bound (a face's aperture over its cell's open
fraction) setting the step; merging small cells would lift it (not done).

The 3-D exact projection costs 1.18x the split solver's wall time here (fewer, longer steps: 10 ms
against 2.5 ms), and its peak force equals the 2-D model's (44.4 vs 44.6 kN) where the split's
carries its step-to-step noise (100 kN).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import math

from tanksim.fluid.contract import LIQUID_PRESETS, TankGeometry, TankMotion
from tanksim.tank import CircularShape
from tanksim.tank.sections import CircularSection
from tanksim_vof import VofBackend

TANK = TankGeometry(4.0, 2.0, 1.76)
CIRCULAR = CircularShape(CircularSection(math.sqrt(4.0 * 2.0 * 1.76 / math.pi)), 4.0)


def _backend(grid, solver, plane, tank):
    opts = {} if solver == "auto" else {"solver": solver}
    if plane is not None:
        opts["plane"] = plane
    b = VofBackend(tank, LIQUID_PRESETS["water"], 0.5, grid=grid, **opts)
    b.initialize(TankMotion.at_rest())
    return b


def _drive(b, t_end_s, dt_s, lateral):
    """The case's motion in dt_s calls; returns (peak |F|, time-mean F) of the driven force component [N]."""
    n = int(round(t_end_s / dt_s))
    f_max = 0.0
    f_sum = 0.0
    for i in range(n):
        t = (i + 1) * dt_s
        acc = [0.0, 3.0 if t <= 2.0 else 0.0, 0.0] if lateral else [-4.0 if t <= 3.0 else 0.0, 0.0, 0.0]
        loads = b.advance(TankMotion(time_s=t, acceleration_mps2=acc), dt_s)
        fc = float(loads.force_N[1 if lateral else 0])
        f_max = max(f_max, abs(fc))
        f_sum += fc
    return f_max, f_sum / n


def run(grid: str, t_end_s: float, solver: str, dt_s: float = 0.01, plane: str | None = None, tank=TANK) -> dict:
    b = _backend(grid, solver, plane, tank)
    t0 = time.perf_counter()
    f_max, f_mean = _drive(b, t_end_s, dt_s, plane == "yz")
    wall = time.perf_counter() - t0
    d = b.diagnostics()
    its = getattr(b.proj, "iterations", 0)
    return {"grid": grid, "tank": tank.name, "iterations_per_step": its / b.steps if its else float("nan"),
            "plane": plane or ("3-D" if grid.count("x") == 2 else "xz"), "solver": b.solver,
            "sim_s": t_end_s, "wall_s": wall, "steps": b.steps, "f_max_N": f_max, "f_mean_N": f_mean,
            "volume_error_rel": d["volume_error_rel"], "cells": b.grid.n_cells}


# the backend's per-step methods timed by --profile, in the order of a step
PHASES = (("_stable_dt", "step size (stable dt)"), ("_transport", "advection: vof + momentum transport + rho, mu"),
          ("_predict", "momentum predictor"), ("_project", "projection (pressure solve)"),
          ("_check", "checks (finite, bounds, volume)"), ("_step_loads", "loads (effective p + wall loads)"))


def profile(grid: str, t_end_s: float, solver: str = "auto", plane: str | None = None, tank=TANK) -> dict:
    """Wall seconds per phase of one case, timed with perf_counter around the backend's phase methods
    (wrapped on the instance); ``advance (rest)`` is advance's own Python (sub-stepping, history, snapshot)."""
    b = _backend(grid, solver, plane, tank)
    spent = {name: 0.0 for name, _ in PHASES}

    def timer(name, method):
        def timed(*args):
            t = time.perf_counter()
            try:
                return method(*args)
            finally:
                spent[name] += time.perf_counter() - t
        return timed

    for name, _ in PHASES:
        setattr(b, name, timer(name, getattr(b, name)))
    t0 = time.perf_counter()
    f_max, f_mean = _drive(b, t_end_s, 0.01, plane == "yz")
    wall = time.perf_counter() - t0
    its = getattr(b.proj, "iterations", 0)
    return {"wall_s": wall, "steps": b.steps, "spent": spent, "iterations": its, "cells": b.grid.n_cells,
            "f_max_N": f_max, "f_mean_N": f_mean}


def print_profile(grid, t_end_s, solver, plane):
    r = profile(grid, t_end_s, solver, plane)
    n = r["steps"]
    print(f"profile of {grid} {plane or ''} over {t_end_s} s: {n} steps, {r['cells']} cells, wall {r['wall_s']:.2f} s, "
          f"{1e3 * r['wall_s'] / n:.3f} ms/step, PCG it/step {r['iterations'] / n:.1f}, "
          f"F max {r['f_max_N']:.0f} N, F mean {r['f_mean_N']:.1f} N; load average {os.getloadavg()[0]:.1f}")
    print(f"{'phase':<48} {'s':>7} {'ms/step':>8} {'%':>5}")
    rest = r["wall_s"] - sum(r["spent"].values())
    for name, label in PHASES + (("rest", "advance (rest): sub-stepping, history, snapshot"),):
        t = rest if name == "rest" else r["spent"][name]
        print(f"{label:<48} {t:7.3f} {1e3 * t / n:8.3f} {100 * t / r['wall_s']:5.1f}")


def median_run(repeat: int, *args, **kw) -> dict:
    """The run with the median wall time of ``repeat`` runs (identical results: deterministic)."""
    runs = sorted((run(*args, **kw) for _ in range(repeat)), key=lambda r: r["wall_s"])
    r = runs[len(runs) // 2]
    r["wall_s"] = statistics.median(x["wall_s"] for x in runs)
    r["cell_updates_per_s"] = r["cells"] * r["steps"] / r["wall_s"]
    r["wall_per_sim_s"] = r["wall_s"] / r["sim_s"]
    r["ms_per_step"] = 1e3 * r["wall_s"] / r["steps"]
    return r


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--skip-3d", action="store_true", help="run only the 2-D cases")
    ap.add_argument("--solver", default="auto", choices=("auto", "mgcg", "exact", "split"),
                    help="pressure solver for every case; auto = the backend default (mgcg), split beside it in 3-D")
    ap.add_argument("--repeat", type=int, default=1, help="runs per case; the median wall time is printed")
    ap.add_argument("--profile", nargs="?", const="128x56", metavar="GRID",
                    help="only the per-phase breakdown of one case (default 128x56 x-z; a 'NYxNZ' grid with "
                         "--plane yz, or a 3-D grid)")
    ap.add_argument("--plane", choices=("xz", "yz"), default=None, help="the plane of the --profile case")
    ap.add_argument("--sim", type=float, default=None, help="simulated seconds of the --profile case (default 2)")
    args = ap.parse_args(argv)
    run("16x8", 0.05, args.solver)  # warm-up (numba compile / cache load)
    run("16x8", 0.05, args.solver, plane="yz")
    run("8x6x6", 0.05, "split")
    if args.profile:
        plane = "yz" if args.plane == "yz" else None
        print_profile(args.profile, args.sim or 2.0, args.solver, plane)
        return
    cases = [("128x56", 8.0, args.solver, None, TANK), ("64x64", 4.0, args.solver, "yz", TANK),
             ("64x64", 4.0, args.solver, "yz", CIRCULAR)]
    if not args.skip_3d:
        cases.append(("64x24x28", 2.0, args.solver, None, TANK))
        if args.solver == "auto":
            cases.append(("64x24x28", 2.0, "split", None, TANK))
    print(f"{'tank':>8} {'grid':>10} {'plane':>5} {'solver':>6} {'sim s':>6} {'wall s':>8} {'steps':>6} {'ms/step':>8} "
          f"{'cell-upd/s':>11} {'wall/sim':>8} {'PCG it':>6} {'F max N':>9} {'F mean N':>9} {'vol err':>9}")
    walls = {}
    for grid, t_end, solver, plane, tank in cases:
        r = median_run(args.repeat, grid, t_end, solver, plane=plane, tank=tank)
        walls[(grid, r["solver"])] = r["wall_s"]
        print(f"{r['tank']:>8} {r['grid']:>10} {r['plane']:>5} {r['solver']:>6} {r['sim_s']:6.1f} {r['wall_s']:8.2f} "
              f"{r['steps']:6d} "
              f"{r['ms_per_step']:8.2f} {r['cell_updates_per_s']:11.3e} {r['wall_per_sim_s']:8.2f} "
              f"{r['iterations_per_step']:6.1f} "
              f"{r['f_max_N']:9.0f} {r['f_mean_N']:9.1f} {r['volume_error_rel']:9.1e}", flush=True)
    if ("64x24x28", "mgcg") in walls and ("64x24x28", "split") in walls:
        print(f"3-D 64x24x28: exact projection (mgcg) / split wall time = "
              f"{walls[('64x24x28', 'mgcg')] / walls[('64x24x28', 'split')]:.2f}")


if __name__ == "__main__":
    main()
