"""Exact geometry of simple polygons in the cross-section plane (y, z) [m].

Checking a vertex list (simple, non-degenerate, counter-clockwise), its area moments
by the shoelace / Green's-theorem formulas, clipping it by a half-plane
``n . x <= c`` (Sutherland-Hodgman against one line, exact also for a non-convex
polygon: the bridging edges it adds along the line cancel in every moment), and the
chords of a line inside it (for drawing a free surface).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..errors import ParameterError
from .moments import AreaProperties, properties_from_raw

# Blocks of edges tested against all others at once in the self-intersection check
# (bounds the temporary arrays to _BLOCK x N).
_BLOCK = 256


def polygon_raw_moments(points: np.ndarray, ref_m) -> np.ndarray:
    """Raw moments (see :mod:`tanksim.tank.moments`) about ``ref_m`` of the polygon with
    vertices ``points`` (N, 2), closed implicitly; positive for counter-clockwise order."""
    p = np.ascontiguousarray(points, dtype=float).reshape(-1, 2)
    ref = np.asarray(ref_m, dtype=float)
    return _raw_moments(p, float(ref[0]), float(ref[1]))


@njit(cache=True)
def _raw_moments(p, ref_y, ref_z):
    # one pass over the edges (the quasi-static backend calls this a few times per coupled step)
    out = np.zeros(6)
    m = len(p)
    if m < 3:
        return out
    for i in range(m):
        j = i + 1 if i + 1 < m else 0
        y0, z0 = p[i, 0] - ref_y, p[i, 1] - ref_z
        y1, z1 = p[j, 0] - ref_y, p[j, 1] - ref_z
        cr = y0 * z1 - y1 * z0
        out[0] += cr
        out[1] += (y0 + y1) * cr
        out[2] += (z0 + z1) * cr
        out[3] += (y0 * y0 + y0 * y1 + y1 * y1) * cr
        out[4] += (z0 * z0 + z0 * z1 + z1 * z1) * cr
        out[5] += (y0 * z1 + 2.0 * y0 * z0 + 2.0 * y1 * z1 + y1 * z0) * cr
    out[0] /= 2.0
    out[1] /= 6.0
    out[2] /= 6.0
    out[3] /= 12.0
    out[4] /= 12.0
    out[5] /= 24.0
    return out


def polygon_properties(points: np.ndarray, empty_at_m=None) -> AreaProperties:
    """Area properties of a counter-clockwise polygon (moments taken about its vertex mean
    so that the central moments do not cancel)."""
    pts = np.asarray(points, dtype=float)
    if len(pts) < 3:
        at = pts.mean(axis=0) if len(pts) else np.zeros(2)
        return AreaProperties.empty(at if empty_at_m is None else empty_at_m)
    ref = pts.mean(axis=0)
    return properties_from_raw(polygon_raw_moments(pts, ref), ref, empty_at_m)


def clip_polygon(points: np.ndarray, normal: np.ndarray, level: float) -> np.ndarray:
    """Vertices of ``polygon ∩ {x : normal . x <= level}`` in order (Sutherland-Hodgman
    against one line). A vertex on the line counts as inside."""
    n = np.asarray(normal, dtype=float)
    return _clip(np.ascontiguousarray(points, dtype=float).reshape(-1, 2), float(n[0]), float(n[1]), float(level))


@njit(cache=True)
def _clip(p, n0, n1, level):
    m = len(p)
    out = np.empty((2 * m, 2))
    k = 0
    for i in range(m):
        j = i + 1 if i + 1 < m else 0
        s = p[i, 0] * n0 + p[i, 1] * n1 - level
        s1 = p[j, 0] * n0 + p[j, 1] * n1 - level
        inside = s <= 0.0
        # per edge i: the start vertex if inside, then the crossing point if the edge crosses
        if inside:
            out[k, 0] = p[i, 0]
            out[k, 1] = p[i, 1]
            k += 1
        if inside != (s1 <= 0.0):
            t = s / (s - s1)
            out[k, 0] = p[i, 0] + t * (p[j, 0] - p[i, 0])
            out[k, 1] = p[i, 1] + t * (p[j, 1] - p[i, 1])
            k += 1
    return out[:k].copy()


def line_chords(points: np.ndarray, normal: np.ndarray, level: float) -> np.ndarray:
    """Pieces of the line ``normal . x = level`` inside the polygon, shape (k, 2, 2): the
    boundary crossings sorted along ``t = (n_z, -n_y)`` (increasing y for a level line) and
    paired (Jordan: they alternate in / out). Same inside rule as :func:`clip_polygon`."""
    n = np.asarray(normal, dtype=float)
    return _chords(np.ascontiguousarray(points, dtype=float).reshape(-1, 2), float(n[0]), float(n[1]), float(level))


@njit(cache=True)
def _chords(p, n0, n1, level):
    m = len(p)
    x = np.empty((m, 2))
    k = 0
    for i in range(m):
        j = i + 1 if i + 1 < m else 0
        s = p[i, 0] * n0 + p[i, 1] * n1 - level
        s1 = p[j, 0] * n0 + p[j, 1] * n1 - level
        if (s <= 0.0) != (s1 <= 0.0):
            t = s / (s - s1)
            x[k, 0] = p[i, 0] + t * (p[j, 0] - p[i, 0])
            x[k, 1] = p[i, 1] + t * (p[j, 1] - p[i, 1])
            k += 1
    along = np.empty(k)
    for i in range(k):
        along[i] = x[i, 0] * n1 - x[i, 1] * n0
    order = np.argsort(along, kind="mergesort")   # stable, as the crossings' order on ties
    pairs = k // 2
    out = np.empty((pairs, 2, 2))
    for q in range(2 * pairs):
        out[q // 2, q % 2, 0] = x[order[q], 0]
        out[q // 2, q % 2, 1] = x[order[q], 1]
    return out


def _orient(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Twice the signed area of triangles (a, b, c), broadcast over leading axes."""
    return (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0])


def first_crossing(points: np.ndarray) -> tuple[int, int] | None:
    """The first pair of edges (i, j) of the closed polygon that intersect (touching and
    overlapping included), or None if it is simple. Edge i runs from vertex i to i+1;
    adjacent edges count only if they fold back onto each other."""
    p = np.asarray(points, dtype=float)
    n = len(p)
    a, b = p, np.roll(p, -1, axis=0)
    # Adjacent edges i, i+1 share vertex i+1: they overlap only if collinear and reversed.
    d0, d1 = b - a, np.roll(b - a, -1, axis=0)
    fold = (d0[:, 0] * d1[:, 1] - d0[:, 1] * d1[:, 0] == 0.0) & ((d0 * d1).sum(axis=1) < 0.0)
    if fold.any():
        i = int(np.argmax(fold))
        return i, (i + 1) % n
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    idx = np.arange(n)
    for start in range(0, n, _BLOCK):
        i = idx[start:start + _BLOCK, None]
        ai, bi = a[i[:, 0]][:, None, :], b[i[:, 0]][:, None, :]
        aj, bj = a[None, :, :], b[None, :, :]
        o1, o2 = _orient(ai, bi, aj), _orient(ai, bi, bj)
        o3, o4 = _orient(aj, bj, ai), _orient(aj, bj, bi)
        boxes = ((lo[i[:, 0]][:, None, :] <= hi[None, :, :]) & (lo[None, :, :] <= hi[i[:, 0]][:, None, :])).all(-1)
        hit = (o1 * o2 <= 0.0) & (o3 * o4 <= 0.0) & boxes
        # Only pairs j > i that are not neighbours (which share a vertex by construction).
        hit &= (idx[None, :] > i) & (idx[None, :] != i + 1) & ~((i == 0) & (idx[None, :] == n - 1))
        if hit.any():
            r, c = np.argwhere(hit)[0]
            return int(i[r, 0]), int(c)
    return None


def checked_polygon(points, name: str = "tank.points", error: type[ParameterError] = ParameterError) -> np.ndarray:
    """``points`` as a counter-clockwise (N, 2) float array of a simple polygon.

    Accepts any sequence of (y, z) pairs; a closing vertex equal to the first and
    repeated consecutive vertices are dropped. Raises ``error`` naming ``name`` if the
    points are not (N, 2) finite numbers, fewer than 3 distinct, enclose zero area, or
    the outline crosses or touches itself.
    """
    try:
        p = np.array(points, dtype=float)
    except (TypeError, ValueError):
        raise error(f"{name} is not allowed: must be a list of (y, z) pairs of numbers in metres") from None
    if p.ndim != 2 or p.shape[1] != 2:
        raise error(f"{name} is not allowed: must be a list of (y, z) pairs in metres, got shape {p.shape}")
    if not np.isfinite(p).all():
        raise error(f"{name} is not allowed: every coordinate must be finite")
    keep = np.any(p != np.roll(p, 1, axis=0), axis=1)
    p = p[keep] if keep.any() else p[:1]
    if len(p) < 3:
        raise error(f"{name} is not allowed: needs at least 3 distinct vertices, got {len(p)}")
    # Degenerate: every triangle (mean, edge) flat, i.e. the vertices (nearly) on one line.
    d = p - p.mean(axis=0)
    spread = np.abs(d[:, 0] * np.roll(d[:, 1], -1) - np.roll(d[:, 0], -1) * d[:, 1]).sum() / 2.0
    extent = np.ptp(p, axis=0).max()
    if not spread > 1e-12 * extent * extent:
        raise error(f"{name} is not allowed: the polygon is degenerate (zero area)")
    crossing = first_crossing(p)
    if crossing is not None:
        i, j = crossing
        raise error(f"{name} is not allowed: the polygon must be simple, but its edges {i} "
                    f"({p[i].tolist()} -> {p[(i + 1) % len(p)].tolist()}) and {j} "
                    f"({p[j].tolist()} -> {p[(j + 1) % len(p)].tolist()}) intersect")
    return p if polygon_raw_moments(p, p.mean(axis=0))[0] > 0.0 else p[::-1].copy()
