"""The columns go to rerun as copies in arrow's own memory (tanksim_viz.columns): an array that wraps
numpy memory would be released later from rerun's writer thread, which needs the GIL for it and slows
the run (benchmarks/bench_recording.py)."""

from __future__ import annotations

import numpy as np
import pyarrow as pa
import rerun as rr

from tanksim_viz.columns import arrow_owned, send_columns, time_index


def _addresses(array: pa.Array) -> list[int]:
    return [b.address for b in array.buffers() if b is not None and b.size]


def _inside(address: int, x: np.ndarray) -> bool:
    return x.ctypes.data <= address < x.ctypes.data + x.nbytes


def test_arrow_owned_copies_the_values_out_of_numpy_memory():
    x = np.arange(12, dtype=np.float32)
    wrapped = pa.FixedSizeListArray.from_arrays(x, 3)   # zero-copy: its values are x's memory
    assert any(_inside(a, x) for a in _addresses(wrapped))
    owned = arrow_owned(wrapped)
    assert owned.equals(wrapped) and owned.type == wrapped.type
    assert not any(_inside(a, x) for a in _addresses(owned))


def test_send_columns_hands_over_owned_copies_of_every_column():
    """What the recording receives equals the columns, and every buffer of it comes from arrow's memory
    pool (rerun's own arrays of these columns wrap numpy memory: the pool does not grow for them)."""
    times = np.array([0.0, 0.02, 0.04])
    index = time_index(times)
    columns = rr.Scalars.columns(scalars=np.array([1.0, 2.0, 3.0]))
    sent = []

    def taken(column):
        before = pa.total_allocated_bytes()
        array = column.as_arrow_array()
        pooled = pa.total_allocated_bytes() - before
        sent.append((array, pooled, sum(b.size for b in array.buffers() if b is not None)))
        return array

    class Recording:
        def send_columns(self, path, indexes, columns):
            assert path == "series/x"
            for t, ref in zip(indexes, index, strict=True):
                assert t.timeline_name() == ref.timeline_name() and taken(t).equals(ref.as_arrow_array())
            for c, ref in zip(columns, list(rr.Scalars.columns(scalars=np.array([1.0, 2.0, 3.0]))), strict=True):
                assert c.component_descriptor() == ref.component_descriptor()
                assert taken(c).equals(ref.as_arrow_array())

    send_columns(Recording(), "series/x", index, columns)
    assert len(sent) == 1 + len(list(columns))
    for array, pooled, size in sent:
        assert size > 0 and pooled >= size
    # the check can tell: rerun's own array of the same column is numpy's memory
    before = pa.total_allocated_bytes()
    index[0].as_arrow_array()
    assert pa.total_allocated_bytes() == before
