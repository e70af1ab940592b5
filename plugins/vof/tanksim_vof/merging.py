"""Small cut cells merged with a neighbour for the VOF: the Courant bound of a pair, not of a sliver.

A cut cell of open fraction theta << 1 (a sliver of the section in a corner of its cell) takes
through a face of aperture a the liquid volume a C per step (C = u dt / h), i.e. a C / theta of its
own open volume: keeping that below the Weymouth-Yue bound 1/2 made the step of a circular tank
on 64x64 in the y-z plane ~40x shorter than the box's (theta = 0.0034, a = 0.136 next to it).

Cell merging (Kirkpatrick, Armfield & Kent, J. Comput. Phys. 184, 2003; the "minimum open
fraction" of FAVOR codes, Hirt & Sicilian 1985, without changing the geometry): a cell with
0 < theta < ``threshold`` is linked to the open neighbour it shares the largest aperture with;
the linked cells form groups (union-find: a chain of small cells is one group). The sweeps keep
their face fluxes unchanged (so the momentum transport, which uses the same fluxes, and the
volume sum theta f V are untouched); after each sweep, a group in which a cell left [0, 1]
(its small cell took more than its open volume) has the excess or deficit, exactly, shared by
the group's other cells in proportion to their room (:func:`redistribute`), i.e. the group
acts as one cell of the group's open volume Theta = sum theta. Groups in bounds are left as
they are, so a liquid at rest (no flux at all) and every uncut cell are unchanged. For the group
to have the room, a small cell sweeps with the Weymouth-Yue indicator of its group's largest
cell (:func:`anchor_indicator`); what a group still has no room for (a small donor's strip
wider than the cell: ~2e-8 cell volumes over a 4 s slosh on 64x64) goes to its open neighbours.

The step's Courant bound per face is then a_f |C_f| / min(Theta_L, Theta_R) <= cfl with Theta
of a grouped cell its group's volume (:attr:`CellMerging.face_factors`, at least 1: never a
longer step than the uncut grid's), evaluated with each face's own velocity
(:meth:`CellMerging.courant_speeds`) instead of the largest speed times the largest factor; and, since a
cut cell's two apertures along an axis differ, by the inflow through both of them together
(:func:`max_inflow_speed`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

#: cells with an open fraction below this are merged (Theta >= it for most groups: a face factor <= 1/it)
MERGE_OPEN_FRACTION = 0.5


def _find(parent: np.ndarray, i: int) -> int:
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i


def kernel_args(merging) -> tuple:
    """The arrays :func:`tanksim_vof.step_kernels.advect_transport` takes for ``merging`` (a
    :class:`CellMerging`, or None: empty arrays, no group): small cells, their anchors, the open fractions,
    the groups' members and offsets, their rings and offsets."""
    if merging is None:
        ints = np.zeros(0, np.int64)
        one = np.zeros(1, np.int64)
        return ints, ints, np.zeros(0), ints, one, ints, one
    m = merging
    return m.small_members, m.small_anchor, m.theta_flat, m.members, m.start, m.ring, m.ring_start


class CellMerging:
    """Groups of small cut cells and their merged Courant factors on one :class:`CutCellGeometry`.

    threshold : open fraction below which a cell is merged (0: no merging; the factors are then the
    per-face a_f / min(theta_L, theta_R)). Attributes: ``members`` (flat cell indices, grouped),
    ``start`` (offsets of each group in ``members``, one more than groups), ``group_volume``
    (Theta per cell: its group's open fraction sum, its own theta if ungrouped), ``face_factors``
    (per axis, the face arrays' shapes: max(1, a_f / min(Theta_L, Theta_R)); 1 on closed faces).
    """

    def __init__(self, geometry, threshold: float = MERGE_OPEN_FRACTION):
        th = geometry.theta
        shape = th.shape
        n = th.size
        flat = th.ravel()
        parent = np.arange(n)
        aps = geometry.apertures
        small = np.flatnonzero((flat > 0.0) & (flat < threshold))
        for c in small:
            idx = np.unravel_index(c, shape)
            best, best_a = -1, 0.0
            for ax in range(3):
                for side in (0, 1):  # the low face (index idx[ax]) and the high face (idx[ax] + 1)
                    nb = list(idx)
                    nb[ax] += 1 if side else -1
                    if not 0 <= nb[ax] < shape[ax]:
                        continue
                    face = list(idx)
                    face[ax] += side
                    a = float(aps[ax][tuple(face)])
                    if a > best_a:
                        best, best_a = int(np.ravel_multi_index(nb, shape)), a
            if best >= 0:
                ra, rb = _find(parent, int(c)), _find(parent, best)
                if ra != rb:
                    parent[max(ra, rb)] = min(ra, rb)
        roots = parent
        while True:  # pointer jumping to every cell's root (parents always have the smaller index)
            nxt = roots[roots]
            if np.array_equal(nxt, roots):
                break
            roots = nxt
        counts = np.bincount(roots, minlength=n)
        grouped = np.flatnonzero(counts[roots] > 1)
        order = np.argsort(roots[grouped], kind="stable")
        self.members = grouped[order].astype(np.int64)
        r = roots[self.members]
        self.start = np.flatnonzero(np.r_[True, r[1:] != r[:-1], True]).astype(np.int64) if len(r) else \
            np.zeros(1, dtype=np.int64)
        vol = np.bincount(roots, weights=flat, minlength=n)
        self.group_volume = np.where(counts[roots] > 1, vol[roots], flat).reshape(shape)
        self.theta_flat = np.ascontiguousarray(flat)
        # per group its largest cell (the anchor), and the group's small cells with their anchor (group_indicator)
        anchors = np.array([self.members[a + int(np.argmax(flat[self.members[a:b]]))]
                            for a, b in zip(self.start[:-1], self.start[1:])], dtype=np.int64)
        sizes = np.diff(self.start)
        anchor_of = np.repeat(anchors, sizes) if len(anchors) else np.zeros(0, dtype=np.int64)
        is_small = flat[self.members] < threshold
        self.small_members = self.members[is_small]
        self.small_anchor = anchor_of[is_small]
        self.threshold = float(threshold)
        self.face_factors = tuple(self._factors(ax, a) for ax, a in enumerate(aps))
        # the faces whose factor exceeds 1 (flat indices, factors): the few the step bound looks at one by one
        self._steep = tuple((np.flatnonzero(k > 1.0).astype(np.int64), np.ascontiguousarray(k.ravel()[k.ravel() > 1.0]))
                            for k in self.face_factors)
        # the inflow bound's lists per axis (None: a flat axis): the cells not like the box's along it, and the groups
        self._inflow = tuple(self._inflow_lists(ax, a, roots.reshape(shape), counts[roots].reshape(shape) > 1)
                             for ax, a in enumerate(aps))
        self.ring, self.ring_start = self._rings(aps, shape)
        #: groups brought back into [0, 1] by :meth:`redistribute` so far, and of those the ones that needed their
        #: open neighbours (diagnostics)
        self.corrections = 0
        self.spills = 0
        self.spilled_volume = 0.0  # |liquid volume| the spills moved [cell volumes]

    def _rings(self, aps, shape):
        """Per group the open cells outside it that share an open face with one of its cells (flat, CSR)."""
        ring, ring_start = [], [0]
        for g in range(self.n_groups):
            mem = self.members[self.start[g]:self.start[g + 1]]
            inside = set(int(c) for c in mem)
            out = []
            for c in mem:
                idx = np.unravel_index(int(c), shape)
                for ax in range(3):
                    for side in (0, 1):
                        nb = list(idx)
                        nb[ax] += 1 if side else -1
                        if not 0 <= nb[ax] < shape[ax]:
                            continue
                        face = list(idx)
                        face[ax] += side
                        q = int(np.ravel_multi_index(nb, shape))
                        if aps[ax][tuple(face)] > 0.0 and q not in inside and q not in out:
                            out.append(q)
            ring += sorted(out)
            ring_start.append(len(ring))
        return np.array(ring, dtype=np.int64), np.array(ring_start, dtype=np.int64)

    def _inflow_lists(self, ax: int, a: np.ndarray, roots: np.ndarray, grouped: np.ndarray):
        """Flat face indices (of the a-faces' array) of the two faces along ``ax`` and their apertures, for (1) the
        ungrouped open cells whose two apertures are not both their theta (an uncut cell's 1: the box's case,
        whose face bound suffices) and (2) the groups' cells (CSR by group, the faces inside a group closed:
        a group's own exchange does not fill it); with 1/theta, 1/Theta."""
        shape = self.group_volume.shape
        n_ax = shape[ax]
        if n_ax < 2:
            return None
        th = self.theta_flat.reshape(shape)
        idx = np.indices(shape)
        hi_idx = idx.copy()
        hi_idx[ax] += 1
        lo_face = np.ravel_multi_index(tuple(idx), a.shape)
        hi_face = np.ravel_multi_index(tuple(hi_idx), a.shape)
        a_lo, a_hi = a.ravel()[lo_face].copy(), a.ravel()[hi_face].copy()
        nb_lo = idx.copy()
        nb_lo[ax] = np.maximum(idx[ax] - 1, 0)
        nb_hi = idx.copy()
        nb_hi[ax] = np.minimum(idx[ax] + 1, n_ax - 1)
        # a face inside a group carries none of the group's inflow
        a_lo[(roots[tuple(nb_lo)] == roots) & (idx[ax] > 0) & grouped] = 0.0
        a_hi[(roots[tuple(nb_hi)] == roots) & (idx[ax] < n_ax - 1) & grouped] = 0.0
        outer_lo, outer_hi = idx[ax] == 0, idx[ax] == n_ax - 1  # the domain's closed faces carry no flow
        boxlike = (outer_lo | (a_lo == th)) & (outer_hi | (a_hi == th))
        single = (th > 0.0) & ~grouped & ~boxlike
        mem = np.unravel_index(self.members, shape)
        inv_group = 1.0 / self.group_volume.ravel()[self.members[self.start[:-1]]] if self.n_groups else np.zeros(0)
        return (lo_face[single].astype(np.int64), hi_face[single].astype(np.int64), a_lo[single], a_hi[single],
                1.0 / th[single], lo_face[mem].astype(np.int64), hi_face[mem].astype(np.int64), a_lo[mem], a_hi[mem],
                self.start, inv_group)

    def courant_speeds(self, u, v, w) -> tuple[float, float, float]:
        """Per axis the Courant speed of the step bound [m/s]: the largest of |u_f| max(1, a_f / min(Theta_L,
        Theta_R)) over the faces and of the cut cells' two-sided inflow (:meth:`max_inflow_speeds`)."""
        out = []
        for q, (faces, k), inflow in zip((u, v, w), self._steep, self.max_inflow_speeds(u, v, w)):
            out.append(max(float(q.max()), -float(q.min()), max_face_speed(q, faces, k), inflow))
        return tuple(out)

    def max_inflow_speeds(self, u, v, w) -> tuple[float, float, float]:
        """Per axis, the largest sum over a cut cell's (or group's) two faces along it of the inflow a_f u_f,
        over its open fraction theta (Theta) [m/s] (see :func:`max_inflow_speed`)."""
        return tuple(0.0 if lists is None else max_inflow_speed(q, *lists)
                     for q, lists in zip((u, v, w), self._inflow))

    def group_indicator(self, f: np.ndarray, cc: np.ndarray) -> None:
        """Give the small cells of every group the Weymouth-Yue cell-centred indicator cc (in place) of their
        group's largest cell (see :func:`anchor_indicator`); ``f`` is not used (the group's cells keep their
        fractions)."""
        if len(self.small_members):
            if not cc.flags.c_contiguous:
                raise ValueError("CellMerging.group_indicator: cc must be C-contiguous")
            anchor_indicator(cc.reshape(-1), self.small_members, self.small_anchor)

    @property
    def n_groups(self) -> int:
        """Number of merged groups."""
        return len(self.start) - 1

    def _factors(self, ax: int, a: np.ndarray) -> np.ndarray:
        out = np.ones(a.shape)
        n = self.group_volume.shape[ax]
        if n < 2:
            return out
        inner = tuple(slice(1, n) if d == ax else slice(None) for d in range(3))
        lo = self.group_volume[tuple(slice(0, n - 1) if d == ax else slice(None) for d in range(3))]
        hi = self.group_volume[inner]
        den = np.minimum(lo, hi)
        ap = a[inner]
        ok = (ap > 0.0) & (den > 0.0)
        out[inner] = np.where(ok, np.maximum(1.0, ap / np.where(ok, den, 1.0)), 1.0)
        return out

    def max_factors(self) -> np.ndarray:
        """Per axis the largest face factor (the old bound's factor with merging)."""
        return np.array([float(k.max()) for k in self.face_factors])

    def redistribute(self, f: np.ndarray) -> None:
        """Bring every group's fractions f (open-volume fractions, in place) back into [0, 1], keeping
        the group's liquid volume sum theta f exactly (see :func:`redistribute`); counts the groups corrected
        in :attr:`corrections` (:attr:`spills`: those that needed their neighbours)."""
        if len(self.members):
            if not f.flags.c_contiguous:
                raise ValueError("CellMerging.redistribute: f must be C-contiguous (it is updated in place)")
            fixed, spilled, vol = redistribute(f.reshape(-1), self.theta_flat, self.members, self.start, self.ring,
                                               self.ring_start)
            self.corrections += fixed
            self.spills += spilled
            self.spilled_volume += vol


@njit(cache=True)
def _share(f, theta, cells, lo, hi, amount):
    """Give the liquid volume ``amount`` (cell volumes; < 0: take it) to cells[lo:hi] in proportion to their room
    theta (1 - f) (their liquid theta f): all of it if they have the room, else fill (empty) them; the rest."""
    room = 0.0
    for p in range(lo, hi):
        c = cells[p]
        room += theta[c] * ((1.0 - f[c]) if amount > 0.0 else f[c])
    if room <= 0.0:
        return amount
    s = min(abs(amount) / room, 1.0)
    left = amount
    for p in range(lo, hi):
        c = cells[p]
        d = s * ((1.0 - f[c]) if amount > 0.0 else -f[c])
        f[c] += d
        left -= theta[c] * d
    return left


@njit(cache=True)
def redistribute(f, theta, members, start, ring, ring_start):
    """Per group (``members[start[g]:start[g+1]]``, flat indices into f and theta): if a cell's f is outside
    [0, 1], clip it and give the clipped liquid volume theta (f - clip(f)) to the group's cells in
    proportion to their room theta (1 - f) (an excess) or their liquid theta f (a deficit); what the group
    has no room for (a small cell that, as a donor, passed more than its own liquid or air: its strip
    is wider than the cell, here at most ~1e-8 of a cell) goes the same way to the group's open neighbours
    (``ring[ring_start[g]:ring_start[g+1]]``). Exact to round-off in sum theta f (the round-off goes to the
    member with the most room). Returns the numbers of groups corrected and of those that spilled, and the
    liquid volume the spills moved (cell volumes, absolute)."""
    n_fixed = 0
    n_spilled = 0
    moved = 0.0
    for g in range(len(start) - 1):
        lo, hi = start[g], start[g + 1]
        bad = False
        for p in range(lo, hi):
            x = f[members[p]]
            if x < 0.0 or x > 1.0:
                bad = True
        if not bad:
            continue
        n_fixed += 1
        excess = 0.0
        for p in range(lo, hi):
            c = members[p]
            x = f[c]
            if x > 1.0:
                excess += theta[c] * (x - 1.0)
                f[c] = 1.0
            elif x < 0.0:
                excess += theta[c] * x
                f[c] = 0.0
        left = _share(f, theta, members, lo, hi, excess)
        if abs(left) > 1e-14 * abs(excess):
            n_spilled += 1
            moved += abs(left)
            left = _share(f, theta, ring, ring_start[g], ring_start[g + 1], left)
        if left != 0.0:
            best = members[lo]
            best_r = -1.0
            for p in range(lo, hi):
                c = members[p]
                r = theta[c] * ((1.0 - f[c]) if left > 0.0 else f[c])
                if r > best_r:
                    best_r = r
                    best = c
            f[best] += left / theta[best]
    return n_fixed, n_spilled, moved


@njit(cache=True)
def max_face_speed(q, faces, k):
    """max over the listed faces (flat indices) of |q| k [m/s]: with the faces whose factor k exceeds 1, and the
    largest |q| of all faces (factor >= 1 everywhere), the largest |q| k of the grid."""
    qf = q.reshape(-1)
    m = 0.0
    for p in range(len(faces)):
        s = abs(qf[faces[p]]) * k[p]
        if s > m:
            m = s
    return m


@njit(cache=True)
def max_inflow_speed(q, lo, hi, a_lo, a_hi, inv_theta, g_lo, g_hi, g_alo, g_ahi, g_start, g_inv):
    """max over the listed cut cells, and over the groups, of the inflow max(0, a_lo q_lo) + max(0, -a_hi q_hi)
    through the two faces along the axis of q (flat face indices lo, hi), over the open fraction theta (Theta)
    [m/s]. Weymouth-Yue's sweep stays in [0, 1] when each face's outflow is within half the donor's open
    volume (the face bound) *and* the inflow from both sides together within half the receiver's: in an
    uncut cell the face bound of a divergence-free flow suffices (the box), but a cut cell's two apertures
    differ, and the flow that turns along the wall compresses it within one sweep."""
    qf = q.reshape(-1)
    m = 0.0
    for p in range(len(lo)):
        s = (max(0.0, a_lo[p] * qf[lo[p]]) + max(0.0, -a_hi[p] * qf[hi[p]])) * inv_theta[p]
        if s > m:
            m = s
    for g in range(len(g_start) - 1):
        s = 0.0
        for p in range(g_start[g], g_start[g + 1]):
            s += max(0.0, g_alo[p] * qf[g_lo[p]]) + max(0.0, -g_ahi[p] * qf[g_hi[p]])
        s *= g_inv[g]
        if s > m:
            m = s
    return m


@njit(cache=True)
def anchor_indicator(cc, small, anchor):
    """cc of each small cell (flat indices ``small``) <- cc of its group's largest cell (``anchor``). A small cell
    filled through one face in one sweep and emptied through another in the next (its apertures differ along
    the two axes) with its own indicator 0 piles up in that sweep up to a few times its open volume, more
    than its full group may have room for; with its anchor's indicator the sweep's dilatation term cc (a C_hi
    - a C_lo) compensates it within the sweep as it does in the anchor."""
    for p in range(len(small)):
        cc[small[p]] = cc[anchor[p]]
