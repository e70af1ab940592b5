"""The fluid-backend contract as check functions, and the pytest test class that runs them.

Every check takes the backend class and optional constructor ``options`` and raises
``AssertionError`` (or lets the backend's error through) when the backend breaks the
contract. Without ``options`` a check uses the class's ``contract_test_options()``
classmethod when it has one (keyword options that make the backend cheap enough for
these checks, e.g. a coarse grid), else none.

:func:`backend_contract_tests` turns the checks into a pytest test class for one backend;
see :mod:`tanksim.testing` for the one-line use.
"""

from __future__ import annotations

import math
import re
from typing import ClassVar

import numpy as np
import pytest

from ..errors import UnsupportedShapeError
from ..fluid import LIQUID_PRESETS, STANDARD_GRAVITY_MPS2, TankGeometry, TankMotion
from ..fluid.contract import has_baffles
from ..tank import CircularShape, EllipticShape, ModifiedOvalShape, PolygonShape, build_compartments
from ..tank.sections import CircularSection, EllipticSection, ModifiedOvalSection, PolygonSection

TANK = TankGeometry(4.0, 1.52, 1.76)
"""The paper's tank [m], the one every check uses (but :func:`check_every_shape`)."""


def contract_tanks() -> dict:
    """A tank of every builtin shape, and compartmented ones, by a short name (4 m long; sections of
    about the paper's size; the L-shaped polygon is non-convex; compartments with an empty one)."""
    l_section = PolygonSection([[-0.8, -0.9], [0.8, -0.9], [0.8, -0.2], [-0.2, -0.2], [-0.2, 0.9], [-0.8, 0.9]])
    return {
        "box": TANK,
        "circular": CircularShape(CircularSection(1.85), 4.0),
        "elliptic": EllipticShape(EllipticSection(2.0, 1.6), 4.0),
        "modified-oval": ModifiedOvalShape(ModifiedOvalSection(2.2, 1.5, 0.5), 4.0),
        "polygon": PolygonShape(l_section, 4.0),
        "box-compartments": TankGeometry(4.0, 1.52, 1.76, build_compartments(4.0, fills=[0.7, 0.0, 0.4])),
        "circular-baffles": CircularShape(CircularSection(1.85), 4.0,
                                          build_compartments(4.0, lengths_m=[1.5, 2.5], baffles_per_compartment=2,
                                                             baffle_open_area_ratio=0.3)),
    }


CONTRACT_TANK_NAMES = ("box", "circular", "elliptic", "modified-oval", "polygon", "box-compartments",
                       "circular-baffles")
"""The names of :func:`contract_tanks`, the parameters of the per-shape contract test."""
WATER = LIQUID_PRESETS["water"]
G = STANDARD_GRAVITY_MPS2
BAD_FILLS = ("below", "above", "nan")
"""The kinds of out-of-range fill ratio :func:`check_bad_fill_ratio_is_rejected` tries."""


def contract_options(cls, options: dict | None = None) -> dict:
    """``options`` if given, else the class's ``contract_test_options()`` (if any), else none."""
    if options is not None:
        return dict(options)
    hook = getattr(cls, "contract_test_options", None)
    return dict(hook()) if hook is not None else {}


def contract_fill(cls) -> float:
    """A fill ratio inside the backend's ``fill_range``: 45 % of the way from its low to its high end."""
    lo, hi, _, _ = cls.fill_range
    return lo + 0.45 * (hi - lo)


def make_backend(cls, fill: float | None = None, options: dict | None = None, **extra):
    """The backend ``cls`` in the contract tank, with water, at ``fill`` (default :func:`contract_fill`)."""
    return cls(TANK, WATER, contract_fill(cls) if fill is None else fill, **contract_options(cls, options), **extra)


def manoeuvre(n_steps: int = 60, dt_s: float = 0.01) -> list[TankMotion]:
    """Braking, then cornering with roll and yaw, then pitching: every motion component."""
    out = []
    for k in range(1, n_steps + 1):
        t = k * dt_s
        s = math.sin(2 * math.pi * t / (n_steps * dt_s))
        out.append(TankMotion(
            time_s=t,
            acceleration_mps2=[-4.0 * s, 2.5 * s * s, 0.3 * s],
            angular_velocity_radps=[0.05 * s, 0.02 * s, 0.2 * s],
            angular_acceleration_radps2=[0.3 * s, 0.1 * s, 0.5 * s],
            gravity_mps2=[-G * math.sin(0.02 * s), G * math.sin(0.03 * s), -G * math.cos(0.036 * s)],
        ))
    return out


def check_at_rest_loads_are_the_weight(cls, options: dict | None = None) -> None:
    """At rest the load is the weight of the frozen liquid, acting at its centre of mass, and
    that weight is rho * length * width * depth * g."""
    backend = make_backend(cls, options=options)
    loads = [backend.initialize(TankMotion.at_rest())]
    for k in range(3):
        loads.append(backend.advance(TankMotion.at_rest(time_s=0.01 * (k + 1)), 0.01))
    cargo = backend.frozen_cargo
    m = backend.liquid_mass_kg
    weight = np.array([0.0, 0.0, -m * G])
    expected_moment = np.cross(cargo.com_m, weight)
    scale = max(m * G, 1.0)
    for ld in loads:
        assert ld.force_N == pytest.approx(weight, rel=1e-9, abs=1e-9 * scale)
        assert ld.moment_Nm == pytest.approx(expected_moment, abs=1e-9 * scale * TANK.height_m)
    if m > 0:
        assert -loads[0].force_N[2] == pytest.approx(WATER.density_kgpm3 * TANK.length_m * TANK.width_m
                                                     * TANK.fill_depth_m(backend.fill_ratio) * G, rel=1e-9)


def check_loads_finite_and_reproducible(cls, options: dict | None = None) -> None:
    """Two fresh backends under the same manoeuvre give finite and bit-identical loads."""
    runs = []
    for _ in range(2):
        backend = make_backend(cls, options=options)
        backend.initialize(TankMotion.at_rest())
        series = [backend.advance(m, 0.01) for m in manoeuvre()]
        runs.append(np.array([np.concatenate([ld.force_N, ld.moment_Nm]) for ld in series]))
    assert np.all(np.isfinite(runs[0]))
    assert np.array_equal(runs[0], runs[1])


def check_free_surface_is_a_valid_mesh(cls, options: dict | None = None) -> None:
    """The free surface, at rest and after a manoeuvre, is a finite triangle mesh inside the
    tank (non-empty when there is liquid)."""
    backend = make_backend(cls, options=options)
    backend.initialize(TankMotion.at_rest())
    meshes = [backend.free_surface()]
    for m in manoeuvre(30):
        backend.advance(m, 0.01)
    meshes.append(backend.free_surface())
    half = 0.5 * np.array([TANK.length_m, TANK.width_m, TANK.height_m])
    for vertices, faces in meshes:
        vertices = np.asarray(vertices)
        faces = np.asarray(faces)
        assert vertices.ndim == 2 and vertices.shape[1] == 3
        assert faces.ndim == 2 and faces.shape[1] == 3
        assert np.issubdtype(faces.dtype, np.integer)
        assert np.all(np.isfinite(vertices))
        assert np.all(np.abs(vertices) <= half * (1 + 1e-9))
        if faces.size:
            assert faces.min() >= 0 and faces.max() < len(vertices)
        if backend.liquid_mass_kg > 0:
            assert len(faces) > 0


def check_diagnostics_are_scalars(cls, options: dict | None = None) -> None:
    """``diagnostics()`` holds finite scalars, among them the liquid mass."""
    backend = make_backend(cls, options=options)
    backend.initialize(TankMotion.at_rest())
    diag = backend.diagnostics()
    assert diag["liquid_mass_kg"] == pytest.approx(backend.liquid_mass_kg)
    assert all(math.isfinite(float(v)) for v in diag.values())


def check_bad_fill_ratio_is_rejected(cls, where: str, options: dict | None = None) -> None:
    """A fill ratio outside the ``fill_range`` (``where``: one of :data:`BAD_FILLS`) raises a ValueError
    naming fill_ratio."""
    lo, hi, _, _ = cls.fill_range
    fill = {"below": lo - 0.1, "above": hi + 0.1, "nan": float("nan")}[where]
    with pytest.raises(ValueError, match="fill_ratio"):
        cls(TANK, WATER, fill, **contract_options(cls, options))


def check_open_fill_bounds_are_rejected(cls, options: dict | None = None) -> None:
    """An open end of the ``fill_range`` is itself rejected."""
    lo, hi, lo_open, hi_open = cls.fill_range
    for bound, is_open in ((lo, lo_open), (hi, hi_open)):
        if is_open:
            with pytest.raises(ValueError, match="fill_ratio"):
                cls(TANK, WATER, bound, **contract_options(cls, options))


def check_unknown_option_is_rejected(cls, options: dict | None = None) -> None:
    """An option the backend does not know raises a ValueError naming it."""
    with pytest.raises(ValueError, match="no_such_option"):
        make_backend(cls, options=options, no_such_option=1)


def check_slow_deceleration_loads_follow_the_frozen_liquid(cls, options: dict | None = None) -> None:
    """Under a slow, smooth deceleration (cosine ramp to 2 m/s^2 over 10 s, several slosh
    periods) the liquid stays quasi-static, so every backend's load follows the frozen
    liquid's m (g - a): F_x within 5 % of m a_max (the sloshing lag is of order
    (pi / (omega_1 T))^2 ~ 2 % of the sloshing mass's share; measured: pendulum 1.6 %, vof
    on its contract grid 1.6 %, rigid 0) and F_z within 1 % of m g (measured < 0.1 %). A
    backend that ignored the motion would be off by at least half of m a_max."""
    b = make_backend(cls, options=options)
    m = b.liquid_mass_kg
    b.initialize(TankMotion.at_rest())
    T, a_max, dt = 10.0, 2.0, 0.01
    worst_x = worst_z = 0.0
    for k in range(1, int(T / dt) + 1):
        t = k * dt
        ax = -0.5 * a_max * (1.0 - math.cos(math.pi * t / T))
        loads = b.advance(TankMotion(time_s=t, acceleration_mps2=[ax, 0.0, 0.0]), dt)
        if t >= 0.5 * T:
            worst_x = max(worst_x, abs(loads.force_N[0] - (-m * ax)))
            worst_z = max(worst_z, abs(loads.force_N[2] - (-m * G)))
    if m == 0.0:
        assert worst_x == 0.0 and worst_z == 0.0
        return
    assert worst_x < 0.05 * m * a_max, (worst_x, m * a_max)
    assert worst_z < 0.01 * m * G, (worst_z, m * G)


def check_relative_cost_is_a_positive_number(cls, options: dict | None = None) -> None:
    """``relative_cost`` (the cluster's run order) is a finite number > 0 for the contract options."""
    cost = cls.relative_cost(contract_options(cls, options))
    assert isinstance(cost, (int, float)) and math.isfinite(cost) and cost > 0.0, cost


def check_every_shape(cls, tank_name: str, options: dict | None = None) -> None:
    """In the contract tank ``tank_name`` (:func:`contract_tanks`): a backend that does not model its
    shape or compartments refuses it with UnsupportedShapeError; one that does has the shape's frozen
    cargo, its weight at that cargo's centre at rest, finite loads under the manoeuvre and a free
    surface inside the tank's bounding box."""
    tank = contract_tanks()[tank_name]
    fill = contract_fill(cls)
    supported = (cls.supports_shape(tank.name)
                 and (not tank.is_compartmented or getattr(cls, "supports_compartments", False))
                 and (not has_baffles(tank) or getattr(cls, "supports_baffles", False)))
    if not supported:
        with pytest.raises(UnsupportedShapeError, match="not supported by backend"):
            cls(tank, WATER, fill, **contract_options(cls, options))
        return
    backend = cls(tank, WATER, fill, **contract_options(cls, options))
    loads = backend.initialize(TankMotion.at_rest())
    cargo, shape_cargo = backend.frozen_cargo, tank.frozen_cargo(WATER.density_kgpm3, backend.fill_ratio)
    m = backend.liquid_mass_kg
    if m > 0:
        assert m == pytest.approx(shape_cargo.mass_kg, rel=1e-12)
        assert cargo.com_m == pytest.approx(shape_cargo.com_m, abs=1e-12)
        assert cargo.inertia_kgm2 == pytest.approx(shape_cargo.inertia_kgm2, rel=1e-12, abs=1e-9)
    scale = max(m * G, 1.0)
    assert loads.force_N == pytest.approx([0.0, 0.0, -m * G], abs=1e-9 * scale)
    assert loads.moment_Nm == pytest.approx(np.cross(cargo.com_m, [0.0, 0.0, -m * G]), abs=1e-9 * scale)
    series = [backend.advance(motion, 0.01) for motion in manoeuvre(20)]
    assert all(np.all(np.isfinite(ld.force_N)) and np.all(np.isfinite(ld.moment_Nm)) for ld in series)
    vertices, faces = (np.asarray(a) for a in backend.free_surface())
    lo, hi = tank.bounds_m
    tol = 1e-9 * float(np.max(hi - lo))
    assert np.all(vertices >= lo - tol) and np.all(vertices <= hi + tol)
    if faces.size:
        assert faces.min() >= 0 and faces.max() < len(vertices)


def _contract_test(check):
    """A test method running ``check`` on the class's backend (named and documented after it)."""
    def test(self):
        check(self.backend_cls, self.backend_options)

    test.__name__ = test.__qualname__ = "test_" + check.__name__.removeprefix("check_")
    test.__doc__ = check.__doc__
    return test


class BackendContract:
    """The contract checks as pytest tests for the backend class ``backend_cls`` (built with
    ``backend_options``, or its ``contract_test_options()`` when None). Not collected itself
    (no ``Test`` prefix): make a subclass with :func:`backend_contract_tests`, or subclass it
    in a ``Test...`` class and set ``backend_cls``."""

    backend_cls: ClassVar[type]
    backend_options: ClassVar[dict | None] = None

    test_at_rest_loads_are_the_weight = _contract_test(check_at_rest_loads_are_the_weight)
    test_loads_finite_and_reproducible = _contract_test(check_loads_finite_and_reproducible)
    test_free_surface_is_a_valid_mesh = _contract_test(check_free_surface_is_a_valid_mesh)
    test_diagnostics_are_scalars = _contract_test(check_diagnostics_are_scalars)

    @pytest.mark.parametrize("where", BAD_FILLS)
    def test_bad_fill_ratio_is_rejected(self, where):
        check_bad_fill_ratio_is_rejected(self.backend_cls, where, self.backend_options)

    test_open_fill_bounds_are_rejected = _contract_test(check_open_fill_bounds_are_rejected)
    test_unknown_option_is_rejected = _contract_test(check_unknown_option_is_rejected)
    test_slow_deceleration_loads_follow_the_frozen_liquid = _contract_test(
        check_slow_deceleration_loads_follow_the_frozen_liquid)
    test_relative_cost_is_a_positive_number = _contract_test(check_relative_cost_is_a_positive_number)

    @pytest.mark.parametrize("tank_name", CONTRACT_TANK_NAMES)
    def test_every_shape(self, tank_name):
        check_every_shape(self.backend_cls, tank_name, self.backend_options)


def backend_contract_tests(backend_cls: type, options: dict | None = None, name: str | None = None) -> type:
    """A pytest test class running every contract check on ``backend_cls``.

    Bind it to a ``Test...`` name at module level of a test file, e.g.
    ``TestMyBackend = backend_contract_tests(MyBackend)``. ``options``: constructor
    keyword options for the checks (default: the class's ``contract_test_options()``, if
    any); ``name``: the class's ``__name__`` (default ``Test<class name>Contract``).
    """
    if not isinstance(backend_cls, type):
        raise TypeError(f"backend_contract_tests needs a backend class, got {backend_cls!r}")
    name = name or f"Test{backend_cls.__name__}Contract"
    return type(name, (BackendContract,), {"backend_cls": backend_cls,
                                           "backend_options": None if options is None else dict(options),
                                           "__doc__": f"The fluid-backend contract for {backend_cls.__qualname__}."})


def contract_class_name(backend_name: str) -> str:
    """A ``Test...`` identifier for the contract tests of the backend registered as ``backend_name``."""
    return "TestContract_" + re.sub(r"\W", "_", backend_name)
