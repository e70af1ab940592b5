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
    python benchmarks/bench_vof.py --profile [GRID] [--plane yz] [--sim 2] [--vehicle-dt 0.01]   # phases of one case

Prints wall seconds (median over --repeat), time steps taken (internal sub-steps), cell-updates
per second (cells x steps / wall s), wall seconds per simulated second and milliseconds per
step. The first call compiles the numba kernels (cached on disk); a warm-up run on a small grid
is done first so compile time is not counted.

Measured on the 2-core machine with the 3-D grids on numba's two threads and the 2-D solve's plane
kernels (``--repeat 3``, medians; load average 1.5-1.6):

    tank       grid plane solver  sim s   wall s  steps  ms/step  cell-upd/s wall/sim PCG it   F max N  F mean N   vol err
     box     128x56    xz   mgcg    8.0     9.45   4080     2.32   3.094e+06     1.18   16.6     44596   10008.8   6.6e-14
     box      64x64    yz   mgcg    4.0     1.15    879     1.31   3.124e+06     0.29   14.6     29514  -10543.6   4.9e-14
circular      64x64    yz   mgcg    4.0     1.62    901     1.80   2.274e+06     0.41    nan     30185  -10456.7  -3.5e-14
     box   64x24x28   3-D   mgcg    2.0     6.81    517    13.17   3.265e+06     3.40   17.6     44428   29921.7   9.7e-14
     box   64x24x28   3-D  split    2.0     4.47    890     5.03   8.559e+06     2.24    nan    100121   30951.6   4.4e-13

(An hour before, the same code but the momentum transport threaded too: 9.45, 1.13, 1.54, 6.75 and 4.35 s.)
With the threads alone (before the 2-D plane kernels; load 0.8-1.4): 10.11, 1.56, 1.46, 6.95 and 5.08 s.
The 2-D solve's plane kernels (``tanksim_vof.mgflat``: the x-z and y-z sweeps and operator without the
flat axis's loop, the same terms in the same order) keep every 2-D result to the last digit (the 128x56
forces to the 8 decimals printed, the y-z cases' to 10); on the captured solves of
``benchmarks/bench_multigrid.py``, old and new alternately (two rounds, load ~1.5): 64x28 0.390 / 0.553 ->
0.346 / 0.367 ms per solve, 128x56 1.430 / 1.515 -> 1.378 / 1.402 ms.

The 3-D rows on threads (``tanksim_vof.threads``, ``tanksim_vof.mgplanes``): the momentum predictor and
the box's VOF sweeps are threaded copies of the serial kernels (every cell and face computed as there:
bit-identical; the momentum transport and the cut-cell kernels stay serial, threaded they measured no
faster), and the pressure solve's Gauss-Seidel runs in two blocks of x-planes side by side
and their separator plane, a fixed cell order (the same 17.6 iterations per step; F max, F mean to the
8 decimals printed: 44428.27344623 N, 29921.72368219 N, as the lexicographic solve; the volume error 9.7e-14
instead of 1.4e-13). The 3-D exact case alternately on 2 and 1 threads (``numba.set_num_threads``, three
rounds, load 1.0-1.2): 7.23 / 7.22 / 8.70 s against 9.22 / 9.33 / 11.28 s, medians 7.23 vs 9.33 s (1.29x),
every result identical on 1 and 2 threads (with the momentum transport threaded as well, earlier: 6.57 vs
9.12 s; threading the transport measured no faster when alternated with the serial one, 7.47 vs 7.84 and
7.91 vs 7.99 s in two sessions of four rounds, within this machine's swings, and it doubled its compile
time, so it stays serial). On this VM the second core comes and goes: the same 2-thread case ran anywhere
from 6.1 to 9.6 s within an hour, and 28.5 s beside a test run (the threads wait for each other; on a
busy machine ``NUMBA_NUM_THREADS=1`` is the better choice). The 1-thread run (9.33 s) is below the serial
code's 10.13 s of the round before (another session; not analysed further). The
``--profile 64x24x28`` phases at 2 threads, serial before -> the final code (ms per step, load 0.8-1.2, two
runs): projection 11.6 -> 8.5 / 8.3 (fine-level Gauss-Seidel, restriction, prolongation and CG's vector
operations in the two blocks; the coarser levels below 4096 cells stay serial), advection 3.7 -> 2.1 / 2.1
(with the momentum transport threaded too it measured 2.9), predictor 1.46 -> 0.41 / 0.39, loads 0.78 ->
0.75 / 0.73; the whole step 18.2 -> 12.4 ms. The 2-D grids
keep the serial kernels and the lexicographic solve (threads measured on 128x56 x-z: 12.78 / 9.58 s
against 10.59 / 10.47 s, no gain; its projection is most of a step), so their results are bit for bit as
before (4080 steps, F max 44596.09213922 N, F mean 10008.79980940 N). A first, plane-zebra order (even
planes, then odd) took 22 instead of 20 iterations per solve on a synthetic 64x24x28 system (water below
mid-height, air above) and gained at most 1.15x per solve on 2 threads; the block order keeps the 20.

The round before (serial, load 0.4-0.9): 10.28, 1.17, 1.56, 10.13 and 6.59 s; before that (load 0.2-0.9,
the 3-D grids at rtol 1e-11) 10.77, 1.21, 1.88, 11.97 (21.5 PCG iterations per step) and 7.93 s. At the
start of that session, before the fused kernels and the merged cells, the 128x56 case took 34.9 s on the
same machine at load ~0.7 (4080 steps, the same F max): 3.7x now.
OpenFOAM's interFoam (v1912, serial) takes about 100 s on this machine for the same case and grid: 10.6x
this. The 3-D exact projection: 6.81 s (the aim 8 s; 56.8 s under load ~6 before the fused kernels). The
circular tank: 901 steps, 1.02x the box's (24384 and 107.6 s before
the small cut cells were merged, ``tanksim_vof.merging``; ``benchmarks/bench_cutcells.py`` compares the
two step bounds in one run). ("PCG it" is counted by the box's solver object only.)

Before and after the fused step kernels alone, run alternately in one session (two rounds, wall s, load ~4
then ~6; same steps, PCG iterations and F max to the last digit):

    case                 old round 1  new round 1   old round 2  new round 2
    128x56 x-z, 8 s           60.00        51.31         85.10        80.58
    64x64 y-z box, 4 s         7.44         5.85         13.01         8.41
    64x24x28 3-D, 2 s         36.11        25.66         73.73        57.11

The fused multigrid solve alone (``benchmarks/bench_multigrid.py``, the same captured systems timed old and
new alternately, load ~6): 128x56 4.40 -> 1.47 ms per solve (3.0x, 14.7 iterations either way), 64x24x28
30.6 -> 12.9 ms (2.4x).

Where the time goes (``--profile``: 128x56 x-z, the case's first 2 s, 1005 steps; perf_counter around the
backend's phase methods, wrapped on the instance; ms per step, load average ~4.5 on the shared machine, so
about 2-3x an idle machine's figures). Before: the same phases of commit f6a6d8a (its kernels wrapped in
the backend's namespace: predictor = its two predict_component calls, advection = the sweeps, the momentum
kernels and rho, mu, plus _step's Python between them):

    phase                                        before   after
    step size (_stable_dt)                         0.13    0.14
    advection: vof + momentum transport + rho, mu  0.85    0.70   one call per step (was 2 + 4 + 2 + numpy)
    momentum predictor                             3.06    0.42   one call (was 2); 10-13x per face
    projection (pressure solve, PCG it 16.0)      14.64   10.03   (not changed here; load-dependent)
    checks (finite, bounds, volume)                0.19    0.11   one pass, no temporaries
    loads (effective p + wall loads)               0.39    0.23
    advance (rest): sub-stepping, history          0.11    0.16
    all but the projection                         4.73    1.74

F max 44596 N and F mean 29966.4 N (x, over the 2 s) before and after: the fused kernels keep the
arithmetic and its order, so every result is bit-identical (checked on x-z, y-z, 3-D, upwind and cut-cell
runs against f6a6d8a). The predictor was slow because its inner loop picked one of u, v, w per face and
direction (``_vel(b, ...)``): numba reference-counts every array so bound, an atomic increment and
decrement per face; the fused kernel names the arrays and makes the axes compile-time constants. In the
same process on a quiet stretch (best of 15 batches, load ~3): predictor 0.12 ms, advection 0.27 ms
(two sweeps 0.09, four momentum transports 0.10), wall loads 0.05 ms, checks 0.03 ms per step: the
non-projection part of a 128x56 step adds up to ~0.6 ms with _stable_dt (0.02 ms) and advance's rest
(an estimate from these parts, not a whole run on an idle machine).

The 3-D exact projection with the multigrid's 3-D default tolerance, relative residual 1e-9 instead of
1e-11 (``tanksim_vof.multigrid.RTOL_3D``; 2-D grids keep 1e-11 and their results bit for bit), the table
above re-run with it alone (``--repeat 3``, load average 0.8-1.5, other benchmarks running; the 2-D rows the
same steps, iterations and forces as above):

    tank       grid plane solver  sim s   wall s  steps  ms/step  cell-upd/s wall/sim PCG it   F max N  F mean N   vol err
     box     128x56    xz   mgcg    8.0    11.98   4080     2.94   2.442e+06     1.50   16.6     44596   10008.8   6.6e-14
     box   64x24x28   3-D   mgcg    2.0    11.15    517    21.57   1.994e+06     5.58   17.6     44428   29921.7   1.4e-13
     box   64x24x28   3-D  split    2.0     7.54    890     8.47   5.078e+06     3.77    nan    100121   30951.6   4.4e-13

Before (commit 4fa1f75) and after, the 3-D mgcg case run alternately in one session (one process at a
time, load average 1.4-2.5 from other jobs; CPU s measured in rounds 4-6):

    round                  1      2      3      4      5      6      median
    before, wall s     13.24  14.11  13.26  13.59  12.23  12.73       13.25
    after, wall s      12.61  10.39  11.72  10.15   9.61  11.52       10.96   ratio 1.21
    before, CPU s                           13.49  12.19  12.68       12.68
    after, CPU s                            10.10   9.62  11.45       10.10   ratio 1.26

(the tolerance alone, commit 882c56d). With the 3-D solve's eight-lane reductions as well (the code as it
stands), alternately again, load 1.3-1.9:

    round                  1      2      3      median
    before, wall s     15.25  12.69  11.54       12.69
    after, wall s      11.52   9.79   9.72        9.79   ratio 1.30
    before, CPU s      15.09  12.60  11.47       12.60
    after, CPU s       11.44   9.72   9.69        9.72   ratio 1.30

and three rounds earlier under load 3.9-4.4, CPU s 13.69 11.51 11.35 -> 9.62 10.83 10.18 (ratio 1.13). The
captured solves alone at the same tolerance 1e-9, index-order vs eight-lane reductions: 1.04-1.07x. The
same steps, forces and volume error to all digits printed as with the tolerance alone (F max 44428.27344623
N, F mean 29921.72368219 N, volume error 1.4e-13). On this shared machine the ratio of two such runs swings
between 1.05 and 1.42 with the other jobs. The full table under load 5 (not quoted) gave the 2-D rows the
same steps, forces and volume errors as before to every digit.

``--profile 64x24x28 --sim 2`` alternately (the tolerance alone, two rounds, load 1.2-1.3): projection
17.79 / 15.75 -> 13.23 / 12.56 ms per step (1.3x; 21.5 -> 17.6 PCG iterations), the whole step 26.9 / 23.6
-> 21.0 / 19.9 ms (1.2x). Peak and mean force 44428.27344623 N and 29921.72368219 N against 44428.27344620 N
and 29921.72368220 N before (7e-13 and 2e-13 relative), volume error 1.4e-13 (4.4e-13 before). From 11.97 s
quiet that is ~9.2 s (the ratio 1.30 of the last session): the aim of 8 s is not reached. What was tried
beside it and did not pay, measured on 64x24x28 systems captured from this case:

- start values: the previous pressure leaves a residual of 1.0-1.2 |b| mid-run (the face coefficients at
  the moving interface change by up to the density ratio, and the air's 830x larger ones amplify the
  stale pressure there), so a linear extrapolation from the last two pressures (20.95 vs 20.97 iterations
  at 1e-11) and a column-wise rescaling of the previous pressure to the new face densities (19.3 vs 17.1
  at 1e-9) do not help;
- the smoother: omega 1.7 instead of 1.8, 16.6 vs 17.1 iterations (3 %); two sweeps 12.2 vs 21 iterations
  but ~1.2x the time per solve; damped Jacobi (two sweeps each side, weight 0.8, omega 1.5) on the fine
  level: 17.3 iterations, as many as Gauss-Seidel, and vectorisable and parallel, but only cheaper once
  the operator loop vectorises, which numba does not do for these loops (branch-free and flat-index
  variants measured no faster);
- the kernels: a two-line wavefront forward sweep (bit-identical), the prolongation fused into the
  backward sweep (slower: its gather pass stops vectorising), the momentum transport (9 sweeps per step,
  ~0.19 ms each) with hoisted bounds and unconditional loads: the same time. Eight-lane partial sums in
  the dot products and d . A d in the operator's pass take 4-7 % off a 64x24x28 solve, but on 2-D grids
  they move results (the 128x56 case's violent late phase amplifies the round-off: 4886 steps instead of
  4080 and 14.3 s), so they ran on 3-D grids only (the figures of that round; the threaded solve's
  plane-ordered sums replaced them).

The 3-D exact projection's peak force equals the 2-D model's (44.4 vs 44.6 kN) where the split solver's
carries its step-to-step noise (100 kN); its wall time was 1.18x the split's under a steady load, 3.6x in
a run with loads swinging, and 1.37x in the table at the top (the split's 2.5 ms steps have no pressure
iterations).

A later session, on this VM as an AMD EPYC with AVX-512 (``--repeat 3``, load 1.4-1.9), the code unchanged
for these cases: 128x56 x-z 5.32 s (4080 steps, 16.6 PCG it, F max 44596 N, F mean 10008.8 N), y-z box
0.66 s, circular 0.89 s, 3-D exact 3.58 s and split 3.32 s (1.08x), every force as printed before: the
machine, not the code, ran 1.6-1.8x faster than in the table at the top. In a coupled 64x28 stop at the
paper's 3 ms calls a third of the backend's Python between its kernels went: the step size's body-force
bound (numpy norms, ~3 us) only when a call takes a step (a call that falls inside a step taken ahead
needs none), the call's body terms handed to the step loads instead of recomputed, the 2-D column's
inertia moment in one compiled call instead of ~8 us of Python, dt's check a comparison first: the same
numbers (fields and loads of five runs, x-z, y-z, box and circular, rotating motions, against the code
before), 0.577 -> 0.562 s for 6 s simulated (four alternated rounds, 2.6 %), within the noise of the
paper study (``bench_paper.py``: 51.0 / 50.2 s before, 51.3 / 50.2 s after, alternated). Left as they
are: the wall-load kernel's loop over every cell (the air's weight and the flat axis's column, ~21 us on
64x28: a chain of additions in cell order, which fixes its numbers), the field scan (~12 us) and the
rollback snapshot (~5 us) per step.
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


def profile(grid: str, t_end_s: float, solver: str = "auto", plane: str | None = None, tank=TANK,
            vehicle_dt_s: float = 0.01) -> dict:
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
    f_max, f_mean = _drive(b, t_end_s, vehicle_dt_s, plane == "yz")
    wall = time.perf_counter() - t0
    its = getattr(b.proj, "iterations", 0)
    return {"wall_s": wall, "steps": b.steps, "spent": spent, "iterations": its, "cells": b.grid.n_cells,
            "f_max_N": f_max, "f_mean_N": f_mean}


def print_profile(grid, t_end_s, solver, plane, vehicle_dt_s=0.01):
    r = profile(grid, t_end_s, solver, plane, vehicle_dt_s=vehicle_dt_s)
    n = r["steps"]
    print(f"profile of {grid} {plane or ''} over {t_end_s} s in {vehicle_dt_s * 1e3:g} ms calls: {n} steps, "
          f"{r['cells']} cells, wall {r['wall_s']:.2f} s, "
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
    ap.add_argument("--vehicle-dt", type=float, default=0.01, metavar="S",
                    help="the --profile case's call interval (a vehicle step) [s] (default 0.01; the paper: 0.003)")
    args = ap.parse_args(argv)
    run("16x8", 0.05, args.solver)  # warm-up (numba compile / cache load)
    run("16x8", 0.05, args.solver, plane="yz")
    run("8x6x6", 0.05, "split")
    if args.profile:
        plane = "yz" if args.plane == "yz" else None
        print_profile(args.profile, args.sim or 2.0, args.solver, plane, args.vehicle_dt)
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
