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


def threaded(kernel, parallel=True, **calls):
    """The ``parallel=True`` copy of the njit ``kernel`` (same options), calling ``calls[name]``
    where the kernel calls the global ``name``. ``parallel=False``: a serial copy that only calls
    other kernels (threaded ones), for a driver whose own loops and array statements are not worth
    the parallel compilation."""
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
    return njit(cache=True, parallel=parallel, **options)(clone)


from . import advection, momentum, plic, step_kernels  # noqa: E402 - the kernels copied below

_youngs_normals = threaded(plic.youngs_normals)
_plane_alphas = threaded(plic.plane_alphas)
_sweep = threaded(advection.sweep, youngs_normals=_youngs_normals, plane_alphas=_plane_alphas)
predict_all = threaded(step_kernels.predict_all)
"""The momentum predictor (:func:`tanksim_vof.step_kernels.predict_all`) on numba's threads."""
advect_transport = threaded(step_kernels.advect_transport, False, indicator=threaded(advection.indicator),
                            face_momentum=threaded(momentum.face_momentum), sweep=_sweep)
"""The VOF sweeps and momentum transport (:func:`tanksim_vof.step_kernels.advect_transport`) with the box's
VOF sweeps, indicator and face momenta on numba's threads. Serial: its own copies, the momentum transport
sweeps (threaded, they measured no faster on 64x24x28, 7.99 vs 7.91 s over 2 s in four alternating rounds,
and took 20 instead of 9 s to compile) and the cut-cell kernels (threaded: 3.68 vs 3.15 s on a circular
tank's 48x18x18 over 1 s, three alternating rounds)."""
