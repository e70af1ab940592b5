"""Real-time factor of coupled vehicle runs (rigid backend).

1. the paper's tractor-semitrailer (3 axles) braking: 10 s simulated at dt = 1 ms, 5000 N m
   per wheel from t = 0.5 s, 1/2 fill; the same at dt = 3 ms (the paper study's step);
2. the tanker-5axle preset (5 axles) in a lane change: 10 s at dt = 1 ms and 20 m/s held, its
   design loading (petrol, fill 0.84) as rigid cargo, a one-period sine steer of 0.75 degrees
   at the front wheels over 4 s from t = 1 s (open loop: the tractor ends about 3.6 m to the
   side, peak roll about 2 degrees).

Prints for each the median over --repeat runs of: wall time, real-time factor (simulated s
per wall s), and the wall time per step spent in the per-step Python coupling (the whole
pre-step function: state read, wheel/tire kernel, loads, fluid backend, recording, metrics)
versus inside Exudyn's solver. ``--phases`` also times each phase of one coupled step in
isolation (best of several repeats, warm caches: a lower bound of its cost inside a run).
Timings on a shared machine are noisy: read the medians, compare before/after in one session.

Where the time goes (3-axle braking, dt = 1 ms, this 2-core machine shared with other jobs):

* Exudyn's solver: about 42 us per step quiet. Its own timers (SimulationSettings.show.computationTime,
  ``.statistics``): besides the Python pre-step function, the ODE2 right-hand side (connectors,
  loads, gravity) is about half of its time, the constraints' reaction forces a fifth, the mass
  matrix, AE residual and Newton increments the rest; two Jacobians and factorisations per run.
  It makes 2.12 modified-Newton iterations per step (1.0 with the loads held fixed: 25 us per
  step, so each further iteration costs about 14 us; the changing loads cost iterations, not
  overhead). Nothing that leaves the results alone pays: EXUdense instead of EigenDense, sensors
  and solution output off, one thread (already) are within the noise. Of the levers that change
  results, Tait-Bryan (RotationRxyz) nodes instead of Euler parameters drop the five EP
  constraints but not the time (25.1 vs 24.7 us best, loads fixed), relativeTolerance 1e-3
  instead of 1e-4 cuts the iterations only to 1.98 per step (6 %) and moves the stop distance by
  4e-5; the absolute tolerance does not bind. Left as it was: this is the floor (24x real time
  with no Python at all).
* the Python coupling: 39 us per step in a quiet run before this round (12.4x real time, 34.1x
  at 3 ms). Per phase, each timed alone mid-stop (``--phases``, warm caches, load about 1.4;
  before -> after in the same session): the state kernel with its three Exudyn reads
  4.7 (its constant arguments packed into two arrays: 9 arguments instead of 14); the driver
  1.1 -> 0.8 (an unmodified OpenLoopDriver's tables are read directly, the per-wheel brake array
  rebuilt only when the table's value changes); the wheel/tire kernel 8.1 -> 7.6 (pac2002's
  force kernel split into what depends on load, slip angle and speed, prepared once per wheel,
  and what on the slip, evaluated 5 to 8 times by the spin solve; an unbraked turning wheel
  skips the stick test: 5.7 -> 4.7 evaluations per wheel and step in the lane change); the six
  axle-load writes 3.9 (numpy views are the fastest argument Exudyn takes; lists are slower);
  the fluid backend and its loads 3.1 -> 1.0 (the rigid backend's loads are its frozen cargo's,
  already computed by the state kernel: not called); one sample row 4.4 every 5 steps; the whole
  coupled step without a sample 27.4 -> 24.7. Inside a run every Python operation costs two to
  three times that (the solver's work between steps evicts the caches).
* figures of one session, 5 interleaved passes of the three cases (load 1.1 to 1.2: another job
  on the other core), before -> after, median (best) real-time factor and per-step Python /
  Exudyn of the median run: 3-axle 1 ms 9.4x (12.6x) -> 12.9x (14.5x), 52.5 / 53 -> 34.4 / 43 us
  (best runs: 38.8 / 41 -> 29.2 / 40 us); 3 ms 29.7x (34.1x) -> 33.8x (41.2x), Python 50.3 ->
  40.0 us; 5-axle 7.5x (8.0x) -> 8.3x (8.8x), Python 52.9 -> 40.6 us. All results bit-identical.
* a quiet machine afterwards (``--repeat 7``, load 0.2-0.4): 3-axle 1 ms 14.0x (best 14.3x), 31.3 us
  Python + 40.1 us Exudyn per step; 3 ms 36.8x (38.0x), 35.6 + 45.9 us; 5-axle 8.8x (8.9x), 37.3 +
  75.8 us. The aims (18x, 40x) are not reached: at 1 ms Exudyn's 40 us alone allow 25x.
* the wheel step's tire evaluations (a later round): the spin solve's chord Newton needs Fx and My
  only, so the model's prepared kernel is split in two halves (Fx with My; Fy alone), the side force
  evaluated once at the solve's result and for its slope; pac2002's load-only longitudinal terms
  (its exp among them) moved into the per-wheel preparation and its helpers inlined (numba
  ``inline="always"``): the same operations on the same numbers, so every result stays bit for bit.
  Braking mid-stop a wheel takes 6.9 longitudinal evaluations and one full one per step (counted);
  ``bench_tire.py``'s whole wheel step 9.55 -> 6.72 us (three alternated rounds). And with rigid
  cargo the zero net fluid load is set once and then neither recomputed nor compared (1.1 -> 0.4 us).
  Tried and dropped: the state read and the wheel step in one compiled call for an open-loop driver
  (16 arguments instead of 9 + 11, one dispatch less): no gain in three alternated rounds.
  Three alternated rounds of ``--repeat 5``, the code before this round and after (load 0.3-0.7; this
  VM was an AMD EPYC with AVX-512 that day, and ran the same code 1.3-1.4x faster than in the
  rounds above): 3-axle 1 ms 19.8x -> 21.3x (1.08x; Python 20.3 -> 16.7 us, Exudyn 30.3 us per
  step), 3 ms 52.9x -> 56.4x (1.07x; 22.7 -> 18.7 us), 5-axle 12.3x -> 13.2x (1.07x; 23.6 -> 19.3
  us). Earlier the same day, in a slower stretch of the same VM, this benchmark gave 13.7-16.2x at
  1 ms and 38.8-44.5x at 3 ms for the new code (Exudyn 39-45 us per step): the 1 ms aim of 18x is
  met in a quiet stretch only. With the loads held fixed Exudyn takes 26 us per step (1.0 Newton
  iterations) against 42 us in the run (2.12): the per-step load changes cost iterations, and a
  no-op pre-step function costs nothing measurable.

    python benchmarks/bench_vehicle.py [--repeat 5] [--backend rigid] [--dt 0.001] [--phases]
"""

from __future__ import annotations

import argparse
import math
import statistics
import time
import timeit

import numpy as np

from tanksim.sim.manoeuvre import Manoeuvre, Profile
from tanksim.sim.simulation import Simulation, SimulationConfig

STUDY_DT_S = 3e-3
"""The paper study's step [s]."""


def lane_change(amplitude_deg: float = 0.75, start_s: float = 1.0, period_s: float = 4.0) -> Manoeuvre:
    """One period of a sine steer (a lane change, open loop), no brake, the speed held throughout."""
    t = np.linspace(0.0, period_s, 41)
    steer = Profile(tuple(start_s + t), tuple(math.radians(amplitude_deg) * np.sin(2 * math.pi * t / period_s)))
    return Manoeuvre(brake_Nm=Profile((0.0,), (0.0,)), steer_rad=steer, hold_speed_until_s=1e3)


def config(backend: str, dt: float, t_end: float, options: dict | None = None,
           vehicle: str = "semitrailer") -> SimulationConfig:
    """The benchmark case of ``vehicle`` (see the module docstring)."""
    if vehicle == "tanker-5axle":
        return SimulationConfig(vehicle=vehicle, backend=backend, backend_options=options or {}, liquid="petrol",
                                fill_ratio=0.84, dt_s=dt, t_end_s=t_end, manoeuvre=lane_change())
    return SimulationConfig(backend=backend, backend_options=options or {}, fill_ratio=0.5, dt_s=dt,
                            t_end_s=t_end, manoeuvre=Manoeuvre.straight_braking(5000.0, 0.5))


def one_run(backend: str, dt: float, t_end: float, options: dict | None = None, vehicle: str = "semitrailer"):
    sim = Simulation(config(backend, dt, t_end, options, vehicle))
    t0 = time.perf_counter()
    result = sim.run()
    wall = time.perf_counter() - t0
    # the coupling accounts the wall time of its whole per-step function (tires, loads,
    # backend, recording, observers); the rest of the run is Exudyn's solver
    return wall, result.metrics["python_time_s"], result


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--backend", default="rigid")
    ap.add_argument("--dt", type=float, default=1e-3)
    ap.add_argument("--t-end", type=float, default=10.0)
    ap.add_argument("--phases", action="store_true", help="also time each phase of one coupled step")
    args = ap.parse_args(argv)
    one_run(args.backend, args.dt, 0.1)  # compile the numba kernels outside the timing
    cases = [("semitrailer", args.dt, "3 axles, braking")]
    if not math.isclose(args.dt, STUDY_DT_S):
        cases.append(("semitrailer", STUDY_DT_S, "3 axles, braking, the study's step"))
    cases.append(("tanker-5axle", args.dt, "5 axles, lane change"))
    for vehicle, dt, what in cases:
        report(args, vehicle, dt, what)
    if args.phases:
        phases(args.backend, args.dt)


def report(args, vehicle: str, dt: float, what: str):
    walls, pys = [], []
    steps = 0
    for _ in range(args.repeat):
        wall, py, result = one_run(args.backend, dt, args.t_end, vehicle=vehicle)
        walls.append(wall)
        pys.append(py)
        steps = result.metrics["steps"]
    w, py = statistics.median(walls), statistics.median(pys)
    share = statistics.median(p / x for p, x in zip(pys, walls))
    print(f"{vehicle} ({what}): backend {args.backend}, dt {dt * 1e3:g} ms, {args.t_end:g} s simulated, "
          f"{args.repeat} runs")
    print(f"wall time        median {w:.3f} s   (min {min(walls):.3f}, max {max(walls):.3f})")
    print(f"real-time factor median {args.t_end / w:.1f} x   (best {args.t_end / min(walls):.1f} x)")
    print(f"Python per-step coupling: median {py / steps * 1e6:.1f} us per step, {100 * share:.0f} % of wall time")
    print(f"Exudyn solver (rest):     median {(w - py) / steps * 1e6:.1f} us per step, {100 * (1 - share):.0f} %")


def phases(backend: str, dt: float, number: int = 2000, repeat: int = 7):
    """Each phase of the coupled step of the 3-axle braking case, timed alone mid-stop."""
    sim = Simulation(config(backend, dt, 2.0))
    sim.run()
    wh, motion = sim.wheels, sim.tank_motion(2.0)
    frozen = (np.zeros(3), np.zeros(3))
    items = [("state read, prediction, tank motion", lambda: sim._read_step(dt)),
             ("driver inputs", lambda: sim._tables.table_inputs(2.0) if sim._tables is not None
              else sim.driver.inputs(2.0, sim.view)),
             ("wheel/tire kernel", lambda: wh.advance_predicted(sim._axle_rot, 0.0, dt)),
             ("axle loads into Exudyn", sim.wheel_loads.apply),
             ("fluid backend and its loads", lambda: sim.fluid.advance_frozen(motion, dt, *frozen)),
             ("one sample row", lambda: (sim.recorder.record(), setattr(sim.recorder, "_n", 0))),
             ("the whole coupled step, no sample", lambda: sim._step(2.0, dt))]
    print(f"phases of one coupled step (3 axles, dt {dt * 1e3:g} ms, best of {repeat} x {number}):")
    for name, fn in items:
        t = min(timeit.repeat(fn, number=number, repeat=repeat)) / number
        print(f"  {name:36s} {t * 1e6:6.2f} us")


if __name__ == "__main__":
    main()
