"""README figures of the vof validation, asserted with their stated precision.

README ('Validation and speed'): "volume conservation (< 1e-11), free slosh frequency vs
linear theory (-0.07 % on 64x28, ...), wall loads vs the liquid's momentum balance
(0.12 %)". The runs are those of test_vof_sloshing.py and test_vof_momentum_balance.py
(their helpers), which assert looser, issue-given bounds; here each figure must hold to the
precision it is printed with.
"""

from __future__ import annotations

from test_vof_momentum_balance import balance_errors, run_pulse
from test_vof_sloshing import free_slosh_period


def test_free_slosh_period_on_64x28_and_volume_are_the_readme_figures():
    """Period error -0.07 % (measured -0.068 %): within -0.08 .. -0.06 %; volume error < 1e-11
    (measured 1.3e-14); fractions stay in [0, 1]."""
    err, volume_error, fmin, fmax = free_slosh_period("64x28")
    print(f"64x28: period error {err:+.4%}, max volume error {volume_error:.1e}")
    assert -8e-4 < err < -6e-4
    assert volume_error < 1e-11
    assert fmin >= -1e-12 and fmax <= 1 + 1e-12


def test_wall_loads_match_the_momentum_balance_to_the_readme_figure():
    """0.12 % (measured 0.116 % max and 0.120 % rms of the x load, 0.120 % in z): both below
    0.15 % (the printed figure rounds to 0.1 or 0.2 beyond it)."""
    e = balance_errors(*run_pulse())
    (ex, scale_x, rms_x), (_, _, rms_z) = e[0], e[2]
    assert ex / scale_x < 1.5e-3 and rms_x < 1.5e-3
    assert rms_z < 1.5e-3
