"""The coupled run: Exudyn vehicle + fluid backend, staggered once per step.

Each step (Exudyn's pre-step function, state = start of the step):
  1. read the bodies' and axles' state, predict the axles' end-of-step state, compute the tank
     frame's motion and the frozen liquid's loads for it (one compiled call:
     tanksim.vehicle.state.step_state_kernel); take the driver's inputs at mid-step; tire,
     brake and rolling-resistance loads are computed and set for the step (wheel spins advanced
     implicitly, tanksim.vehicle.wheels; applied by coupling.WheelLoads);
  2. advance the fluid backend by dt; the carrying body gets the backend's loads minus the
     frozen liquid's, whose mass its Exudyn body already holds (coupling.FluidCoupling);
  3. record, notify observers, update the metrics; check for blow-up, the stop conditions and
     a termination request (SIGTERM, tanksim.sim.signals).

A manoeuvre that excites a motion the backend does not resolve (steering with a model of the
longitudinal plane, braking with one of the cross-section) warns once (FrozenMotionWarning) and
is recorded as the result's ``frozen_motions``, saved in config.json (tanksim.sim.frozen_motions).

The step runs at the solver rate, so it is kept lean: compiled calls on preallocated arrays,
few Exudyn calls, no per-step containers beyond the step's record and motion
(benchmarks/bench_vehicle.py shows where the time goes).

A numerical blow-up, a backend or solver error, Ctrl-C or SIGTERM end the run with
SimulationError (RunTerminated for SIGTERM) holding the result up to the last good step. Any
other exception raised in a step is a bug: it is re-raised unchanged, with its traceback,
once the solver has returned (raised into Exudyn's C++ caller it would become a ModelError).
"""

from __future__ import annotations

import math
import time

import exudyn as exu
import numpy as np

from ..errors import FluidBackendError, NonFiniteError, RunTerminated, SimulationError
from ..fluid.contract import TankMotion
from ..kinematics import tank_frame_motion
from ..plugins import create_backend, get_plugin_manager
from ..tank import tank_from_params
from ..validation import require_nonnegative
from ..vehicle.layout import build_layout
from ..vehicle.model import VehicleModel
from ..vehicle.state import (M_ACC, M_ALPHA, M_AXLE_VEL, M_FORCE, M_GRAVITY, M_MOMENT, M_OMEGA, M_POS, M_ROT,
                             M_TRACTOR, M_VEL, StateReader)
from ..vehicle.tires import create_tire
from ..vehicle.wheels import WheelSet
from .config import SimulationConfig
from .coupling import FluidCoupling, WheelLoads
from .frozen_motions import FrozenMotionWatch
from .driver import MAX_STEER_RAD, OpenLoopDriver, check_steer
from .metrics import run_metrics
from .results import RunResult, SeriesRecorder
from .signals import defer_termination
from .stop import END_ERROR, END_INTERRUPTED, END_TERMINATED, END_TIME_LIMIT
from .view import RunView, StepRecord, read_only

__all__ = ["RUN_ERRORS", "Simulation", "SimulationConfig", "SimulationError"]

exu.solver.solverCheckMemoryAllocationsThreshold = 10**9  # Python user functions allocate by design

RUN_ERRORS = (ArithmeticError, NonFiniteError, FluidBackendError, np.linalg.LinAlgError, exu.SolverError,
              KeyboardInterrupt)
"""Exceptions that end a run with SimulationError and its partial result: numerical blow-ups
(FloatingPointError, ZeroDivisionError, ... and NonFiniteError from the value types), backend
and solver errors, Ctrl-C. Anything else raised in a step propagates unchanged."""


class Simulation:
    """One coupled run. Build it (all input checked here), then ``run()``.

    >>> sim = Simulation(SimulationConfig(backend="rigid", fill_ratio=0.5))
    >>> result = sim.run()
    >>> result.metrics["stop_distance_m"]
    """

    def __init__(self, config: SimulationConfig, plugin_manager=None):
        config.validate()
        self.config = config
        self.pm = plugin_manager or get_plugin_manager()
        p = config.params
        self.tank = tank_from_params(p.tank, self.pm)
        self.backend = create_backend(config.backend, self.tank, config.liquid_properties(), config.fill_ratio,
                                      pm=self.pm, **config.backend_options)
        self.frozen = self.backend.frozen_cargo
        cargo = self.frozen + config.extra_cargo if config.extra_cargo is not None else self.frozen
        self.layout = build_layout(p, config.vehicle, cargo, self.tank.floor_z_m)
        self.model = VehicleModel(self.layout, config.speed_mps)
        self.tire = create_tire(p.tire, self.pm)
        self.wheels = WheelSet(self.model, self.tire, p.tire.low_speed_mps)
        self.wheel_loads = WheelLoads(self.model, self.wheels)
        self.fluid = FluidCoupling(self.backend, self.frozen, self.model)
        self.frozen_motions = FrozenMotionWatch(self.backend.resolved_motions, config.backend,
                                                config.standstill_speed_mps)
        m = self.model
        names = list(m.bodies)
        self.state = StateReader(m.mbs, [m.bodies[b].node for b in names] + [h.node for h in m.axles])
        self._carrier_row = names.index(self.layout.carrier)
        self._axle_rows = slice(len(names), len(names) + len(m.axles))
        # the step kernel's frame: tank offset [m, body axes], gravity [m/s^2, world] (set_gravity writes it)
        frame = np.array([self.layout.tank_offset_m, (0.0, 0.0, -self.layout.gravity_mps2)], float)
        self._axles = np.array([self._axle_rows.start, self._axle_rows.stop], np.int64)
        self._frame = self.state.bind_step(self.wheels.pred, self._axles, self._carrier_row, config.dt_s, frame,
                                           self.fluid.cargo)   # the packed copy the step kernel reads
        self._gravity_world = self._frame[1]
        self._dt = config.dt_s
        self._axle_rot = self.state.rot[self._axle_rows]   # a view: the reader writes in place
        self._brake = self.wheels.brake                    # the wheels' own buffer, filled per step
        self._drive = None                                 # the last scalar drive torque copied in
        self._brake_ro, self._out_ro = read_only(self._brake), read_only(self.wheels.out)
        self._omega_ro = read_only(self.wheels.omega)
        self.observers = []
        self.last_step: StepRecord | None = None
        self.steps_taken = 0
        self.python_time_s = 0.0
        self.end_reason: str | None = None
        self.view = RunView(self)
        """The read-only view of this run handed to observers, drivers, stop conditions and metrics."""
        self.driver = config.run_driver()
        self._check_inputs = not getattr(self.driver, "inputs_in_range", False)
        self.stop_conditions = config.run_stop_conditions()
        self.metrics = config.run_metrics()
        if hasattr(self.driver, "start"):   # binds it to the vehicle (e.g. checks a braked-wheel mask)
            self.driver.start(self.view)
        # a driver that moves the road (a tilt table) gives gravity in the world frame per step
        self._gravity_of = getattr(self.driver, "gravity_mps2", None)
        # the open-loop driver as it is (no subclass or instance changing its inputs, no gravity): its
        # tables are read directly and the per-wheel brake is rebuilt only when the table's value changes
        d = self.driver
        plain = type(d) is OpenLoopDriver and "inputs" not in vars(d) and self._gravity_of is None
        self._tables = d if plain else None
        self._brake_value = None   # the table value last spread over the wheels (None: none yet)

    def set_gravity(self, gravity_world_mps2) -> bool:
        """Gravity in the world frame [m/s^2] from now on: every body's gravity load and the gravity
        handed to the fluid backend (a tilt table rotates it; the road stays z = 0). True if it
        changed."""
        g = np.asarray(gravity_world_mps2, float)
        if np.array_equal(g, self._gravity_world):
            return False
        self._gravity_world[:] = g
        for load in self.model.gravity_loads:
            self.model.mbs.SetLoadParameter(load, "loadVector", self._gravity_world.copy())
        return True

    # -- state helpers -----------------------------------------------------
    @property
    def total_mass_kg(self) -> float:
        return self.layout.total_mass_kg

    @property
    def fluid_loads(self):
        """The backend's latest loads (tank frame, weight included)."""
        return self.fluid.loads

    def tank_motion(self, time_s: float) -> TankMotion:
        """The tank frame's motion from the last state read (start of the coming step)."""
        st, k = self.state, self._carrier_row
        p, v, w, a, al, g = tank_frame_motion(st.pos[k], st.rot[k], st.vel[k], st.omega[k], st.acc[k],
                                              st.alpha[k], self.layout.tank_offset_m, self._gravity_world)
        return TankMotion.trusted(time_s, p, st.rot[k].copy(), v, w, a, al, g)

    # -- the run -----------------------------------------------------------
    def run(self, progress=None, observers=()) -> RunResult:
        """Run to the end (a stop condition or the time limit). ``progress``: a tqdm-like object
        with ``update(seconds)``; ``observers``: plugin objects implementing the run hooks (e.g. a
        recorder), called with :attr:`view`. Raises SimulationError (with the partial result) if
        the run cannot finish, RunTerminated on SIGTERM (see :mod:`tanksim.sim.signals`)."""
        with defer_termination() as term:
            for obs in observers:
                self.pm.register(obs)
            self.observers = list(observers)
            try:
                return self._run(progress, term)
            finally:
                for obs in self.observers:
                    self.pm.unregister(obs)

    def _run(self, progress, term) -> RunResult:
        cfg, mbs, view, dt = self.config, self.model.mbs, self.view, self.config.dt_s
        hook = self.pm.hook
        step_observers = [impl.plugin for impl in hook.tanksim_step_finished.get_hookimpls()]
        notify = bool(step_observers)
        next_notify = [-math.inf]

        def next_observer_time():
            return min((getattr(p, "next_step_time_s", -math.inf) for p in step_observers), default=-math.inf)
        t_limit = cfg.t_end_s if cfg.t_end_s is not None else cfg.max_time_s
        n_steps = int(round(t_limit / dt))
        every = max(1, round(cfg.record_interval_s / dt))
        self.recorder = recorder = SeriesRecorder(view, every, min(n_steps // every + 1, 100_000))
        loop = {"error": None, "step": 0, "t": 0.0, "t_fail": None, "reason": None}
        self.steps_taken = 0
        self.state.read()
        self._prime_tire_damping(dt)
        self.fluid.initialize(self.tank_motion(0.0))
        self.last_step = None
        metrics, stops = self.metrics, self.stop_conditions
        for obj in (*stops, *metrics):
            if hasattr(obj, "start"):
                obj.start(view, self.driver)
        metric_steps = [m.step for m in metrics if hasattr(m, "step")]
        wall0 = time.perf_counter()
        hook.tanksim_run_started(run=view)

        clock = time.perf_counter
        self.python_time_s = 0.0
        step, every = self._step, recorder.every

        def pre_step(mbs_, t_end_of_step):
            # one flat function: it runs at the solver rate, and every Python call costs
            t_wall = clock()
            t = t_end_of_step - dt
            try:
                ls = step(t, dt)
                k = loop["step"]
                speed = ls.speed_mps
                if not -1e3 <= speed <= 1e3:   # also NaN
                    raise FloatingPointError(f"vehicle speed {speed!r} m/s is not physical")
                if k % every == 0:
                    recorder.record()
                if notify and t >= next_notify[0]:
                    hook.tanksim_step_finished(run=view, time_s=t)
                    next_notify[0] = next_observer_time()
                if progress is not None and k % 100 == 0 and k:
                    progress.update(100 * dt)
                for metric in metric_steps:
                    metric(view)
                loop["step"] = self.steps_taken = k + 1
                loop["t"] = t
                go_on = True
                for stop in stops:
                    reason = stop.check(view)
                    if reason is not None:
                        loop["reason"] = reason
                        go_on = False
                        break
                if go_on and term.requested:
                    loop["reason"] = END_TERMINATED
                    go_on = False
            except BaseException as exc:  # noqa: BLE001 - kept and handled once the solver has returned
                loop["error"], loop["t_fail"] = exc, t
                go_on = False
            self.python_time_s += clock() - t_wall
            return go_on

        mbs.SetPreStepUserFunction(pre_step)
        s = _solver_settings(dt, n_steps)
        solver_error = None
        try:
            mbs.SolveDynamic(s, solverType=exu.DynamicSolverType.GeneralizedAlpha)
        except exu.SolverError as exc:  # pragma: no cover - depends on the failure
            solver_error = exc
        except KeyboardInterrupt as exc:
            solver_error = exc
        wall = time.perf_counter() - wall0
        if progress is not None and loop["t"] + dt > getattr(progress, "n", 0.0):
            progress.update(loop["t"] + dt - getattr(progress, "n", 0.0))   # the last partial block
        return self._finish(loop, loop["error"] or solver_error, term, wall)

    def _finish(self, loop: dict, error: BaseException | None, term, wall_s: float) -> RunResult:
        """The result; observers hear the end; the error, if any, is raised."""
        t_good = loop["t"]
        if error is not None:
            self.end_reason = END_INTERRUPTED if isinstance(error, KeyboardInterrupt) else END_ERROR
        elif term.requested:
            self.end_reason = END_TERMINATED
            error = RunTerminated(f"terminated by {term.signal_name} at the end of the step at t = {t_good:.4f} s",
                                  None, t_good)
        else:
            self.end_reason = loop["reason"] or END_TIME_LIMIT
        if error is not None and not isinstance(error, (RUN_ERRORS, RunTerminated)):
            try:   # a bug: observers still hear the end, then it propagates as it was raised
                result = self._result(wall_s, error)
            except Exception:  # noqa: BLE001 - the original error matters more
                result = None
            self.pm.hook.tanksim_run_finished(run=self.view, result=result, error=error)
            raise error
        result = self._result(wall_s, error)
        self.pm.hook.tanksim_run_finished(run=self.view, result=result, error=error)
        if isinstance(error, RunTerminated):
            error.result = result
            raise error
        if error is not None:
            t_fail = loop["t_fail"] if loop["t_fail"] is not None else t_good
            if isinstance(error, KeyboardInterrupt):
                raise SimulationError(f"interrupted at t = {t_fail:.4f} s", result, t_fail) from error
            ls = self.last_step
            speed, x = (ls.speed_mps, ls.x_m) if ls is not None else (math.nan, math.nan)
            raise SimulationError(
                f"run stopped at t = {t_fail:.4f} s: {type(error).__name__}: {error} "
                f"(last good state: t = {t_good:.4f} s, speed {speed:.4g} m/s, x {x:.4g} m); "
                "results up to then are kept", result, t_fail) from error
        return result

    def _result(self, wall_s: float, error) -> RunResult:
        series = self.recorder.series()
        metrics = run_metrics(self.view, series, self.metrics, wall_s, self.python_time_s, self.end_reason)
        return RunResult(series, metrics, self.config.as_dict(),
                         error=None if error is None else f"{type(error).__name__}: {error}",
                         frozen_motions=list(self.frozen_motions.frozen))

    def _prime_tire_damping(self, dt: float) -> None:
        """Set the tire connectors' horizontal damping, and the matching tire loads, for the
        initial state before the solver builds its first Jacobian and initial accelerations
        (a jump from 0 to the standstill damping in the first step would stall its modified
        Newton iteration). The wheel state is left untouched; no brake, no steering, the
        driver's initial speed hold."""
        wh, st, ax = self.wheels, self.state, self._axle_rows
        hold = bool(self.driver.inputs(0.0, self.view).hold_speed)
        omega, spin = wh.omega.copy(), wh.spin.copy()
        wh.advance(st.pos[ax], st.rot[ax], st.vel[ax], st.omega[ax], np.zeros(wh.n), 0.0, dt, hold_speed=hold)
        wh.omega[:], wh.spin[:] = omega, spin
        self._drive = None   # advance() zeroed the drive torques
        self._brake_value = None   # and the brake torques
        self.wheel_loads.apply(all_damping=True)

    def _read_step(self, dt: float) -> None:
        """The state at the start of the step, the axles' predicted end-of-step state (the tire loads
        use it: the spin step is implicit, so pairing it with the start-of-step vehicle speed would
        bias the slip by a*dt/v), the tank frame's motion and the frozen cargo's loads, in one call
        (tanksim.vehicle.state.step_state_kernel)."""
        st = self.state
        if dt != self._dt:
            st.step_dt = self._dt = dt
        st.read_bound()

    def _step(self, t: float, dt: float) -> StepRecord:
        st, wh = self.state, self.wheels
        if dt != self._dt:
            st.step_dt = self._dt = dt
        st.read_bound()
        # driver inputs at mid-step: a brake step at t0 acts from exactly t0 on, whatever dt
        t_mid = t + 0.5 * dt
        brake = self._brake
        tables = self._tables
        if tables is not None:   # what OpenLoopDriver.inputs gives (checked tables, no drive torque)
            value, steer, hold = tables.table_inputs(t_mid)
            if value != self._brake_value:   # (NaN never equals: written)
                np.multiply(tables.brake_mask, value, out=brake)
                self._brake_value = value
            drive = 0.0
        else:
            inputs = self.driver.inputs(t_mid, self.view)
            steer = inputs.steer_rad
            brake[:] = inputs.brake_Nm
            self._brake_value = None
            if self._check_inputs:
                if not -MAX_STEER_RAD <= steer <= MAX_STEER_RAD:
                    check_steer(f"driver steer_rad at t = {t_mid:.6g} s", steer)
                if not brake.min() >= 0.0:
                    require_nonnegative(f"driver brake_Nm at t = {t_mid:.6g} s", brake.min())
            hold = bool(inputs.hold_speed)
            if self._gravity_of is not None and self.set_gravity(self._gravity_of(t_mid)):
                self._read_step(dt)   # the tank frame's gravity and the frozen loads with the new gravity
            drive = getattr(inputs, "drive_Nm", 0.0)
        if drive is not self._drive:   # a new value or array: copied in (a driver may reuse its array)
            wh.drive[:] = drive
            self._drive = drive if type(drive) is float else None
        wh.advance_predicted(self._axle_rot, steer, dt, hold)
        self.wheel_loads.apply()
        watch = self.frozen_motions
        if watch.open:   # until every excitable frozen motion is found (then no per-step cost)
            ls = self.last_step
            watch.observe(t_mid, steer, float(brake.max()) if brake.size else 0.0,
                          self.config.speed_mps if ls is None else ls.speed_mps, self._gravity_world)
        m = st.step_out.copy()   # the motion's arrays: views of one fresh buffer per step
        motion = TankMotion.trusted(t, m[M_POS], m[M_ROT:M_ROT + 3], m[M_VEL], m[M_OMEGA], m[M_ACC], m[M_ALPHA],
                                    m[M_GRAVITY])
        loads = self.fluid.advance_frozen(motion, dt, m[M_FORCE], m[M_MOMENT])
        # the speeds along the tractor's heading (its body x axis; Python's hypot, as heading_unit)
        mvx, mvy, _, r00, r10, x, vx, vy, _, ax, ay, _ = m[M_AXLE_VEL:M_TRACTOR + 3].ravel().tolist()
        hn = math.hypot(r00, r10)
        hx, hy = r00 / hn, r10 / hn
        self.last_step = ls = StepRecord(t, motion, loads, self._out_ro, self._omega_ro, self._brake_ro, steer, hold,
                                         mvx * hx + mvy * hy, vx * hx + vy * hy, x, ax * hx + ay * hy)
        return ls


def _solver_settings(dt: float, n_steps: int) -> exu.SimulationSettings:
    s = exu.SimulationSettings()
    ti = s.timeIntegration
    ti.numberOfSteps = n_steps
    ti.endTime = n_steps * dt
    ti.adaptiveStep = False
    ti.verboseMode = 0
    ti.generalizedAlpha.spectralRadius = 0.8
    ti.newton.relativeTolerance = 1e-4
    ti.newton.absoluteTolerance = 1e-6  # [N per coordinate]: at exact rest the residual is round-off
    s.solution.file.write = False
    s.linearSolver.solverType = exu.LinearSolverType.EigenDense
    s.show.computationTime = False
    s.show.statistics = False
    return s
