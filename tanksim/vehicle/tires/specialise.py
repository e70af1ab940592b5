"""Numba kernels specialised per tire model, with the model's force kernel a compile-time constant.

A kernel that calls a tire model's force kernel (the batch force loop, the wheel
step) is written once as a plain Python function that calls the module global
``TIRE_FORCES``; :func:`specialise` makes a jitted copy of it per model with that
global bound to the model's kernel. Why not the obvious ways:

* passing the jitted force kernel as an argument from Python re-types it on
  every call (microseconds, a third of a wheel step) and keeps numba's on-disk
  cache from ever matching (the argument's type is the dispatcher object);
* a closure over the kernel misses the on-disk cache too (numba hashes the
  pickled cell, which differs from process to process);
* handing the kernel down from one jitted function to another as an argument
  makes it a run-time address, which numba refuses to cache.

Helpers of the template that call ``TIRE_FORCES`` themselves are copied into the
same namespace (``helpers``), so the whole call chain is bound to the model.

The copy keeps the template's code and module (so numba caches it next to the
template and invalidates it when the template's file changes) under a name
carrying a hash of the force kernel's module source, so editing a model's module
compiles a fresh copy instead of loading a stale one. A model whose source file
cannot be read is compiled once per process, without the disk cache.
"""

from __future__ import annotations

import functools
import hashlib
import inspect
import types

from numba import njit

__all__ = ["TIRE_FORCES_GLOBAL", "specialise"]

TIRE_FORCES_GLOBAL = "TIRE_FORCES"
"""The global a template calls as ``TIRE_FORCES(p, Fz, kappa, alpha, vx) -> (Fx, Fy, My)``."""


def _source_digest(py_func, bindings: tuple = ()) -> str | None:
    """Hash of the force kernel's name and its whole module source, and of the bound functions' names
    (None: source unavailable)."""
    try:
        source = inspect.getsource(inspect.getmodule(py_func))
    except (OSError, TypeError):
        return None
    bound = "".join(f"\n{name} = {fn.__module__}.{fn.__qualname__}" for name, fn in bindings)
    text = f"{py_func.__module__}.{py_func.__qualname__}\n{source}{bound}"
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _copy(fn: types.FunctionType, namespace: dict, digest: str | None) -> types.FunctionType:
    copy = types.FunctionType(fn.__code__, namespace, fn.__name__, fn.__defaults__)
    copy.__qualname__ = f"{fn.__qualname__}__{digest or 'nocache'}"
    copy.__module__ = fn.__module__
    copy.__doc__ = fn.__doc__
    return copy


@functools.lru_cache(maxsize=None)
def specialise(template: types.FunctionType, force_kernel, helpers: tuple = (), bindings: tuple = ()):
    """A jitted copy of the plain function ``template`` whose global ``TIRE_FORCES`` is
    ``force_kernel`` (a numba ``njit`` function of one tire); one copy per call signature per process.

    helpers: plain functions of the template's module that call ``TIRE_FORCES`` (or each other) and
    that the template calls by name; each gets a jitted copy in the same namespace, inlined into its
    callers (numba ``inline="always"``: no call per tire evaluation). (Passing the force kernel down
    as an argument instead would make it a run-time address, which numba cannot cache.) bindings:
    (global name, function) pairs bound the same way: a jitted function as it is (another kernel of
    the model, from the force kernel's module: its source is in the copy's hash), a plain function
    of the template's module as a jitted copy, like a helper. The bound functions'
    names are in the hash too, so two bindings of one template never share a cached copy.
    """
    digest = _source_digest(force_kernel.py_func, bindings)
    namespace = dict(template.__globals__)
    namespace[TIRE_FORCES_GLOBAL] = force_kernel
    for helper in helpers + tuple(fn for _, fn in bindings if not hasattr(fn, "py_func")):
        if helper.__globals__ is not template.__globals__:
            raise ValueError(f"helper {helper.__qualname__} must live in the module of {template.__qualname__}")
    for helper in helpers:
        namespace[helper.__name__] = njit(inline="always")(_copy(helper, namespace, digest))
    for name, fn in bindings:
        namespace[name] = fn if hasattr(fn, "py_func") else njit(_copy(fn, namespace, digest))
    return njit(cache=digest is not None)(_copy(template, namespace, digest))
