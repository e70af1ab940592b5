"""Cost of the ``vof`` backend's exact projection solve (issue 16): prints figures, asserts nothing.

The pressure systems are captured from a run of the benchmark case (box tank 4 x 2 x 1.76 m half full
of water, 4 m/s^2 deceleration from rest, 10 ms vehicle steps): the density, right-hand side and
initial guess of every projection of the first ``--capture`` seconds. Each is then solved by the
multigrid PCG of :mod:`tanksim_vof.multigrid` in its fused form (``fused=True``, the default: three
numba calls per solve) and in the reference form (``fused=False``: the V-cycle driven level by level
from Python), alternately, ``--repeat`` times; the medians are printed with their ratio, per solve and
per PCG iteration. ``--full`` also times whole runs (128x56 over 8 s, 64x24x28 over 2 s) with either
form, one after the other, and prints their wall and CPU times, the CPU time spent in the projection
per step, and the ratios.

    python benchmarks/bench_multigrid.py [--grids 128x56 64x24x28] [--capture 0.5] [--repeat 5] [--full]

The solve times are CPU seconds of this process (less disturbed by other jobs than wall seconds on a
shared machine), the whole runs print both; quote the load average (printed) beside them and compare
only the ratios measured in one run. A 3-D grid's fused solve runs on numba's threads
(:mod:`tanksim_vof.mgplanes`), whose CPU seconds count every thread: for it a last line compares, in
wall seconds, the threaded solve with the lexicographic fused solve (``MultigridPCG.blocks = False``).

Measured on the shared 2-core machine (load average ~6, other benchmarks running; ``--repeat 3 --full``):

      grid solves it/solve   ref ms fused ms ref us/it fused us/it  ratio
    128x56    111     14.7    4.401    1.467     299.0        99.6   3.00
  64x24x28     71     21.1   30.617   12.865    1448.2       608.5   2.38

      grid  sim s  steps it/step CPU s ref  fused ratio proj ms/step ref  fused ratio
    128x56    8.0   4080    16.6     32.32  19.51  1.66            5.525  2.210  2.50
  64x24x28    2.0    517    21.5     29.58  18.93  1.56           35.180 15.497  2.27

(wall seconds 68.4 / 51.4 and 79.7 / 40.9: under that load about twice the CPU seconds). The
per-iteration ratio varied between runs under load (128x56: 2.5-3.6, 64x24x28: 1.6-2.4).

These figures are at the relative residual 1e-11 on either grid, the default then; 3-D grids now default
to 1e-9 (``tanksim_vof.multigrid.RTOL_3D``): 64x24x28 17.1 instead of 21.1 iterations per captured solve
(the case's first 1 s; the whole 2 s run 17.6 instead of 21.5 per step). Eight-lane partial sums in the
3-D iterations' reductions gave 1.04-1.07x per solve (captured systems, load ~1.7); the threaded solve
replaced them. With it (``--repeat 3``, load 1.45):

      grid solves it/solve   ref ms fused ms ref us/it fused us/it  ratio max |dx|/|x|
    128x56    111     14.7    4.037    1.392     274.3        94.6   2.90      3.3e-16
  64x24x28     71     17.2   25.716   16.063    1501.5       935.6   1.60      1.8e-12
  64x24x28 wall ms per solve: lexicographic 11.530 (17.1 it), threads 8.716 (17.2 it): ratio 1.32

(the fused 3-D row in CPU seconds, which count both threads).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np

from tanksim.fluid.contract import LIQUID_PRESETS, TankGeometry, TankMotion
from tanksim_vof import VofBackend

TANK = TankGeometry(4.0, 2.0, 1.76)


def _backend(grid):
    b = VofBackend(TANK, LIQUID_PRESETS["water"], 0.5, grid=grid)
    b.initialize(TankMotion.at_rest())
    return b


def _motion(i, dt_s):
    t = (i + 1) * dt_s
    return TankMotion(time_s=t, acceleration_mps2=[-4.0 if t <= 3.0 else 0.0, 0.0, 0.0])


def capture(grid: str, t_end_s: float, dt_s: float = 0.01) -> list:
    """(rho, b, x0) of every projection solve of a run of ``t_end_s`` seconds."""
    b = _backend(grid)
    mg = b.proj.mg
    systems = []
    solve = mg.solve

    def recording(rho, rhs, x):
        systems.append((rho.copy(), rhs.copy(), x.copy()))
        return solve(rho, rhs, x)

    mg.solve = recording
    for i in range(int(round(t_end_s / dt_s))):
        b.advance(_motion(i, dt_s), dt_s)
    return systems


def time_solves(mg, systems, clock=time.process_time) -> tuple[float, int]:
    """Seconds (``clock``: CPU by default) and PCG iterations of solving every captured system once."""
    its = 0
    xs = [x.copy() for _, _, x in systems]
    t0 = clock()
    for (rho, rhs, _), x in zip(systems, xs):
        its += mg.solve(rho, rhs, x)
    return clock() - t0, its


def time_threads(grid, systems, spacing, repeat) -> None:
    """A 3-D grid's default solve on numba's threads (:mod:`tanksim_vof.mgplanes`) against the lexicographic
    fused solve, alternately, in wall seconds: the medians, their ratio and the iterations per solve."""
    from tanksim_vof.multigrid import MultigridPCG
    shape = systems[0][0].shape
    forms = {"lexicographic": MultigridPCG(shape, spacing), "threads": MultigridPCG(shape, spacing)}
    forms["lexicographic"].blocks = False
    times = {k: [] for k in forms}
    its = {}
    for _ in range(repeat):
        for k, mg in forms.items():
            t, its[k] = time_solves(mg, systems, time.perf_counter)
            times[k].append(t)
    n = len(systems)
    tl, tt = statistics.median(times["lexicographic"]), statistics.median(times["threads"])
    print(f"{grid:>10} wall ms per solve: lexicographic {1e3 * tl / n:.3f} ({its['lexicographic'] / n:.1f} it), "
          f"threads {1e3 * tt / n:.3f} ({its['threads'] / n:.1f} it): ratio {tl / tt:.2f}", flush=True)


def full_run(grid: str, t_end_s: float, fused: bool, dt_s: float = 0.01) -> tuple[float, float, float, int, float]:
    """Wall and CPU seconds, CPU seconds in the projection, steps and PCG iterations per step of one whole run."""
    b = _backend(grid)
    b.proj.mg.fused = fused
    project = b.proj.project
    spent = [0.0]

    def timed(*args):
        c = time.process_time()
        p = project(*args)
        spent[0] += time.process_time() - c
        return p

    b.proj.project = timed
    t0, c0 = time.perf_counter(), time.process_time()
    for i in range(int(round(t_end_s / dt_s))):
        b.advance(_motion(i, dt_s), dt_s)
    return time.perf_counter() - t0, time.process_time() - c0, spent[0], b.steps, b.proj.iterations / b.steps


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grids", nargs="+", default=["128x56", "64x24x28"])
    ap.add_argument("--capture", type=float, default=0.5, help="simulated seconds whose solves are captured")
    ap.add_argument("--repeat", type=int, default=5, help="alternating timings of each form; medians printed")
    ap.add_argument("--full", action="store_true", help="also time whole runs (128x56 8 s, 64x24x28 2 s)")
    args = ap.parse_args(argv)
    from tanksim_vof.multigrid import MultigridPCG
    capture("16x8", 0.05)  # warm-up (numba compile / cache load)
    print(f"load average {os.getloadavg()[0]:.2f}")
    print(f"{'grid':>10} {'solves':>6} {'it/solve':>8} {'ref ms':>8} {'fused ms':>8} {'ref us/it':>9} "
          f"{'fused us/it':>11} {'ratio':>6} {'max |dx|/|x|':>12}")
    for grid in args.grids:
        systems = capture(grid, args.capture)
        rho0 = systems[0][0]
        b = _backend(grid)
        forms = {f: MultigridPCG(rho0.shape, b.grid.spacing, fused=f) for f in (False, True)}
        time_solves(forms[True], systems[:2])
        times = {False: [], True: []}
        its = {}
        for _ in range(args.repeat):
            for f in (False, True):
                t, its[f] = time_solves(forms[f], systems)
                times[f].append(t)
        rho, rhs, x0 = systems[len(systems) // 2]
        xr, xf = x0.copy(), x0.copy()
        forms[False].solve(rho, rhs, xr)
        forms[True].solve(rho, rhs, xf)
        dx = float(np.abs((xr - xr.mean()) - (xf - xf.mean())).max() / np.abs(xr - xr.mean()).max())
        n = len(systems)
        tr, tf = statistics.median(times[False]), statistics.median(times[True])
        print(f"{grid:>10} {n:6d} {its[True] / n:8.1f} {1e3 * tr / n:8.3f} {1e3 * tf / n:8.3f} "
              f"{1e6 * tr / its[False]:9.1f} {1e6 * tf / its[True]:11.1f} {tr / tf:6.2f} {dx:12.1e}", flush=True)
        if its[False] != its[True]:
            print(f"{'':>10} iterations per solve: reference {its[False] / n:.2f}, fused {its[True] / n:.2f}")
        if forms[True].blocks:
            time_threads(grid, systems, b.grid.spacing, args.repeat)
    if args.full:
        print(f"load average {os.getloadavg()[0]:.2f}")
        print(f"{'grid':>10} {'sim s':>6} {'steps':>6} {'it/step':>7} {'wall s ref':>10} {'fused':>6} {'ratio':>5} "
              f"{'CPU s ref':>9} {'fused':>6} {'ratio':>5} {'proj ms/step ref':>16} {'fused':>6} {'ratio':>5}")
        for grid, t_end in (("128x56", 8.0), ("64x24x28", 2.0)):
            ref = full_run(grid, t_end, False)
            new = full_run(grid, t_end, True)
            n = new[3]
            print(f"{grid:>10} {t_end:6.1f} {n:6d} {new[4]:7.1f} {ref[0]:10.2f} {new[0]:6.2f} {ref[0] / new[0]:5.2f} "
                  f"{ref[1]:9.2f} {new[1]:6.2f} {ref[1] / new[1]:5.2f} {1e3 * ref[2] / ref[3]:16.3f} "
                  f"{1e3 * new[2] / n:6.3f} {ref[2] / new[2]:5.2f}", flush=True)
        print(f"load average {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
