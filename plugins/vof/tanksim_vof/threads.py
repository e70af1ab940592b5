"""Threaded copies of the step's serial kernels (numba ``parallel=True``), for 3-D grids.

The cell and face loops of the kernels that a 3-D step spends most of its time in are written
with ``prange`` over their first axis: in the serial kernels (plain ``njit``) that is a
``range``, in a copy made here it shares the x-planes out to numba's threads. Each cell or face
is computed by the same arithmetic either way and no loop here sums anything, so a threaded
kernel's results are bit-identical to the serial one's, on any number of threads.

:func:`threaded` compiles such a copy: the same code under the name ``<name>_threads`` (its own
on-disk cache), the kernels it calls replaced by their threaded copies where given.
"""

from __future__ import annotations

import types

from numba import njit


def threaded(kernel, **calls):
    """The ``parallel=True`` copy of the njit ``kernel`` (same options), calling ``calls[name]``
    where the kernel calls the global ``name``."""
    py = kernel.py_func
    name = py.__name__ + "_threads"
    scope = dict(py.__globals__)
    scope.update(calls)
    clone = types.FunctionType(py.__code__.replace(co_name=name, co_qualname=name), scope, name,
                               py.__defaults__, py.__closure__)
    clone.__qualname__ = name
    clone.__module__ = py.__module__
    clone.__doc__ = f"{py.__name__} on numba's threads (bit-identical results)."
    options = {k: v for k, v in kernel.targetoptions.items() if k not in ("parallel", "cache", "nopython")}
    return njit(cache=True, parallel=True, **options)(clone)


from . import advection, momentum, plic, step_kernels  # noqa: E402 - the kernels copied below

_youngs_normals = threaded(plic.youngs_normals)
_plane_alphas = threaded(plic.plane_alphas)
_sweep = threaded(advection.sweep, youngs_normals=_youngs_normals, plane_alphas=_plane_alphas)
_sweep_cut = threaded(advection.sweep_cut, youngs_normals=_youngs_normals, plane_alphas=_plane_alphas)
predict_all = threaded(step_kernels.predict_all)
"""The momentum predictor (:func:`tanksim_vof.step_kernels.predict_all`) on numba's threads."""
advect_transport = threaded(step_kernels.advect_transport, indicator=threaded(advection.indicator),
                            face_momentum=threaded(momentum.face_momentum), sweep=_sweep,
                            transport_sweep=threaded(momentum.transport_sweep), sweep_cut=_sweep_cut,
                            face_momentum_cut=threaded(momentum.face_momentum_cut),
                            face_velocity_cut=threaded(momentum.face_velocity_cut))
"""The VOF sweeps and momentum transport (:func:`tanksim_vof.step_kernels.advect_transport`) on numba's
threads, box or cut cells; the small cut cells' merging (a few cells, with sums) stays serial."""
