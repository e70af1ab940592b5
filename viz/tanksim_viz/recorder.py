"""The rerun recorder: an observer of tanksim runs that writes an ``.rrd`` file.

It implements the run hooks (``tanksim_run_started``, ``tanksim_step_finished``,
``tanksim_run_finished``); the core registers it with the plugin manager for one
run. It handles both kinds of run: a coupled vehicle run (the hooks get its
read-only :class:`tanksim.sim.view.RunView`) and a prescribed-motion slosh run
(:class:`tanksim.slosh.driver.SloshRun`: tank and liquid only).

Everything is logged on the ``sim_time`` timeline [s] at ``log_rate_hz`` frames
per simulated second: a frame is taken at the first step at or after each
multiple of 1 / log_rate_hz, whatever the solver step. Only what never changes
is logged static (geometry, series names, the configuration), because a static
component hides every later temporal value of that component. Frames go to the
file in batches (see :mod:`tanksim_viz.columns`); the stream is flushed and
closed when the run ends, normally or not.
"""

from __future__ import annotations

import json
import math
import time
import uuid
from pathlib import Path

import numpy as np
import rerun as rr

from tanksim.kinematics import yaw_pitch_roll
from tanksim.errors import UnwritablePathError
from tanksim.output_paths import check_writable_file
from tanksim.plugins import hookimpl
from tanksim.sim.results import to_jsonable
from tanksim.sim.view import RunView
from tanksim.vehicle.wheels import BRAKE, FX, FY, FZ

from . import geometry as G
from . import paths as P
from .blueprint import slosh_blueprint, vehicle_blueprint
from .columns import ColumnBuffer, FrameStore, send_columns, send_poses, send_scalars, time_index

DEFAULT_LOG_RATE_HZ = 50.0
_EYE3 = np.eye(3)
AXIS_COLORS = [(220, 50, 50), (50, 170, 50), (50, 90, 220)]


class RecordingPathError(UnwritablePathError, OSError):
    """The recording cannot be written at the given path."""


def check_writable(path) -> Path:
    """Make sure a file can be written at ``path`` (creating missing parent folders), without
    leaving a file behind; raise :class:`RecordingPathError` saying why not."""
    return check_writable_file(path, "the recording", RecordingPathError)


def config_markdown(config: dict, title: str) -> str:
    """The run's configuration as a markdown document (JSON block)."""
    return f"# {title}\n\n```json\n{json.dumps(to_jsonable(config), indent=2)}\n```\n"


class RerunRecorder:
    """Records one tanksim run to a rerun ``.rrd`` file.

    path: the output file (checked here: missing folders are created, an unwritable path
    raises :class:`RecordingPathError` before any simulation starts); log_rate_hz: frames
    per simulated second (default 50, independent of the solver step); config: the run's
    configuration for the text document (default: the run's own); force_scale_m_per_N:
    length of the F_L arrow per newton [m/N]; log_diagnostics: log the backend's scalar
    ``diagnostics()`` as time series (default: in slosh runs, not in vehicle runs, where one
    more backend call per frame is a noticeable part of the recording's cost; the liquid's
    centre of mass is logged either way); batch_frames / batch_wall_s: held frames are
    sent to the file once ``batch_wall_s`` seconds of wall time have passed since the last
    send or ``batch_frames`` frames are held, and when the run ends (so a killed process
    loses at most about a second of frames; an interrupted or failed run loses none).

    >>> rec = RerunRecorder("braking.rrd", log_rate_hz=50)
    >>> result = Simulation(SimulationConfig(backend="pendulum")).run(observers=[rec])
    """

    def __init__(self, path, log_rate_hz: float = DEFAULT_LOG_RATE_HZ, config: dict | None = None, *,
                 force_scale_m_per_N: float = 2.0e-5, log_diagnostics: bool | None = None,
                 batch_frames: int = 500, batch_wall_s: float = 1.0, application_id: str = "tanksim"):
        rate = float(log_rate_hz)
        if not (math.isfinite(rate) and rate > 0):
            raise ValueError(f"log_rate_hz = {log_rate_hz!r} is not allowed: must be finite and > 0")
        if not (isinstance(batch_frames, int) and batch_frames >= 1):
            raise ValueError(f"batch_frames = {batch_frames!r} is not allowed: must be an integer >= 1")
        self.path = check_writable(path)
        self.log_rate_hz = rate
        self.config = config
        self.force_scale_m_per_N = float(force_scale_m_per_N)
        self.log_diagnostics = log_diagnostics
        self.batch_frames = batch_frames
        self.batch_wall_s = float(batch_wall_s)
        self.application_id = application_id
        self.frames_logged = 0
        self.rec: rr.RecordingStream | None = None
        self._state = "new"
        self._last_frame = -1
        self._next_frame_s = -math.inf
        self._buffer = ColumnBuffer()
        self._last_send = time.perf_counter()
        self._triangles = None
        self._diag_names: list[str] = []
        self._call_diagnostics = False
        self._held: FrameStore | None = None
        self._pending_com: list = []

    # -- hooks ---------------------------------------------------------------
    @hookimpl
    def tanksim_run_started(self, run) -> None:
        """Open the file, embed the blueprint and log the static scene."""
        if self._state != "new":
            raise RuntimeError("a RerunRecorder records one run; make a new one for the next run")
        self._state = "running"
        self._vehicle = isinstance(run, RunView)
        self._log_diag = self.log_diagnostics if self.log_diagnostics is not None else not self._vehicle
        if self.config is None:
            self.config = run.config.as_dict() if self._vehicle else dict(run.config)
        self.rec = rr.RecordingStream(self.application_id, recording_id=str(uuid.uuid4()))
        try:
            if self._vehicle:
                self._start_vehicle(run)
            else:
                self._start_slosh(run)
                t0 = float(run.time_s)             # the slosh driver's first step ends at dt: log t = 0 now
                self._frame(run, t0)
                self._last_frame = math.floor(t0 * self.log_rate_hz + 1e-6)
                self._next_frame_s = (self._last_frame + 1 - 1e-6) / self.log_rate_hz
        except BaseException:
            self._state = "failed"
            self.rec.disconnect()
            raise

    @property
    def next_step_time_s(self) -> float:
        """Simulated time of the next frame [s]: the coupling need not call before it."""
        return self._next_frame_s

    @hookimpl
    def tanksim_step_finished(self, run, time_s: float) -> None:
        """Log a frame if ``time_s`` [s] reached the next frame time."""
        if time_s < self._next_frame_s or self._state != "running":
            return
        k = math.floor(time_s * self.log_rate_hz + 1e-6)
        if k <= self._last_frame:
            return
        self._frame(run, time_s)
        self._last_frame = k
        self._next_frame_s = (k + 1 - 1e-6) / self.log_rate_hz

    @hookimpl
    def tanksim_run_finished(self, run, result, error) -> None:
        """Send the held frames, note how the run ended, flush and close the file."""
        if self._state != "running":
            return
        self._state = "finished"
        try:
            self._send()
            status = "completed" if error is None else f"stopped early: {type(error).__name__}: {error}"
            self.rec.log(P.STATUS, rr.TextDocument(f"run {status}; {self.frames_logged} frames at "
                                                   f"{self.log_rate_hz:g} Hz"), static=True)
        finally:
            self.rec.flush()
            self.rec.disconnect()

    # -- static scene --------------------------------------------------------
    def _log_static(self, path, archetype) -> None:
        self.rec.log(path, archetype, static=True)

    def _start_common(self, tank, title: str, blueprint) -> None:
        self.rec.save(str(self.path), default_blueprint=blueprint)
        self._log_static(P.CONFIG, rr.TextDocument(config_markdown(self.config, title),
                                                   media_type=rr.MediaType.MARKDOWN))
        self._log_static(P.TANK_SHELL, rr.LineStrips3D(G.tank_wireframe(tank), colors=[G.TANK_COLOR],
                                                       labels=["tank"], show_labels=False))
        walls = G.tank_walls(tank)
        if walls is not None:
            self._log_static(P.TANK_WALLS, rr.Mesh3D(vertex_positions=walls[0], triangle_indices=walls[1],
                                                     albedo_factor=G.TANK_WALL_COLOR))
        self._log_static(P.SURFACE, rr.Mesh3D.from_fields(albedo_factor=G.LIQUID_COLOR,
                                                          face_rendering="DoubleSided"))
        self._log_static(P.LIQUID_COM, rr.Points3D.from_fields(colors=[G.COM_COLOR], radii=[0.08],
                                                               labels=["liquid CoM"], show_labels=False))
        self._log_static(P.FLUID_LOAD_ARROW, rr.Arrows3D.from_fields(
            origins=[[0.0, 0.0, 0.0]], colors=[G.LOAD_COLOR], radii=[0.05],
            labels=[f"F_L ({self.force_scale_m_per_N:g} m/N)"], show_labels=False))
        self._series_names(P.FLUID_FORCE, ["FLx", "FLy", "FLz"], AXIS_COLORS)
        self._series_names(P.FLUID_MOMENT, ["MLx", "MLy", "MLz"], AXIS_COLORS)

    def _series_names(self, path, names, colors=None) -> None:
        self._log_static(path, rr.SeriesLines(names=list(names), colors=colors))

    def _start_vehicle(self, run) -> None:
        L, tank = run.layout, run.tank
        self._tank = tank
        self._body_names = list(run.body_names)
        self._n_bodies = len(self._body_names)
        self._wheel_names = list(run.wheel_names)
        self._wheel_poses = G.WheelPoses(run.wheel_offsets_m, run.wheel_axle, run.wheel_steered)
        self._pose_paths = ([P.body(b) for b in self._body_names] + [P.wheel(w) for w in self._wheel_names]
                            + [P.TANK, P.FOLLOW])
        # camera in the follow frame (origin on the road below the tank centre): from the front left
        tank_x = float((L.bodies[L.carrier].node_position_m + L.tank_offset_m)[0])
        front_x = max(a.x_m for a in L.axles) + 1.0
        target = np.array([0.5 * (front_x - tank_x) - 1.0, 0.0, 1.3])
        self._start_common(tank, "tanksim run: configuration",
                           vehicle_blueprint(target + [5.0, 9.5, 3.0], target, self._log_diag))
        cfg = run.config
        t_limit = cfg.t_end_s if cfg.t_end_s is not None else cfg.max_time_s
        x_end = min(cfg.speed_mps * t_limit, 5000.0) + 40.0
        centre, half, strips = G.road_geometry(-40.0, x_end)
        self._log_static(P.ROAD, rr.Boxes3D(centers=[centre], half_sizes=[half], colors=[G.ROAD_COLOR],
                                            fill_mode="Solid"))
        self._log_static(P.ROAD_MARKS, rr.LineStrips3D(strips, colors=[G.ROAD_MARK_COLOR], radii=[0.04]))
        for name, shapes in G.body_shapes(L, tank).items():
            self._log_static(f"{P.body(name)}/shape", rr.Boxes3D(
                centers=shapes.centers, half_sizes=shapes.half_sizes, colors=shapes.colors, labels=shapes.labels,
                show_labels=False, fill_mode="Solid"))
        for j, name in enumerate(self._wheel_names):
            axle = L.axles[int(run.wheel_axle[j])]
            v, tris, cols = G.tyre_mesh(axle.radius_m)
            self._log_static(f"{P.wheel(name)}/tyre", rr.Mesh3D(vertex_positions=v, triangle_indices=tris,
                                                                vertex_colors=cols, face_rendering="DoubleSided"))
        for path in (P.TIRE_FX, P.TIRE_FY, P.TIRE_FZ, P.BRAKE):
            self._series_names(path, self._wheel_names)
        self._series_names(P.SPEED, ["speed"])
        self._series_names(P.STEER, ["front-wheel steering angle"])
        self._series_names(P.DECEL, ["deceleration"])
        self._series_names(P.ARTICULATION, ["articulation (tractor yaw - trailer yaw)"])
        self._series_names(P.PITCH, [f"{name} pitch (ISO 8855, + nose down)" for name in self._body_names])

    def _start_slosh(self, run) -> None:
        self._tank = run.backend.tank
        self._start_common(run.backend.tank, "tanksim slosh: configuration", slosh_blueprint())

    # -- frames --------------------------------------------------------------
    def _frame(self, run, t: float) -> None:
        """Hold one frame: copies of the state only; everything derived is computed per batch."""
        backend = run.backend
        first = self._held is None
        diag = backend.diagnostics() if (self._call_diagnostics or first) else None
        if first:
            self._start_frames(run, diag)
        if not self._call_diagnostics:
            diag = None
        h = self._held
        a, i = h.arrays, h.n
        if self._vehicle:
            ls = run.last_step
            motion, loads = ls.motion, ls.fluid_loads
            a["pos"][i] = run.node_positions_m       # bodies, then axles (world)
            a["rot"][i] = run.node_rotations
            a["spin"][i] = run.wheel_spin_rad
            a["wheels"][i] = ls.wheels               # tire/brake rows FX.. per wheel
            a["steer"][i] = ls.steer_rad
            a["speed"][i] = ls.speed_mps
            a["accel"][i] = ls.accel_mps2
        else:
            motion, loads = run.tank_motion, run.loads
        a["t"][i] = t
        a["tank_p"][i] = motion.position_m
        a["tank_r"][i] = motion.rotation
        a["force"][i] = loads.force_N
        a["moment"][i] = loads.moment_Nm
        if self._diag_names:
            a["diag"][i] = [diag.get(k, math.nan) for k in self._diag_names]
        h.n = i + 1
        self._surface_frame(backend, t, diag)
        self.frames_logged += 1
        if h.full or time.perf_counter() - self._last_send >= self.batch_wall_s:
            self._send()

    def _start_frames(self, run, diag: dict) -> None:
        """Set up the held frames, and decide whether ``diagnostics()`` is called every frame:
        when they are logged, or when they give the liquid's centre of mass."""
        log = self._log_diag
        self._diag_names = [k for k, v in diag.items() if isinstance(v, (int, float, np.number))
                            and not isinstance(v, bool)] if log else []
        self._call_diagnostics = log or G.diagnostics_com(diag) is not None
        if self._diag_names:
            self._series_names(P.DIAGNOSTICS, self._diag_names)
        shapes = {"t": (), "tank_p": (3,), "tank_r": (3, 3), "force": (3,), "moment": (3,),
                  "diag": (len(self._diag_names),)}
        if self._vehicle:
            n = len(self._wheel_names)
            shapes.update(pos=run.node_positions_m.shape, rot=run.node_rotations.shape, spin=(n,),
                          wheels=run.wheel_outputs.shape,
                          steer=(), speed=(), accel=())
        self._held = FrameStore(self.batch_frames, shapes)
        self._mesh_vertices = self._buffer.entity(P.SURFACE, rr.Mesh3D, ragged=True, part="vertices")
        self._mesh_triangles = self._buffer.entity(P.SURFACE, rr.Mesh3D, ragged=True, part="triangles")

    def _surface_frame(self, backend, t: float, diag) -> None:
        """The free surface (tank frame; triangles logged only when they change) and what the
        liquid's centre of mass is computed from."""
        verts, tris = backend.free_surface()
        verts = np.array(verts, float)
        if self._triangles is None or not np.array_equal(tris, self._triangles):
            self._triangles = np.array(tris, np.uint32)
            self._mesh_triangles.add(t, triangle_indices=self._triangles)
        self._mesh_vertices.add(t, vertex_positions=verts)
        com = G.diagnostics_com(diag) if diag is not None else None   # else from the surface, per batch
        self._pending_com.append((t, com, verts if com is None else None, self._triangles))

    def _send(self) -> None:
        """Send every held frame to the file."""
        if self._held is not None and self._held.n:
            self._send_held()
            self._resolve_com()
            self._buffer.send(self.rec)
        self._last_send = time.perf_counter()

    def _send_held(self) -> None:
        h, rec = self._held.view(), self.rec
        index = time_index(h["t"])
        tank_p, tank_r, force = h["tank_p"], h["tank_r"], h["force"]
        if self._vehicle:
            nb = self._n_bodies
            pos, rot = h["pos"], h["rot"]
            wpos, wrot = self._wheel_poses(pos[:, nb:], rot[:, nb:], h["spin"], h["steer"])
            follow = tank_p * np.array([1.0, 1.0, 0.0])
            send_poses(rec, index, self._pose_paths,
                       np.concatenate((pos[:, :nb], wpos, tank_p[:, None], follow[:, None]), axis=1),
                       np.concatenate((rot[:, :nb], wrot, tank_r[:, None],
                                       np.broadcast_to(_EYE3, (len(tank_r), 1, 3, 3))), axis=1))
            # the same formulas as the result's series (tanksim.sim.results), so the values agree exactly
            angles = np.array([[yaw_pitch_roll(frame[i]) for i in range(nb)] for frame in rot])
            send_scalars(rec, index, P.SPEED, h["speed"])
            send_scalars(rec, index, P.DECEL, -np.asarray(h["accel"]))
            send_scalars(rec, index, P.PITCH, angles[:, :, 1])
            if nb > 1:
                send_scalars(rec, index, P.ARTICULATION,
                             [math.remainder(a, 2 * math.pi) for a in angles[:, 0, 0] - angles[:, 1, 0]])
            send_scalars(rec, index, P.STEER, h["steer"])
            wheels = h["wheels"]
            for path, row, sign in ((P.TIRE_FX, FX, 1.0), (P.TIRE_FY, FY, 1.0), (P.TIRE_FZ, FZ, 1.0),
                                    (P.BRAKE, BRAKE, -1.0)):
                send_scalars(rec, index, path, sign * wheels[:, row])
        else:
            send_poses(rec, index, [P.TANK], tank_p[:, None], tank_r[:, None])
        send_scalars(rec, index, P.FLUID_FORCE, force)
        send_scalars(rec, index, P.FLUID_MOMENT, h["moment"])
        send_columns(rec, P.FLUID_LOAD_ARROW, index, rr.Arrows3D.columns(vectors=force * self.force_scale_m_per_N))
        if self._diag_names:
            send_scalars(rec, index, P.DIAGNOSTICS, h["diag"])
        self._held.clear()

    def _resolve_com(self) -> None:
        """The liquid's centre of mass of the held frames: the backend's own figure where its
        diagnostics give one, else the liquid under the free surface
        (:func:`~tanksim_viz.geometry.heightfield_com`, computed for runs of frames sharing a
        triangulation at once); frames where neither is known get no point."""
        pending, self._pending_com = self._pending_com, []
        tank = self._tank
        floor, area = G.tank_floor(tank)
        coms: list = [None] * len(pending)
        i, n = 0, len(pending)
        while i < n:
            _, com, verts, tris = pending[i]
            if com is not None:
                coms[i] = com
                i += 1
                continue
            j = i + 1
            while j < n and pending[j][1] is None and pending[j][3] is tris and len(pending[j][2]) == len(verts):
                j += 1
            coms[i:j] = list(G.heightfield_com(np.stack([p[2] for p in pending[i:j]]), tris, floor, area))
            i = j
        ent = self._buffer.entity(P.LIQUID_COM, rr.Points3D)
        for (t, *_), com in zip(pending, coms):
            if np.all(np.isfinite(com)):
                ent.add(t, positions=com)
