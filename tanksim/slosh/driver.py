"""Prescribed-motion slosh runs: drive one fluid backend with a known tank motion.

The loop is the coupling's without a vehicle: ``initialize(motion(0))``, then for
k = 1..n ``loads_k = backend.advance(motion(t_k), t_k - t_{k-1})`` with
t_k = min(k dt, t_end). Results are the liquid's load on the tank in the tank
frame, weight included, moment about the tank centre.

Start (``start``): ``"equilibrium"`` (default) settles the liquid in equilibrium with
the motion at t = 0, as if the tank had been moving that way for a long time (a
tank already braking at -3 m/s^2 then loads F_x = m 3 m/s^2 flat from t = 0);
``"rest"`` starts it level and at rest in the tank (initialised with the motion at
t = 0 stripped of its linear and angular acceleration and angular velocity, same
orientation and gravity), so whatever the motion does at t = 0 acts as a step and
the liquid overshoots (for a step a along x, linear theory gives
F_x = -a (m - sum_n m_n cos(omega_n t)): up to about 1 + m_1 / m times the steady load
at t = pi / omega_1). The loads stored at t = 0 are those of the initial state. Under an
angular acceleration at t = 0 no equilibrium exists for a real liquid (the Euler force is not
a gradient); each backend then settles as its ``initialize`` says.

A backend error (:class:`~tanksim.fluid.FluidBackendError`) or a numerical
blow-up (arithmetic error, non-finite loads) stops the run; the result keeps
every completed step and says when and why it stopped. The observer hooks
``tanksim_run_started / tanksim_step_finished / tanksim_run_finished`` are
called on the given plugin manager, so a recorder registered there sees the run.
SIGTERM during the loop is deferred to the end of the step (:mod:`tanksim.sim.signals`): the
observers hear the end with the result up to then, and :class:`~tanksim.errors.Terminated` is
raised.
"""

from __future__ import annotations

import csv
import math
import sys
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from ..errors import Terminated
from ..fluid.contract import FluidBackend, FluidBackendError, FluidLoads, NonFiniteError, TankMotion
from ..sim.signals import defer_termination
from ..validation import require_choice

SERIES_COLUMNS = ("t", "Fx", "Fy", "Fz", "Mx", "My", "Mz")
START_CHOICES = ("equilibrium", "rest")
"""How a slosh run starts the liquid (module docstring): settled with the motion at t = 0, or at rest."""


def initial_motion(motion0: TankMotion, start: str) -> TankMotion:
    """The motion the backend is initialised with for ``start`` (one of :data:`START_CHOICES`):
    ``motion0`` itself, or for ``"rest"`` the tank at rest in the same orientation and gravity."""
    require_choice("start", start, START_CHOICES)
    if start == "equilibrium":
        return motion0
    return TankMotion(time_s=motion0.time_s, position_m=motion0.position_m, rotation=motion0.rotation,
                      velocity_mps=motion0.velocity_mps, gravity_mps2=motion0.gravity_mps2)


@dataclass
class SloshResult:
    """Time series of a slosh run.

    t [s] (n,); force [N] (n, 3) and moment [N m] (n, 3): the liquid's load on the tank,
    tank frame, weight included, moment about the tank centre; diagnostics: the
    backend's scalar diagnostics per step, by name (SI units in the names; NaN before the step a
    backend first reports one on, e.g. the pendulum's ``range_exceeded_s``);
    error / error_time_s: why and when the run stopped early (None if it completed).
    """

    t: np.ndarray
    force: np.ndarray
    moment: np.ndarray
    diagnostics: dict[str, np.ndarray] = field(default_factory=dict)
    backend_name: str = ""
    error: str | None = None
    error_time_s: float | None = None

    @property
    def completed(self) -> bool:
        return self.error is None

    def write_series_csv(self, path) -> None:
        """Write ``t,Fx,Fy,Fz,Mx,My,Mz`` [s, N, N m] followed by the diagnostics columns."""
        names = list(self.diagnostics)
        with open(path, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(list(SERIES_COLUMNS) + names)
            for k in range(len(self.t)):
                row = [self.t[k], *self.force[k], *self.moment[k]] + [self.diagnostics[n][k] for n in names]
                w.writerow([repr(float(v)) for v in row])


@dataclass
class SloshRun:
    """The live run handed to observer hooks: backend, motion, configuration, latest state."""

    backend: FluidBackend
    motion: Callable[[float], TankMotion]
    config: dict
    time_s: float = 0.0
    tank_motion: TankMotion | None = None
    loads: FluidLoads | None = None


def _is_blow_up(exc: BaseException) -> bool:
    # FluidLoads / TankMotion reject non-finite vectors with NonFiniteError
    return isinstance(exc, (FluidBackendError, NonFiniteError, ArithmeticError, np.linalg.LinAlgError))


def run_slosh(backend: FluidBackend, motion: Callable[[float], TankMotion], t_end_s: float,
              dt_s: float, progress: bool | None = None, pm: Any = None,
              config: dict | None = None, observers=(), start: str = "equilibrium") -> SloshResult:
    """Run ``backend`` under ``motion`` (a callable t -> TankMotion) from 0 to ``t_end_s`` [s].

    dt_s      : coupling step [s]; the last step is shortened to end at t_end_s.
    progress  : tqdm bar on stderr; None = only when stderr is a terminal.
    pm        : plugin manager whose observer hooks are called (default: the process-wide one).
    observers : plugin objects implementing the run hooks (e.g. a recorder), registered with
                ``pm`` for this run only.
    start     : "equilibrium" (default) or "rest": the liquid's state at t = 0 (module docstring).
    """
    require_choice("start", start, START_CHOICES)
    t_end = float(t_end_s)
    dt = float(dt_s)
    if not (math.isfinite(t_end) and t_end > 0):
        raise ValueError(f"t_end_s = {t_end_s!r} is not allowed: must be finite and > 0")
    if not (math.isfinite(dt) and dt > 0):
        raise ValueError(f"dt_s = {dt_s!r} is not allowed: must be finite and > 0")
    if pm is None:
        from ..plugins import get_plugin_manager

        pm = get_plugin_manager()
    observers = list(observers)
    for obs in observers:
        pm.register(obs)
    try:
        with defer_termination() as term:
            return _run(backend, motion, t_end, dt, progress, pm, config, start, term)
    finally:
        for obs in observers:
            pm.unregister(obs)


def _run(backend, motion, t_end, dt, progress, pm, config, start, term) -> SloshResult:
    n_steps = max(1, int(math.ceil(t_end / dt - 1e-9)))
    times = np.minimum(np.arange(n_steps + 1) * dt, t_end)
    run = SloshRun(backend, motion, dict(config or {}))
    force = np.full((n_steps + 1, 3), np.nan)
    moment = np.full((n_steps + 1, 3), np.nan)
    diag: dict[str, np.ndarray] = {}

    def store(k, loads):
        force[k] = loads.force_N
        moment[k] = loads.moment_Nm
        for name, value in backend.diagnostics().items():
            if name not in diag:
                diag[name] = np.full(n_steps + 1, np.nan)
            diag[name][k] = float(value)

    if progress is None:
        progress = sys.stderr.isatty()
    error: BaseException | None = None
    done = -1
    m0 = initial_motion(motion(0.0), start)
    loads = backend.initialize(m0)
    run.tank_motion, run.loads = m0, loads
    store(0, loads)
    done = 0
    pm.hook.tanksim_run_started(run=run)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=n_steps, unit="step", file=sys.stderr, desc=f"slosh {backend.name}")
    try:
        for k in range(1, n_steps + 1):
            mk = motion(float(times[k]))
            try:
                loads = backend.advance(mk, float(times[k] - times[k - 1]))
                if not (np.all(np.isfinite(loads.force_N)) and np.all(np.isfinite(loads.moment_Nm))):
                    raise FluidBackendError("non-finite loads", float(times[k]))
            except Exception as exc:
                if not _is_blow_up(exc):
                    raise
                error = exc
                break
            run.time_s, run.tank_motion, run.loads = float(times[k]), mk, loads
            store(k, loads)
            done = k
            pm.hook.tanksim_step_finished(run=run, time_s=float(times[k]))
            if bar is not None:
                bar.update(1)
            if term.requested:   # checked between steps: a signal never lands inside a library call
                raise Terminated(f"terminated by {term.signal_name}")
    except BaseException as exc:  # interrupt or bug: observers still hear the end
        error = exc
        result = _result(backend, times, force, moment, diag, done, exc)
        pm.hook.tanksim_run_finished(run=run, result=result, error=exc)
        raise
    finally:
        if bar is not None:
            bar.close()
    result = _result(backend, times, force, moment, diag, done, error)
    pm.hook.tanksim_run_finished(run=run, result=result, error=error)
    return result


def _result(backend, times, force, moment, diag, done, error) -> SloshResult:
    n = done + 1
    err_time = None
    message = None
    if error is not None:
        err_time = getattr(error, "time_s", None)
        if err_time is None:
            err_time = float(times[min(n, len(times) - 1)])
        message = f"{type(error).__name__}: {error}"
    return SloshResult(times[:n].copy(), force[:n].copy(), moment[:n].copy(),
                       {k: v[:n].copy() for k, v in diag.items()}, backend.name, message, err_time)
