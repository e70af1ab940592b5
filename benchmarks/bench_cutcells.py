"""Steps and wall time of the ``vof`` backend in curved tanks, with and without small-cell merging (prints only).

"old" is the bound of before :mod:`tanksim_vof.merging` (the largest speed times the largest a_f / theta of
the grid, no merging), switched back on the same backend object; "new" is the default (merged small cells,
per-face bound). Both run alternately, ``--repeat`` times each; the wall ratio is of the medians.

Cases (water, half full, 10 ms vehicle steps): the circular tank of the box's section area (d = 2.121 m,
length 4 m) in the y-z plane on 64x64, 3 m/s^2 lateral for 2 s then free, 4 s (``benchmarks/bench_vof.py``'s
case); with ``--more`` also x-z 128x56 braking (4 m/s^2 for 3 s, 4 s) and 3-D 32x24x24 lateral (1 s).

    python benchmarks/bench_cutcells.py [--repeat 3] [--more] [--skip-yz] [--new-only]

Measured on the shared 2-core machine (one run each, load average 4-7: wall ratios within a run only):

      case      grid  old steps  new steps  steps old/new  wall old/new
    circ y-z     64x64     24384        901          27.1          34.9   (box y-z 64x64: 879 steps)
    circ x-z    128x56      2958       2670           1.11          1.06   (box x-z 128x56: 2641 steps)
    circ 3-D  32x24x24       308        100           3.08          3.03   (new: the 10 ms max_dt_s cap)

Volume error 3.7e-14 (y-z, 4 s; 9e-14 3-D), fractions within [0, 1] to 2e-16 in every case. Before, the step was set
by the advection Courant bound max|u| * max(a_f / theta) = 39.9 max|u| (y-z 64x64; 6.2 on 32x24x24, 1.49 on
x-z 128x56); the gravity-wave term alone allows 28 ms and the viscous term is 5e-5 of the advective one.
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

from tanksim.fluid.contract import LIQUID_PRESETS, TankGeometry, TankMotion
from tanksim.tank import CircularShape
from tanksim.tank.sections import CircularSection
from tanksim_vof import VofBackend

BOX = TankGeometry(4.0, 2.0, 1.76)
CIRCULAR = CircularShape(CircularSection(math.sqrt(4.0 * 2.0 * 1.76 / math.pi)), 4.0)


def run(tank, grid: str, t_end_s: float, plane: str | None, lateral: bool, old: bool, dt_s: float = 0.01) -> dict:
    opts = {"plane": plane} if plane else {}
    b = VofBackend(tank, LIQUID_PRESETS["water"], 0.5, grid=grid, **opts)
    b.initialize(TankMotion.at_rest())
    if old and b.geo is not None:
        b.vof.merging = None        # no redistribution in the sweeps
        b._face_courant = None      # the global bound: max |u| times the largest a_f / theta
    worst = 0.0
    t0 = time.perf_counter()
    for i in range(int(round(t_end_s / dt_s))):
        t = (i + 1) * dt_s
        acc = [0.0, 3.0 if t <= 2.0 else 0.0, 0.0] if lateral else [-4.0 if t <= 3.0 else 0.0, 0.0, 0.0]
        b.advance(TankMotion(time_s=t, acceleration_mps2=acc), dt_s)
        worst = max(worst, abs(b.diagnostics()["volume_error_rel"]))
    wall = time.perf_counter() - t0
    d = b.diagnostics()
    return {"steps": b.steps, "wall_s": wall, "vol_err": worst, "fmin": d["volume_fraction_min"],
            "fmax": d["volume_fraction_max"]}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--more", action="store_true", help="also an x-z and a 3-D circular case")
    ap.add_argument("--new-only", action="store_true", help="skip the old bound (slow)")
    ap.add_argument("--skip-yz", action="store_true", help="skip the two y-z cases (with --more: x-z and 3-D only)")
    args = ap.parse_args(argv)
    run(CIRCULAR, "16x16", 0.05, "yz", True, False)  # warm-up (numba compile / cache load)
    cases = [("box y-z", BOX, "64x64", 4.0, "yz", True), ("circ y-z", CIRCULAR, "64x64", 4.0, "yz", True)]
    if args.skip_yz:
        cases = []
    if args.more:
        cases += [("circ x-z", CIRCULAR, "128x56", 4.0, None, False),
                  ("circ 3-D", CIRCULAR, "32x24x24", 1.0, None, True)]
    print(f"{'case':>9} {'grid':>9} {'mode':>4} {'steps':>6} {'wall s':>8} {'max vol err':>11} {'f min':>9} "
          f"{'f max':>12}")
    for name, tank, grid, t_end, plane, lateral in cases:
        modes = ("new",) if (args.new_only or tank is BOX) else ("old", "new")
        res = {m: [] for m in modes}
        for _ in range(args.repeat):
            for m in modes:
                res[m].append(run(tank, grid, t_end, plane, lateral, m == "old"))
        for m in modes:
            r = res[m][0]
            w = statistics.median(x["wall_s"] for x in res[m])
            print(f"{name:>9} {grid:>9} {m:>4} {r['steps']:6d} {w:8.2f} {r['vol_err']:11.1e} {r['fmin']:9.1e} "
                  f"{r['fmax']:12.10f}", flush=True)
        if len(modes) == 2:
            so, sn = res["old"][0]["steps"], res["new"][0]["steps"]
            wo = statistics.median(x["wall_s"] for x in res["old"])
            wn = statistics.median(x["wall_s"] for x in res["new"])
            print(f"{name:>9}: steps old/new = {so / sn:.2f}, wall old/new = {wo / wn:.2f}", flush=True)


if __name__ == "__main__":
    main()
