"""The ``pac2002`` tire model: Magic Formula forces (MF-Tyre 5.2 / PAC2002), steady state, zero camber.

This module turns the slip state of each tire into the horizontal contact
forces and the rolling resistance moment the vehicle model applies at every
time step. The hot path is a numba kernel of one tire over a packed
coefficient array (:func:`pac2002_force_kernel`, the model's ``force_kernel``),
so the vehicle loop creates no Python objects per wheel.

Frame and sign conventions
--------------------------
Slips and axes as in :mod:`tanksim.vehicle.tires.slip` (ISO 8855 axes; kappa > 0
driving, kappa = -1 locked; alpha = -atan(vy/|vx|), so slip angle and side force
have the same sign). Fx > 0 forward for kappa > 0; alpha > 0 means the contact
point moves to the right of the heading, and the tire pushes left: Fy > 0.

* The .tir data are in the ISO / TYDEX W-axis convention,
  ``tan(alpha_ISO) = +vy/|vx|``, with the same x, y axes; that is why PKY1 < 0.
  The lateral formulas are therefore evaluated at ``alpha_ISO = -alpha``, which
  keeps every asymmetric term of the data with its measured sign.
* My is the rolling resistance moment about +y; it opposes forward rolling,
  so My < 0 for vx > 0.

Equations (Pacejka, *Tire and Vehicle Dynamics*, 2nd ed., 2006, sec. 4.3.2,
the 4.E equation set; MF-Tyre 5.2 = PAC2002 form; inclination gamma = 0 so every
camber term is dropped; a = alpha_ISO)::

    Fz0' = FNOMIN*LFZO,   dfz = (Fz - Fz0')/Fz0'

  pure longitudinal slip
    SHx = (PHX1 + PHX2 dfz) LHX,            kx = kappa + SHx
    Cx  = PCX1 LCX,   mux = (PDX1 + PDX2 dfz) LMUX,   Dx = mux Fz
    Ex  = (PEX1 + PEX2 dfz + PEX3 dfz^2)(1 - PEX4 sgn kx) LEX   (<= 1)
    Kx  = Fz (PKX1 + PKX2 dfz) exp(PKX3 dfz) LKX,    Bx = Kx/(Cx Dx)
    SVx = Fz (PVX1 + PVX2 dfz) LVX LMUX
    Fx0 = Dx sin(Cx atan(Bx kx - Ex (Bx kx - atan(Bx kx)))) + SVx

  pure lateral slip
    SHy = (PHY1 + PHY2 dfz) LHY,            ay = a + SHy
    Cy  = PCY1 LCY,   muy = (PDY1 + PDY2 dfz) LMUY,   Dy = muy Fz
    Ey  = (PEY1 + PEY2 dfz)(1 - PEY3 sgn ay) LEY                (<= 1)
    Ky  = PKY1 Fz0' sin(2 atan(Fz/(PKY2 Fz0'))) LKY,  By = Ky/(Cy Dy)
    SVy = Fz (PVY1 + PVY2 dfz) LVY LMUY
    Fy0 = Dy sin(Cy atan(By ay - Ey (By ay - atan(By ay)))) + SVy

  combined slip (weighting functions)
    G(B, C, E, s) = cos(C atan(B s - E (B s - atan(B s))))
    Bxa = RBX1 cos(atan(RBX2 kappa)) LXAL,  Cxa = RCX1,  Exa = REX1 + REX2 dfz
    Gxa = G(Bxa, Cxa, Exa, a + RHX1) / G(Bxa, Cxa, Exa, RHX1),   Fx = Gxa Fx0
    Byk = RBY1 cos(atan(RBY2 (a - RBY3))) LYKA,  Cyk = RCY1,  Eyk = REY1 + REY2 dfz
    SHyk = RHY1 + RHY2 dfz
    Gyk = G(Byk, Cyk, Eyk, kappa + SHyk) / G(Byk, Cyk, Eyk, SHyk)
    DVyk = muy Fz (RVY1 + RVY2 dfz) cos(atan(RVY4 a))
    SVyk = DVyk sin(RVY5 atan(RVY6 kappa)) LVYKA,             Fy = Gyk Fy0 + SVyk

  rolling resistance moment (MF-Tyre 5.2)
    My = -s(vx) Fz R0 (QSY1 + QSY2 Fx/FNOMIN + QSY3 |vx/LONGVL| + QSY4 (vx/LONGVL)^4) LMY

  where s(vx) = vx / vfloor(vx, VXLOW) is a smooth sign (see ``slip.slip_quantities``)
  that makes My viscous below VXLOW, so a vehicle at rest has My = 0 and no
  chatter. With QSY2..4 = 0 this is the seed paper's eq. (21),
  Mr = mu_r |Fz| r, with mu_r = QSY1 = 0.008 (in the 0.006-0.008 range usual
  for truck tires).

Choices beyond the book
-----------------------
* ``symmetric=True`` (default) zeroes the horizontal and vertical shifts
  PHX*, PVX*, PHY*, PVY*, RHX1, RHY*, RVY* and RBY3. The measured shifts
  (ply-steer, conicity, rolling resistance offset) give Fx != 0 at kappa = 0 and
  Fy != 0 at alpha = 0, so a vehicle placed at rest or rolling straight would
  not start in equilibrium and would drift sideways; the shifts are a few
  tenths of a percent of the load and are not the object of this study.
  The curvature asymmetries PEX4 and PEY3 are *not* shifts and are kept:
  Fx(0) = Fy(0) = 0 still holds exactly, but Fy(-alpha) != -Fy(alpha) at
  large slip (the formula says so).
* ``mu_scale`` multiplies LMUX and LMUY (road friction relative to the test
  surface). The slip stiffnesses Kx, Ky do not change (as in MF-Tyre), so
  peak and sliding forces scale linearly with mu_scale.
* Loads above FZMAX: the formula is evaluated at FZMAX and the forces scaled
  by Fz/FZMAX (linear extrapolation); beyond the fitted range PDX2 < 0 would
  otherwise drive mux towards zero. Fz <= 0 (wheel lifted) gives zero forces.
* kappa and alpha are held within the file's validity range [KPUMIN, KPUMAX],
  [ALPMIN, ALPMAX]: beyond it RCY1 > 1 makes Gyk change sign.

References: H. B. Pacejka, Tire and Vehicle Dynamics, 2nd ed., Butterworth-
Heinemann 2006, ch. 4.3.2; MSC Adams/Tire PAC2002 documentation; coefficients
of the 315/80R22.5 truck tire from Project Chrono
``data/vehicle/citybus/tire/CityBus_Pac02Tire.tir`` (repository
projectchrono/chrono), copied to ``tanksim/params/tire_citybus_pac02.toml``;
M. Biglarbegian & J. W. Zu, Vehicle System Dynamics 44(11), 2006, eq. (21).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

from ...errors import InputError, ParameterError
from ...params.model import DEFAULT_TIRE_FILE
from ...validation import require_positive
from .model import TireModel, tire_forces_kernel
from .slip import vfloor
from .specialise import specialise

if TYPE_CHECKING:  # pragma: no cover
    from ...params.model import TireParams

__all__ = [
    "DEFAULT_TIRE_FILE",
    "MagicFormulaCoefficients",
    "MagicFormulaTire",
    "magic_formula_kernel",
    "pac2002_force_kernel",
    "pack_coefficients",
]

_GROUPS = ("model", "dimension", "vertical", "longitudinal", "lateral", "rolling")


def _c(group: str, doc: str):
    """A coefficient field: its TOML group and meaning travel in the metadata."""
    return field(metadata={"group": group, "doc": doc})


@dataclass(frozen=True)
class MagicFormulaCoefficients:
    """PAC2002 coefficients of one tire, named as in the .tir file.

    Units are SI ([N], [m], [rad], [m/s]); coefficients without a unit are
    dimensionless. Construction validates every value (finite, and positive
    where the formula divides by it); use :meth:`from_toml` or :meth:`default`.
    """

    PROPERTY_FILE_FORMAT: str = _c("model", "tire property type, must be 'PAC2002'")
    TYRESIDE: str = _c("model", "side the tire was mounted on at the test bench")
    LONGVL: float = _c("model", "measurement speed, Vref of QSY3/QSY4 [m/s]")
    VXLOW: float = _c("model", "speed below which My is made viscous [m/s]")

    UNLOADED_RADIUS: float = _c("dimension", "free tire radius R0 [m]")
    WIDTH: float = _c("dimension", "nominal section width [m]")
    ASPECT_RATIO: float = _c("dimension", "nominal aspect ratio")
    RIM_RADIUS: float = _c("dimension", "nominal rim radius [m]")
    RIM_WIDTH: float = _c("dimension", "rim width [m]")

    FNOMIN: float = _c("vertical", "nominal wheel load Fz0 [N]")
    VERTICAL_STIFFNESS: float = _c("vertical", "tire vertical stiffness [N/m]")
    VERTICAL_DAMPING: float = _c("vertical", "tire vertical damping [N s/m]")
    FZMIN: float = _c("vertical", "minimum load of the fitted range [N]")
    FZMAX: float = _c("vertical", "maximum load of the fitted range [N]")
    LFZO: float = _c("vertical", "scale factor of nominal load")

    KPUMIN: float = _c("longitudinal", "minimum valid longitudinal slip")
    KPUMAX: float = _c("longitudinal", "maximum valid longitudinal slip")
    PCX1: float = _c("longitudinal", "shape factor Cfx")
    PDX1: float = _c("longitudinal", "friction Mux at Fznom")
    PDX2: float = _c("longitudinal", "variation of Mux with load")
    PEX1: float = _c("longitudinal", "curvature Efx at Fznom")
    PEX2: float = _c("longitudinal", "variation of Efx with load")
    PEX3: float = _c("longitudinal", "variation of Efx with load squared")
    PEX4: float = _c("longitudinal", "factor in Efx while driving")
    PKX1: float = _c("longitudinal", "slip stiffness Kfx/Fz at Fznom")
    PKX2: float = _c("longitudinal", "variation of Kfx/Fz with load")
    PKX3: float = _c("longitudinal", "exponent in Kfx/Fz with load")
    PHX1: float = _c("longitudinal", "horizontal shift Shx at Fznom")
    PHX2: float = _c("longitudinal", "variation of Shx with load")
    PVX1: float = _c("longitudinal", "vertical shift Svx/Fz at Fznom")
    PVX2: float = _c("longitudinal", "variation of Svx/Fz with load")
    RBX1: float = _c("longitudinal", "slope factor of combined Fx reduction")
    RBX2: float = _c("longitudinal", "variation of slope of Fx reduction with kappa")
    RCX1: float = _c("longitudinal", "shape factor of combined Fx reduction")
    RHX1: float = _c("longitudinal", "shift factor of combined Fx reduction")
    REX1: float = _c("longitudinal", "curvature factor of combined Fx")
    REX2: float = _c("longitudinal", "curvature factor of combined Fx with load")
    LCX: float = _c("longitudinal", "scale factor of Fx shape factor")
    LEX: float = _c("longitudinal", "scale factor of Fx curvature factor")
    LKX: float = _c("longitudinal", "scale factor of Fx slip stiffness")
    LHX: float = _c("longitudinal", "scale factor of Fx horizontal shift")
    LVX: float = _c("longitudinal", "scale factor of Fx vertical shift")
    LMUX: float = _c("longitudinal", "scale factor of Fx peak friction")
    LXAL: float = _c("longitudinal", "scale factor of alpha influence on Fx")

    ALPMIN: float = _c("lateral", "minimum valid slip angle [rad]")
    ALPMAX: float = _c("lateral", "maximum valid slip angle [rad]")
    PCY1: float = _c("lateral", "shape factor Cfy")
    PDY1: float = _c("lateral", "friction Muy at Fznom")
    PDY2: float = _c("lateral", "variation of Muy with load")
    PEY1: float = _c("lateral", "curvature Efy at Fznom")
    PEY2: float = _c("lateral", "variation of Efy with load")
    PEY3: float = _c("lateral", "asymmetry of Efy (sgn of slip angle)")
    PKY1: float = _c("lateral", "maximum of Kfy/Fznom (ISO sign)")
    PKY2: float = _c("lateral", "load at maximum Kfy, per Fznom")
    PHY1: float = _c("lateral", "horizontal shift Shy at Fznom [rad]")
    PHY2: float = _c("lateral", "variation of Shy with load [rad]")
    PVY1: float = _c("lateral", "vertical shift Svy/Fz at Fznom")
    PVY2: float = _c("lateral", "variation of Svy/Fz with load")
    RBY1: float = _c("lateral", "slope factor of combined Fy reduction")
    RBY2: float = _c("lateral", "variation of slope of Fy reduction with alpha")
    RBY3: float = _c("lateral", "alpha shift in slope of Fy reduction [rad]")
    RCY1: float = _c("lateral", "shape factor of combined Fy reduction")
    RHY1: float = _c("lateral", "shift factor of combined Fy reduction")
    RHY2: float = _c("lateral", "variation of that shift with load")
    RVY1: float = _c("lateral", "kappa-induced side force Svyk/(Muy Fz) at Fznom")
    RVY2: float = _c("lateral", "variation of Svyk/(Muy Fz) with load")
    RVY4: float = _c("lateral", "variation of Svyk/(Muy Fz) with alpha")
    RVY5: float = _c("lateral", "variation of Svyk/(Muy Fz) with kappa")
    RVY6: float = _c("lateral", "variation of Svyk/(Muy Fz) with atan(kappa)")
    REY1: float = _c("lateral", "curvature factor of combined Fy")
    REY2: float = _c("lateral", "curvature factor of combined Fy with load")
    LCY: float = _c("lateral", "scale factor of Fy shape factor")
    LEY: float = _c("lateral", "scale factor of Fy curvature factor")
    LKY: float = _c("lateral", "scale factor of cornering stiffness")
    LHY: float = _c("lateral", "scale factor of Fy horizontal shift")
    LVY: float = _c("lateral", "scale factor of Fy vertical shift")
    LMUY: float = _c("lateral", "scale factor of Fy peak friction")
    LYKA: float = _c("lateral", "scale factor of kappa influence on Fy")
    LVYKA: float = _c("lateral", "scale factor of kappa-induced Fy")

    QSY1: float = _c("rolling", "rolling resistance moment coefficient")
    QSY2: float = _c("rolling", "rolling resistance depending on Fx")
    QSY3: float = _c("rolling", "rolling resistance depending on speed")
    QSY4: float = _c("rolling", "rolling resistance depending on speed^4")
    LMY: float = _c("rolling", "scale factor of rolling resistance moment")

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            where = f"[{f.metadata['group']}] {f.name}"
            if f.type == "str":
                if not isinstance(value, str):
                    raise ParameterError(f"tire coefficient {where} must be a string, got {value!r}")
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ParameterError(f"tire coefficient {where} must be a number, got {value!r}")
            if not math.isfinite(value):
                raise ParameterError(f"tire coefficient {where} must be finite, got {value!r}")
            object.__setattr__(self, f.name, float(value))
        if self.PROPERTY_FILE_FORMAT.upper() != "PAC2002":
            raise ParameterError(
                f"tire coefficient [model] PROPERTY_FILE_FORMAT must be 'PAC2002', "
                f"got {self.PROPERTY_FILE_FORMAT!r}"
            )
        # Quantities the formula divides by, or whose sign it relies on.
        positive = ("LONGVL", "VXLOW", "UNLOADED_RADIUS", "FNOMIN", "LFZO", "FZMAX",
                    "PCX1", "LCX", "PCY1", "LCY", "PDX1", "PDY1", "LMUX", "LMUY", "PKY2")
        for name in positive:
            if not getattr(self, name) > 0.0:
                raise ParameterError(f"tire coefficient {self._where(name)} must be > 0, got {getattr(self, name)!r}")
        if not 0.0 <= self.FZMIN < self.FZMAX:
            raise ParameterError(f"tire coefficients [vertical] FZMIN, FZMAX need 0 <= FZMIN < FZMAX, "
                             f"got {self.FZMIN!r}, {self.FZMAX!r}")
        for lo, hi in (("KPUMIN", "KPUMAX"), ("ALPMIN", "ALPMAX")):
            if not getattr(self, lo) < 0.0 < getattr(self, hi):
                raise ParameterError(f"tire coefficients {self._where(lo)}, {hi} must bracket 0, "
                                 f"got {getattr(self, lo)!r}, {getattr(self, hi)!r}")
        # Friction must stay positive over the fitted load range (linear in dfz,
        # so the two ends suffice); otherwise Bx = Kx/(Cx Dx) changes sign.
        fz0 = self.FNOMIN * self.LFZO
        for fz in (self.FZMIN, self.FZMAX):
            dfz = (fz - fz0) / fz0
            for p1, p2 in (("PDX1", "PDX2"), ("PDY1", "PDY2")):
                mu = getattr(self, p1) + getattr(self, p2) * dfz
                if not mu > 0.0:
                    raise ParameterError(f"tire coefficients {self._where(p1)}, {p2} give friction "
                                     f"{mu:.4g} <= 0 at Fz = {fz:g} N")

    @classmethod
    def _where(cls, name: str) -> str:
        return f"[{cls.__dataclass_fields__[name].metadata['group']}] {name}"

    @classmethod
    def from_toml(cls, path: str | Path) -> MagicFormulaCoefficients:
        """Load and validate a coefficient file laid out like ``tire_citybus_pac02.toml``.

        Raises ParameterError (a ValueError) naming the file and the offending group/key for malformed
        TOML, unknown, missing or non-numeric keys and non-finite values.
        """
        path = Path(path)
        try:
            with path.open("rb") as fh:
                data = tomllib.load(fh)
        except tomllib.TOMLDecodeError as exc:
            raise ParameterError(f"{path}: malformed TOML: {exc}") from exc
        expected = {f.name: f.metadata["group"] for f in fields(cls)}
        values = {}
        for group, table in data.items():
            if group not in _GROUPS or not isinstance(table, dict):
                raise ParameterError(f"{path}: unknown group or key {group!r} (expected groups {_GROUPS})")
            for key, value in table.items():
                if expected.get(key) != group:
                    hint = f" (belongs in [{expected[key]}])" if key in expected else ""
                    raise ParameterError(f"{path}: unknown key [{group}] {key}{hint}")
                values[key] = value
        missing = [f"[{g}] {k}" for k, g in expected.items() if k not in values]
        if missing:
            raise ParameterError(f"{path}: missing tire coefficient(s) {', '.join(missing)}")
        try:
            return cls(**values)
        except ParameterError as exc:
            raise ParameterError(f"{path}: {exc}") from exc

    @classmethod
    def default(cls) -> MagicFormulaCoefficients:
        """The packaged 315/80R22.5 truck tire (Chrono ``CityBus_Pac02Tire.tir``)."""
        return cls.from_toml(DEFAULT_TIRE_FILE)


# ---------------------------------------------------------------------------
# Packed coefficient array: the kernel reads coefficients by these indices.
_PACKED_NAMES = (
    "FZ0P", "FNOMIN", "FZMAX", "R0", "LONGVL", "VXLOW",
    "KPUMIN", "KPUMAX", "ALPMIN", "ALPMAX",
    "PCX1", "PDX1", "PDX2", "PEX1", "PEX2", "PEX3", "PEX4", "PKX1", "PKX2", "PKX3",
    "PHX1", "PHX2", "PVX1", "PVX2", "RBX1", "RBX2", "RCX1", "RHX1", "REX1", "REX2",
    "LCX", "LEX", "LKX", "LHX", "LVX", "LMUX", "LXAL",
    "PCY1", "PDY1", "PDY2", "PEY1", "PEY2", "PEY3", "PKY1", "PKY2",
    "PHY1", "PHY2", "PVY1", "PVY2", "RBY1", "RBY2", "RBY3", "RCY1", "RHY1", "RHY2",
    "RVY1", "RVY2", "RVY4", "RVY5", "RVY6", "REY1", "REY2",
    "LCY", "LEY", "LKY", "LHY", "LVY", "LMUY", "LYKA", "LVYKA",
    "QSY1", "QSY2", "QSY3", "QSY4", "LMY",
)
(I_FZ0P, I_FNOMIN, I_FZMAX, I_R0, I_LONGVL, I_VXLOW,
 I_KPUMIN, I_KPUMAX, I_ALPMIN, I_ALPMAX,
 I_PCX1, I_PDX1, I_PDX2, I_PEX1, I_PEX2, I_PEX3, I_PEX4, I_PKX1, I_PKX2, I_PKX3,
 I_PHX1, I_PHX2, I_PVX1, I_PVX2, I_RBX1, I_RBX2, I_RCX1, I_RHX1, I_REX1, I_REX2,
 I_LCX, I_LEX, I_LKX, I_LHX, I_LVX, I_LMUX, I_LXAL,
 I_PCY1, I_PDY1, I_PDY2, I_PEY1, I_PEY2, I_PEY3, I_PKY1, I_PKY2,
 I_PHY1, I_PHY2, I_PVY1, I_PVY2, I_RBY1, I_RBY2, I_RBY3, I_RCY1, I_RHY1, I_RHY2,
 I_RVY1, I_RVY2, I_RVY4, I_RVY5, I_RVY6, I_REY1, I_REY2,
 I_LCY, I_LEY, I_LKY, I_LHY, I_LVY, I_LMUY, I_LYKA, I_LVYKA,
 I_QSY1, I_QSY2, I_QSY3, I_QSY4, I_LMY) = range(len(_PACKED_NAMES))

# Shifts zeroed by symmetric=True (see module docstring).
_SHIFT_NAMES = ("PHX1", "PHX2", "PVX1", "PVX2", "RHX1",
                "PHY1", "PHY2", "PVY1", "PVY2", "RBY3", "RHY1", "RHY2", "RVY1", "RVY2")


def pack_coefficients(c: MagicFormulaCoefficients, mu_scale: float = 1.0,
                      symmetric: bool = True) -> np.ndarray:
    """The float64 coefficient array of :func:`pac2002_force_kernel`.

    mu_scale multiplies LMUX and LMUY; symmetric zeroes the shift coefficients.
    """
    values = {name: getattr(c, name) for name in _PACKED_NAMES if hasattr(c, name)}
    values["FZ0P"] = c.FNOMIN * c.LFZO
    values["R0"] = c.UNLOADED_RADIUS
    values["LMUX"] = c.LMUX * mu_scale
    values["LMUY"] = c.LMUY * mu_scale
    if symmetric:
        for name in _SHIFT_NAMES:
            values[name] = 0.0
    return np.array([values[name] for name in _PACKED_NAMES], dtype=np.float64)


# ---------------------------------------------------------------------------
# Kernels. Each evaluates the equations of the module docstring.

@njit(cache=True, inline="always")
def _mf_sin(B, C, D, E, s):
    """D sin(C atan(B s - E (B s - atan(B s)))) and its derivative in s."""
    bs = B * s
    phi = bs - E * (bs - math.atan(bs))
    dphi = B - E * (B - B / (1.0 + bs * bs))
    theta = C * math.atan(phi)
    return D * math.sin(theta), D * math.cos(theta) * C / (1.0 + phi * phi) * dphi


@njit(cache=True, inline="always")
def _mf_cos(B, C, E, s):
    """cos(C atan(B s - E (B s - atan(B s)))): MF combined-slip weighting shape."""
    bs = B * s
    return math.cos(C * math.atan(bs - E * (bs - math.atan(bs))))


@njit(cache=True, inline="always")
def _sign(x):
    if x > 0.0:
        return 1.0
    if x < 0.0:
        return -1.0
    return 0.0


@njit(cache=True, inline="always")
def _pure_slip(Fz, slip, SH, C, mu, E_poly, E_sign, E_scale, K, SV):
    """The MF pure-slip curve shared by Fx0 and Fy0: F0 [N] and dF0/dslip at s = slip + SH, with
    D = mu Fz, E = min(E_poly (1 - E_sign sgn s) E_scale, 1), B = K / (C D), plus the shift SV [N]."""
    s = slip + SH
    D = mu * Fz
    E = min(E_poly * (1.0 - E_sign * _sign(s)) * E_scale, 1.0)
    B = K / (C * D)
    F, dF = _mf_sin(B, C, D, E, s)
    return F + SV, dF


@njit(cache=True, inline="always")
def _longitudinal_shape(p, Fz, dfz):
    """The pure longitudinal curve's constants at load Fz [N], load increment dfz (they depend on the
    load alone): shift SHx, Cx, mux, the curvature's polynomial, sign factor and scale, Kx [N], SVx [N]."""
    mux = (p[I_PDX1] + p[I_PDX2] * dfz) * p[I_LMUX]
    Kx = Fz * (p[I_PKX1] + p[I_PKX2] * dfz) * math.exp(p[I_PKX3] * dfz) * p[I_LKX]
    return ((p[I_PHX1] + p[I_PHX2] * dfz) * p[I_LHX], p[I_PCX1] * p[I_LCX], mux,
            p[I_PEX1] + p[I_PEX2] * dfz + p[I_PEX3] * dfz * dfz, p[I_PEX4], p[I_LEX], Kx,
            Fz * (p[I_PVX1] + p[I_PVX2] * dfz) * p[I_LVX] * p[I_LMUX])


@njit(cache=True, inline="always")
def _pure_longitudinal(p, Fz, dfz, kappa):
    """Fx0 [N], dFx0/dkappa [N] and mux at load Fz [N], load increment dfz, slip kappa."""
    SH, C, mux, E_poly, E_sign, E_scale, Kx, SV = _longitudinal_shape(p, Fz, dfz)
    F, dF = _pure_slip(Fz, kappa, SH, C, mux, E_poly, E_sign, E_scale, Kx, SV)
    return F, dF, mux


@njit(cache=True, inline="always")
def _pure_lateral(p, Fz, dfz, a):
    """Fy0 [N], dFy0/da [N/rad] and muy at ISO slip angle a = alpha_ISO [rad]."""
    muy = (p[I_PDY1] + p[I_PDY2] * dfz) * p[I_LMUY]
    Fz0p = p[I_FZ0P]
    Ky = p[I_PKY1] * Fz0p * math.sin(2.0 * math.atan(Fz / (p[I_PKY2] * Fz0p))) * p[I_LKY]
    F, dF = _pure_slip(Fz, a, (p[I_PHY1] + p[I_PHY2] * dfz) * p[I_LHY], p[I_PCY1] * p[I_LCY], muy,
                       p[I_PEY1] + p[I_PEY2] * dfz, p[I_PEY3], p[I_LEY], Ky,
                       Fz * (p[I_PVY1] + p[I_PVY2] * dfz) * p[I_LVY] * p[I_LMUY])
    return F, dF, muy


@njit(cache=True, inline="always")
def _load_state(p, Fz):
    """Load used in the formula (clamped to FZMAX), its dfz, and the extrapolation factor."""
    Fzc = min(Fz, p[I_FZMAX])
    return Fzc, (Fzc - p[I_FZ0P]) / p[I_FZ0P], Fz / Fzc


@njit(cache=True)
def pac2002_prepare(p, Fz, alpha, vx):
    """What :func:`pac2002_force_kernel` computes from the load, slip angle and speed alone (the pure
    lateral force, the side-slip weighting's constants, the rolling-resistance terms, the pure
    longitudinal curve's constants), for :func:`pac2002_forces_at` at any number of longitudinal
    slips (the wheel's spin solve)."""
    if Fz <= 0.0:
        return (Fz, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    Fzc, dfz, scale = _load_state(p, Fz)
    a = -min(max(alpha, p[I_ALPMIN]), p[I_ALPMAX])  # ISO slip angle of the data
    Fy0, _, muy = _pure_lateral(p, Fzc, dfz, a)
    Exa = min(p[I_REX1] + p[I_REX2] * dfz, 1.0)
    Byk = p[I_RBY1] * math.cos(math.atan(p[I_RBY2] * (a - p[I_RBY3]))) * p[I_LYKA]
    Eyk = min(p[I_REY1] + p[I_REY2] * dfz, 1.0)
    SHyk = p[I_RHY1] + p[I_RHY2] * dfz
    Gyk_den = _mf_cos(Byk, p[I_RCY1], Eyk, SHyk)
    DVyk = muy * Fzc * (p[I_RVY1] + p[I_RVY2] * dfz) * math.cos(math.atan(p[I_RVY4] * a))
    u = vx / p[I_LONGVL]
    s = vx / vfloor(vx, p[I_VXLOW])
    My_load = -s * Fz * p[I_R0]
    SHx, Cx, mux, Ex_poly, Ex_sign, Ex_scale, Kx, SVx = _longitudinal_shape(p, Fzc, dfz)
    return (Fz, Fzc, dfz, scale, a, Fy0, Exa, Byk, Eyk, SHyk, Gyk_den, DVyk, My_load,
            p[I_QSY3] * abs(u), p[I_QSY4] * u ** 4, SHx, Cx, mux, Ex_poly, Ex_sign, Ex_scale, Kx, SVx)


@njit(cache=True, inline="always")
def _longitudinal_at(p, q, k):
    """Fx [N] at the clamped slip k for the prepared state q (Fz > 0)."""
    Fzc, scale, a, Exa = q[1], q[3], q[4], q[6]
    Fx0, _ = _pure_slip(Fzc, k, q[15], q[16], q[17], q[18], q[19], q[20], q[21], q[22])

    # Combined slip: Fx reduced by side slip.
    Bxa = p[I_RBX1] * math.cos(math.atan(p[I_RBX2] * k)) * p[I_LXAL]
    Cxa = p[I_RCX1]
    SHxa = p[I_RHX1]
    Gxa = _mf_cos(Bxa, Cxa, Exa, a + SHxa) / _mf_cos(Bxa, Cxa, Exa, SHxa)
    return Gxa * Fx0 * scale


@njit(cache=True, inline="always")
def _lateral_at(p, q, k):
    """Fy [N] at the clamped slip k for the prepared state q (Fz > 0)."""
    scale, Fy0, Byk, Eyk, SHyk, Gyk_den, DVyk = q[3], q[5], q[7], q[8], q[9], q[10], q[11]
    # Combined slip: Fy reduced by longitudinal slip, plus kappa-induced side force.
    Gyk = _mf_cos(Byk, p[I_RCY1], Eyk, k + SHyk) / Gyk_den
    SVyk = DVyk * math.sin(p[I_RVY5] * math.atan(p[I_RVY6] * k)) * p[I_LVYKA]
    return (Gyk * Fy0 + SVyk) * scale


@njit(cache=True, inline="always")
def _rolling_moment(p, q, Fx):
    """My [N m] with the longitudinal force Fx [N]: viscous below VXLOW, so it vanishes at rest."""
    return q[12] * (p[I_QSY1] + p[I_QSY2] * Fx / p[I_FNOMIN] + q[13] + q[14]) * p[I_LMY]


@njit(cache=True)
def pac2002_forces_at(p, q, kappa):
    """Fx [N], Fy [N], My [N m] at slip ``kappa`` for ``q = pac2002_prepare(p, Fz, alpha, vx)``: the
    very operations of :func:`pac2002_force_kernel`, so the same numbers to the last bit."""
    if q[0] <= 0.0:
        return 0.0, 0.0, 0.0
    k = min(max(kappa, p[I_KPUMIN]), p[I_KPUMAX])
    Fx = _longitudinal_at(p, q, k)
    return Fx, _lateral_at(p, q, k), _rolling_moment(p, q, Fx)


@njit(cache=True)
def pac2002_longitudinal_at(p, q, kappa):
    """Fx [N], My [N m] of :func:`pac2002_forces_at`, without the side force (the spin solve needs
    only these until it has converged)."""
    if q[0] <= 0.0:
        return 0.0, 0.0
    Fx = _longitudinal_at(p, q, min(max(kappa, p[I_KPUMIN]), p[I_KPUMAX]))
    return Fx, _rolling_moment(p, q, Fx)


@njit(cache=True)
def pac2002_lateral_at(p, q, kappa):
    """Fy [N] of :func:`pac2002_forces_at` alone."""
    if q[0] <= 0.0:
        return 0.0
    return _lateral_at(p, q, min(max(kappa, p[I_KPUMIN]), p[I_KPUMAX]))


@njit(cache=True)
def pac2002_force_kernel(p, Fz, kappa, alpha, vx):
    """Fx [N], Fy [N], My [N m] of one wheel (tanksim conventions, see module docstring)."""
    return pac2002_forces_at(p, pac2002_prepare(p, Fz, alpha, vx), kappa)


@njit(cache=True)
def _pure_slip_one(p, Fz, kappa, alpha):
    """Pure-slip Fx0 [N], dFx0/dkappa [N], Fy0 [N], dFy0/dalpha [N/rad] (tanksim alpha)."""
    if Fz <= 0.0:
        return 0.0, 0.0, 0.0, 0.0
    Fzc, dfz, scale = _load_state(p, Fz)
    Fx0, dFx0, _ = _pure_longitudinal(p, Fzc, dfz, kappa)
    Fy0, dFy0, _ = _pure_lateral(p, Fzc, dfz, -alpha)
    return Fx0 * scale, dFx0 * scale, Fy0 * scale, -dFy0 * scale


magic_formula_kernel = specialise(tire_forces_kernel, pac2002_force_kernel)
"""``magic_formula_kernel(p, Fz, kappa, alpha, vx, out)``: Fx, Fy, My [N, N, N m] of n tires into
out (3, n); p from :func:`pack_coefficients` (the model's batch kernel, see :class:`TireModel`)."""


class MagicFormulaTire(TireModel):
    """Steady-state PAC2002 tire: forces of n tires per call (see module docstring).

    coefficients: the coefficient set (default: the 315/80R22.5 truck tire);
    mu_scale: road friction relative to the test surface, multiplies LMUX and
    LMUY; symmetric: zero the shift coefficients so Fx(kappa=0) = Fy(alpha=0) = 0.
    ``packed_coefficients`` with :func:`magic_formula_kernel` (n tires) or
    :func:`pac2002_force_kernel` (one tire) is the allocation-free path for a hot loop.
    """

    name = "pac2002"
    force_kernel = staticmethod(pac2002_force_kernel)
    prepare_kernel = staticmethod(pac2002_prepare)
    prepared_force_kernel = staticmethod(pac2002_forces_at)
    prepared_longitudinal_kernel = staticmethod(pac2002_longitudinal_at)
    prepared_lateral_kernel = staticmethod(pac2002_lateral_at)

    def __init__(self, coefficients: MagicFormulaCoefficients | None = None,
                 mu_scale: float = 1.0, symmetric: bool = True):
        if coefficients is None:
            coefficients = MagicFormulaCoefficients.default()
        mu_scale = require_positive("mu_scale", mu_scale, InputError)
        self.coefficients = coefficients
        self.symmetric = bool(symmetric)
        self.unloaded_radius_m: float = coefficients.UNLOADED_RADIUS
        super().__init__(pack_coefficients(coefficients, mu_scale, self.symmetric), mu_scale)

    @classmethod
    def from_params(cls, params: TireParams) -> MagicFormulaTire:
        """The tire of the coefficient file ``params.file`` on a road of friction ``params.mu_scale``."""
        try:
            coefficients = MagicFormulaCoefficients.from_toml(params.file)
        except (OSError, ValueError) as exc:
            raise ParameterError(f"tire.file = {params.file!r} is not allowed: must be a PAC2002 coefficient "
                                 f"file ({exc})") from None
        return cls(coefficients, mu_scale=params.mu_scale)

    @property
    def slip_range(self) -> tuple[float, float]:
        """The file's longitudinal slip validity range [KPUMIN, KPUMAX] [-]."""
        return (self.coefficients.KPUMIN, self.coefficients.KPUMAX)

    def longitudinal_slip_stiffness(self, Fz_N: float) -> float:
        """dFx/dkappa at kappa = 0, alpha = 0 [N] (analytic derivative of Fx0)."""
        Fz = self._check_load(Fz_N)
        return float(_pure_slip_one(self.packed_coefficients, Fz, 0.0, 0.0)[1])

    def cornering_stiffness(self, Fz_N: float) -> float:
        """dFy/dalpha at alpha = 0, kappa = 0 [N/rad], positive with tanksim's alpha.

        Equals -dFy/dalpha_ISO, the ISO-signed stiffness Ky of the data negated.
        """
        Fz = self._check_load(Fz_N)
        return float(_pure_slip_one(self.packed_coefficients, Fz, 0.0, 0.0)[3])

    def rolling_resistance_coefficient(self, Fz_N: float, vx_mps: float) -> float:
        """|My|/(Fz R0) at free rolling (kappa = alpha = 0) and speed vx [m/s] [-]."""
        Fz = self._check_load(Fz_N)
        _, _, My = self.forces(np.array([Fz]), np.zeros(1), np.zeros(1), np.array([float(vx_mps)]))
        return float(abs(My[0]) / (Fz * self.unloaded_radius_m))
