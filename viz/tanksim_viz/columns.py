"""Frames held in memory and sent to a recording as columns.

One ``rr.log`` call costs tens of microseconds, and a vehicle frame has a few
dozen entities, so logging each frame directly would cost more than the
simulation step it records. Frames are held in memory (numpy copies only) and sent with ``send_columns`` in
batches, with the derived quantities (wheel poses, quaternions, angles)
computed for the whole batch at once: every second of wall time, and when the
run ends (normally, by an error, or by Ctrl-C), so an
interrupted run leaves every frame it logged in the file.

Every column goes to rerun through :func:`send_columns`, as a copy in arrow's own memory. rerun wraps
numpy arrays without copying, and its file writer thread releases such an array later, which needs
the GIL for every buffer. That contention slowed the main thread more the longer the recording grew.
``benchmarks/bench_recording.py``, alternated with the zero-copy arrays: a 40 s run 1.19-1.22x the
plain run before, 1.07-1.12x with the copies (CPU 1.29-1.34x -> 1.08-1.13x); the standard 12 s run
1.12-1.13x before, 1.08-1.18x after (median of five 1.10x).
"""

from __future__ import annotations

import numpy as np
import pyarrow as pa
import rerun as rr

TIMELINE = "sim_time"


def arrow_owned(array: pa.Array) -> pa.Array:
    """``array`` copied into arrow's memory pool (releasing it needs no GIL), the same values."""
    return pa.concat_arrays([array, array.slice(0, 0)])


class _Owned:
    """A time or component column whose arrow array is handed over as an :func:`arrow_owned` copy
    (the rest of the column's interface is the wrapped column's)."""

    def __init__(self, column):
        self._column = column

    def __getattr__(self, name):
        return getattr(self._column, name)

    def as_arrow_array(self) -> pa.Array:
        return arrow_owned(self._column.as_arrow_array())


def send_columns(rec: rr.RecordingStream, path: str, index, columns) -> None:
    """``rec.send_columns`` with every index and component column sent as arrow-owned copies."""
    rec.send_columns(path, indexes=[_Owned(t) for t in index], columns=[_Owned(c) for c in columns])


class EntityColumns:
    """Frames of one entity: the times [s] and, per archetype field, one value per frame.

    ragged=False: each frame holds one instance (e.g. a translation (3,), a scalar);
    ragged=True: each frame holds a batch of any length (mesh vertices (n, 3), the six
    wheels' forces (6,)); all fields of a ragged entity share the batch length.
    """

    def __init__(self, archetype, ragged: bool = False):
        self.archetype = archetype
        self.ragged = ragged
        self.times: list[float] = []
        self.fields: dict[str, list] = {}

    def add(self, time_s: float, **values) -> None:
        self.times.append(time_s)
        for name, value in values.items():
            self.fields.setdefault(name, []).append(value)

    def __len__(self) -> int:
        return len(self.times)

    def send(self, rec: rr.RecordingStream, path: str) -> None:
        """Send the held frames to ``rec`` at ``path`` and forget them."""
        if not self.times:
            return
        index = [rr.TimeColumn(TIMELINE, duration=np.asarray(self.times, float))]
        if self.ragged:
            first = next(iter(self.fields.values()))
            lengths = [len(v) for v in first]
            columns = self.archetype.columns(**{k: np.concatenate(v) for k, v in self.fields.items()})
            columns = columns.partition(lengths=lengths)
        else:
            columns = self.archetype.columns(**{k: np.asarray(v) for k, v in self.fields.items()})
        send_columns(rec, path, index, columns)
        self.times = []
        self.fields = {}


class ColumnBuffer:
    """The held frames of the entities logged per frame as they come (mesh vertices and
    triangles, points), by entity path."""

    def __init__(self):
        self._entities: dict[tuple[str, str], EntityColumns] = {}

    def entity(self, path: str, archetype, ragged: bool = False, part: str = "") -> EntityColumns:
        """The columns of ``path``; ``part`` separates fields of one entity that are logged at
        different frames or with different batch lengths (a mesh's vertices and triangles)."""
        ent = self._entities.get((path, part))
        if ent is None:
            ent = self._entities[(path, part)] = EntityColumns(archetype, ragged)
        return ent

    def send(self, rec: rr.RecordingStream) -> None:
        """Send everything held, then hold nothing."""
        for (path, _), ent in self._entities.items():
            ent.send(rec, path)


def time_index(times_s) -> list:
    """The ``sim_time`` index column [s] for ``send_columns``."""
    return [rr.TimeColumn(TIMELINE, duration=np.asarray(times_s, float))]


def send_poses(rec: rr.RecordingStream, index, paths, positions, rotations) -> None:
    """One ``Transform3D`` column per entity: positions (F, k, 3) [m] and rotation matrices
    (F, k, 3, 3) (entity -> parent) of k entities over F frames, sent as translation +
    quaternion (rerun stores both as float32)."""
    from .geometry import quaternions_xyzw

    positions = np.asarray(positions, float)
    rotations = np.asarray(rotations, float)
    f, k = positions.shape[:2]
    quat = quaternions_xyzw(rotations.reshape(-1, 3, 3)).reshape(f, k, 4)
    for i, path in enumerate(paths):
        send_columns(rec, path, index, rr.Transform3D.columns(translation=positions[:, i], quaternion=quat[:, i]))


def send_scalars(rec: rr.RecordingStream, index, path: str, values) -> None:
    """Time series at ``path``: values (F,) for one series or (F, w) for w series (one
    ``Scalars`` batch of w values per frame)."""
    values = np.asarray(values, float)
    if values.ndim == 1:
        columns = rr.Scalars.columns(scalars=values)
    else:
        f, w = values.shape
        if w == 0:
            return
        columns = rr.Scalars.columns(scalars=values.ravel()).partition(lengths=[w] * f)
    send_columns(rec, path, index, columns)


class FrameStore:
    """Fixed-shape per-frame values, written straight into preallocated arrays (no allocation
    per frame, no stacking per batch). ``shapes``: field name -> shape of one frame's value.
    Write frame i as ``store.arrays[name][i] = value`` for i = ``store.n``, then ``store.n += 1``;
    :meth:`view` gives the filled part, :meth:`clear` starts the next batch."""

    def __init__(self, capacity: int, shapes: dict):
        self.capacity = int(capacity)
        self.n = 0
        self.arrays = {name: np.zeros((self.capacity,) + tuple(shape)) for name, shape in shapes.items()}

    @property
    def full(self) -> bool:
        return self.n >= self.capacity

    def view(self) -> dict:
        return {name: a[:self.n] for name, a in self.arrays.items()}

    def clear(self) -> None:
        self.n = 0
