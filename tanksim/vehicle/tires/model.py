"""The tire model protocol: what a tire model supplies to the wheels and to the reports.

A tire model turns one tire's load and slip state into its horizontal contact
forces and rolling-resistance moment. It supplies

* ``name``: what ``[tire] model = "..."`` in the parameter file selects;
* ``from_params(tire_params)``: the model built from the ``[tire]`` parameters
  (its coefficient ``file``, ``mu_scale``);
* ``force_kernel``: a numba ``njit`` function of ONE tire,
  ``force_kernel(p, Fz, kappa, alpha, vx) -> (Fx, Fy, My)``, with p the model's
  packed float64 parameter array (``packed_coefficients``), Fz [N] (<= 0: lifted,
  all zero), kappa [-], alpha [rad] (conventions of :mod:`.slip`), vx [m/s] the
  contact point's longitudinal speed; Fx [N] forward, Fy [N] left, My [N m]
  about the axle, opposing rolling. It must not allocate: the wheel step calls
  it about ten times per wheel and step.

Optionally, a model may split ``force_kernel`` in two for the wheel step's spin solve, which
evaluates one tire at several longitudinal slips with the same load, slip angle and speed:
``prepare_kernel(p, Fz, alpha, vx) -> q`` (a tuple of floats: what depends on those alone) and
``prepared_force_kernel(p, q, kappa) -> (Fx, Fy, My)``, the same numbers as ``force_kernel`` to the
last bit. Without them the wheel step calls ``force_kernel`` for every evaluation. A split model
may also give the two halves of ``prepared_force_kernel`` alone, ``prepared_longitudinal_kernel(p,
q, kappa) -> (Fx, My)`` and ``prepared_lateral_kernel(p, q, kappa) -> Fy`` (the same numbers
again): the spin solve needs only Fx and My until it has converged, and the side force once.

The wheel step (:mod:`tanksim.vehicle.wheels`) and :meth:`TireModel.forces` are
compiled per model around ``force_kernel`` (:mod:`.specialise`). The base class
derives the characteristic values the reports and checks use (peak and sliding
friction, slip stiffnesses) from ``force_kernel``; a model may override them
with closed forms.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ...errors import InputError
from ...validation import require_positive
from .slip import as_f64
from .specialise import specialise

if TYPE_CHECKING:  # pragma: no cover
    from ...params.model import TireParams

__all__ = ["TireModel", "tire_forces_kernel"]

TIRE_FORCES = None  # bound to each model's force kernel by specialise()


def tire_forces_kernel(p, Fz, kappa, alpha, vx, out):
    """Write Fx [N], Fy [N], My [N m] of n tires into out[0], out[1], out[2] (template, see
    :func:`.specialise.specialise`). Fz [N], kappa [-], alpha [rad], vx [m/s]: float64 arrays of
    length n; out: float64 (3, n)."""
    for i in range(Fz.shape[0]):
        Fx, Fy, My = TIRE_FORCES(p, Fz[i], kappa[i], alpha[i], vx[i])
        out[0, i] = Fx
        out[1, i] = Fy
        out[2, i] = My


class TireModel(ABC):
    """Base of the tire models (see the module docstring for what a model supplies).

    packed_coefficients: the float64 parameter array ``force_kernel`` reads (kept read-only);
    mu_scale: road friction relative to the model's reference surface [-], > 0.
    """

    name: ClassVar[str] = ""
    force_kernel: ClassVar  # staticmethod(njit function of one tire), see the module docstring
    prepare_kernel: ClassVar = None          # optional split of force_kernel (module docstring)
    prepared_force_kernel: ClassVar = None
    prepared_longitudinal_kernel: ClassVar = None   # optional halves of prepared_force_kernel
    prepared_lateral_kernel: ClassVar = None

    def __init__(self, packed_coefficients, mu_scale: float = 1.0):
        self.mu_scale = require_positive("mu_scale", mu_scale, InputError)
        p = np.array(packed_coefficients, dtype=np.float64).reshape(-1)
        p.setflags(write=False)
        self.packed_coefficients = p

    @classmethod
    @abstractmethod
    def from_params(cls, params: TireParams) -> TireModel:
        """The model built from the ``[tire]`` parameters (``file``: its coefficients, ``mu_scale``)."""

    # -- forces ----------------------------------------------------------------

    @classmethod
    def batch_kernel(cls):
        """The jitted ``kernel(p, Fz, kappa, alpha, vx, out)`` filling out (3, n) with Fx, Fy, My."""
        return specialise(tire_forces_kernel, cls.force_kernel)

    def forces(self, Fz_N, kappa, alpha_rad, vx_mps, out=None):
        """Fx [N], Fy [N], My [N m] for arrays of equal length (one entry per tire).

        Fz_N: vertical load [N] (<= 0: tire lifted, zero output); kappa: longitudinal
        slip [-]; alpha_rad: slip angle [rad] (alpha = -atan(vy/|vx|)); vx_mps:
        longitudinal contact-point speed [m/s] (sign of My). Fx forward and Fy left
        in the tire frame; My about the axle, opposing rolling (My < 0 for vx > 0).
        out: optional float64 (3, n) array written in place (no allocation).
        Returns views (Fx, Fy, My) of the result array.
        """
        Fz, k, a, vx = as_f64(Fz_N), as_f64(kappa), as_f64(alpha_rad), as_f64(vx_mps)
        n = Fz.shape[0]
        if k.shape[0] != n or a.shape[0] != n or vx.shape[0] != n:
            raise ValueError("forces: Fz_N, kappa, alpha_rad, vx_mps need equal length")
        if out is None:
            out = np.empty((3, n))
        self.batch_kernel()(self.packed_coefficients, Fz, k, a, vx, out)
        return out[0], out[1], out[2]

    # -- characteristic values (pure slip, for checks and reports) -------------

    @property
    def slip_range(self) -> tuple[float, float]:
        """Longitudinal slip interval [-] the peak-friction search scans (the model's validity range)."""
        return (-1.0, 1.0)

    def _check_load(self, Fz_N: float) -> float:
        Fz = float(Fz_N)
        if not (math.isfinite(Fz) and Fz > 0.0):
            raise ValueError(f"Fz_N must be finite and > 0, got {Fz_N!r}")
        return Fz

    def _abs_fx(self, Fz: float, kappa) -> np.ndarray:
        k = as_f64(kappa)
        n = k.shape[0]
        Fx, _, _ = self.forces(np.full(n, Fz), k, np.zeros(n), np.zeros(n))
        return np.abs(Fx)

    def sliding_friction_coefficient(self, Fz_N: float) -> float:
        """|Fx|/Fz of a locked wheel (kappa = -1), pure slip [-]."""
        Fz = self._check_load(Fz_N)
        return float(self._abs_fx(Fz, -1.0)[0] / Fz)

    def peak_friction_coefficient(self, Fz_N: float) -> float:
        """max over kappa in :attr:`slip_range` of |Fx|/Fz, pure slip [-].

        A 3001-point scan brackets the maximum, golden-section search refines it.
        """
        Fz = self._check_load(Fz_N)
        k_lo, k_hi = self.slip_range
        grid = np.linspace(k_lo, k_hi, 3001)
        f = self._abs_fx(Fz, grid)
        i = int(np.argmax(f))
        lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
        g = (math.sqrt(5.0) - 1.0) / 2.0
        x1, x2 = hi - g * (hi - lo), lo + g * (hi - lo)
        f1, f2 = self._abs_fx(Fz, x1)[0], self._abs_fx(Fz, x2)[0]
        for _ in range(80):
            if f1 >= f2:
                hi, x2, f2 = x2, x1, f1
                x1 = hi - g * (hi - lo)
                f1 = self._abs_fx(Fz, x1)[0]
            else:
                lo, x1, f1 = x1, x2, f2
                x2 = lo + g * (hi - lo)
                f2 = self._abs_fx(Fz, x2)[0]
        return float(max(f1, f2, f[i]) / Fz)

    def longitudinal_slip_stiffness(self, Fz_N: float) -> float:
        """dFx/dkappa at kappa = 0, alpha = 0 [N] (central difference; models may give it in closed form)."""
        Fz = self._check_load(Fz_N)
        h = 1e-6
        Fx, _, _ = self.forces(np.full(2, Fz), np.array([h, -h]), np.zeros(2), np.zeros(2))
        return float((Fx[0] - Fx[1]) / (2.0 * h))

    def cornering_stiffness(self, Fz_N: float) -> float:
        """dFy/dalpha at alpha = 0, kappa = 0 [N/rad], positive with tanksim's alpha (central difference)."""
        Fz = self._check_load(Fz_N)
        h = 1e-6
        _, Fy, _ = self.forces(np.full(2, Fz), np.zeros(2), np.array([h, -h]), np.zeros(2))
        return float((Fy[0] - Fy[1]) / (2.0 * h))
