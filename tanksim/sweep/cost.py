"""A rough estimate of each run's wall time, to order runs on a cluster (never used for results).

The estimate is the simulated time times the backend's declared
:meth:`~tanksim.fluid.contract.FluidBackend.relative_cost` for the run's options (1 for a backend
that declares none, or one no plugin registers). Started longest first, a sweep's long runs (a
finer grid, a long settling time) do not end up alone at the end while the other workers idle.
"""

from __future__ import annotations


def simulated_time_s(config) -> float:
    """The time a run of ``config`` (a SimulationConfig) simulates at most [s]: ``t_end_s``, else ``max_time_s``."""
    return float(config.t_end_s if config.t_end_s is not None else config.max_time_s)


def run_costs(configs: dict, sim_s: dict | None = None, pm=None) -> dict:
    """key -> estimated cost of each run in ``configs`` (key -> SimulationConfig): its simulated time
    (``sim_s[key]`` if given, else :func:`simulated_time_s`) times its backend's relative cost."""
    from ..plugins import backend_registry

    registry = backend_registry(pm)
    costs = {}
    for key, cfg in configs.items():
        reg = registry.get(cfg.backend)
        per_s = float(reg.cls.relative_cost(dict(cfg.backend_options))) if reg is not None else 1.0
        t = sim_s[key] if sim_s is not None and key in sim_s else simulated_time_s(cfg)
        costs[key] = per_s * t
    return costs
