"""``tanksim rollover``: tanks of equal volume, the plan, findings computed from the runs (a changed input
changes the verdict), and the quick form writing every file its report links to."""

import json
import re
from pathlib import Path

import pytest

from tanksim.cli.main import main
from tanksim.params import VehicleParams
from tanksim.stability import analysis as A
from tanksim.stability.cases import SHAPES, StabilityCase, tank_overrides
from tanksim.stability.plan import build_plan
from tanksim.stability.report import write_report
from tanksim.tank import tank_from_params


@pytest.mark.parametrize("vehicle", ["semitrailer", "tanker-5axle"])
def test_every_shape_has_the_boxs_volume_and_length(vehicle):
    box = VehicleParams.load(vehicle=vehicle)
    ref = tank_from_params(box.tank)
    for shape in SHAPES:
        tank = tank_from_params(box.replace(tank=tank_overrides(box, shape)).tank)
        assert tank.name == shape
        assert tank.volume_m3 == pytest.approx(ref.volume_m3, rel=1e-10) and tank.length_m == ref.length_m


def test_the_plan_runs_what_each_backend_takes():
    plan = build_plan(("rigid", "quasi-static", "pendulum"), supports=lambda b, s, f: not (b == "pendulum" and f >= 1))
    srt = plan["srt"]
    assert {c.shape for c in srt} == set(SHAPES) and {c.vehicle for c in srt} == {"semitrailer", "tanker-5axle"}
    assert not any(c.backend == "pendulum" and c.fill_ratio == 1.0 for c in srt)
    assert any(c.backend == "quasi-static" and c.fill_ratio == 1.0 for c in srt)
    # the constant payload: fill times density is the design load's at every fill
    rho = {c.fill_ratio * c.density_kgpm3 for c in plan["payload"]}
    assert max(rho) == pytest.approx(min(rho), rel=1e-12)
    assert {c.manoeuvre for c in plan["ramp"]} == {"ramp-steer", "tilt-table"}


def test_a_flow_backend_runs_the_tilt_tables_and_the_lane_change_of_the_full_study():
    backends = ("rigid", "pendulum", "vof")
    full = build_plan(backends, flow_backends=("vof",))
    with_flow = {study for study, cases in full.items() if any(c.backend == "vof" for c in cases)}
    assert with_flow == {"srt", "lane"}
    assert len([c for c in full["srt"] if c.backend == "vof"]) == len([c for c in full["srt"] if c.backend == "pendulum"])
    assert all(any(c.backend == "pendulum" for c in full[s]) for s in ("payload", "ramp", "severity", "dlc", "turn"))
    quick = build_plan(backends, quick=True, flow_backends=("vof",))
    assert not any(c.backend == "vof" for cases in quick.values() for c in cases)
    # without the capability named, every study runs every backend it is given
    assert any(c.backend == "vof" for c in build_plan(backends)["severity"])


def fake(srt):
    """metrics and cases for (vehicle, shape, fill, backend) -> srt_g."""
    cases, metrics = [], {}
    for (veh, shape, fill, backend), v in srt.items():
        c = StabilityCase(veh, shape, fill, backend)
        cases.append(c)
        metrics[c.key] = {"srt_g": v, "rollover": True}
    return cases, metrics


def test_findings_follow_the_runs(tmp_path):
    runs = {("semitrailer", "box", 0.5, "rigid"): 0.40, ("semitrailer", "box", 0.5, "quasi-static"): 0.385,
            ("semitrailer", "box", 0.5, "pendulum"): 0.387, ("semitrailer", "box", 1.0, "rigid"): 0.337,
            ("semitrailer", "box", 1.0, "quasi-static"): 0.337}
    cases, metrics = fake(runs)
    curves = A.srt_curves(metrics, cases)
    assert A.quasi_static_agreement(curves, "pendulum")[0] == pytest.approx(0.387 / 0.385 - 1)
    assert A.worst_fill(curves, "semitrailer", "box", "pendulum")[:2] == (0.5, pytest.approx(0.013))
    text = write_report(tmp_path, metrics, {"srt": cases}, ("rigid", "quasi-static", "pendulum"), {}, 1.0).read_text()
    assert "**agree** (within 5 %)" in text and "quasi-static and rigid within 0.000 % (**agree**)" in text
    # change an input: the sloshing liquid 10 % off the quasi-static one, a full tank off the rigid one
    runs[("semitrailer", "box", 0.5, "pendulum")] = 0.35
    runs[("semitrailer", "box", 1.0, "quasi-static")] = 0.34
    cases, metrics = fake(runs)
    text = write_report(tmp_path, metrics, {"srt": cases}, ("rigid", "quasi-static", "pendulum"), {}, 1.0).read_text()
    assert "**disagree** (more than 5 %)" in text and "(**disagree**)" in text


@pytest.mark.slow
def test_quick_study_writes_every_linked_file_and_its_findings(tmp_path):
    out = tmp_path / "rollover"
    assert main(["rollover", "--quick", "--out", str(out)]) == 0
    text = (out / "REPORT.md").read_text()
    links = set(re.findall(r"\]\(([^)]+)\)", text)) | set(re.findall(r"`((?:data|figures)/[^`]+)`", text))
    assert links and all((out / p).is_file() for p in links)
    # 25 runs of studies 1-5, 4 of the compartments-and-baffles study (3 tanks on vof, the rigid cargo)
    assert (out / "metrics.csv").is_file() and len(list((out / "runs").iterdir())) == 29
    # the new files: the trailer's trace in both lane changes, study 6's figure, three recordings
    assert {"figures/double_lane_change.png", "data/double_lane_change.csv", "figures/compartments_flx.png",
            "data/compartments_flx.csv"} <= links
    assert len([p for p in links if p.startswith("recordings/") and p.endswith(".rrd")]) == 3
    assert "x_trailer_axle_m" in (out / "data" / "lane_change.csv").read_text().splitlines()[0]
    assert "Compartments and baffles" in text and "(rolling)" in text and "The trailer's last axle leaves" in text
    # with every wheel rolling the brake torque sets the stop: the tanks' stops and the rigid cargo's agree
    # within 3 % (the tractor's stop differs from the mass centre's by m_liquid / m_total times the liquid's
    # shift, at most 0.51 x L / 4 = 1.5 m of 72 m = 2.1 %; measured 1.9 %)
    stops = [json.loads((d / "metrics.json").read_text())["stop_distance_m"] for d in (out / "runs").iterdir()
             if d.name.startswith("brake-") and not d.name.startswith("brake-in-turn")]
    assert len(stops) == 4 and max(stops) / min(stops) - 1 < 0.03
    # the findings the quick form computes: the liquid lowers the threshold, the quasi-static comparison,
    # the full tank
    assert "Where the pendulum liquid costs the most threshold" in text
    assert "**pendulum vs the quasi-static load shift**" in text and "A full tank" in text
    assert "Single lane change" in text and "Rearward amplification" in text and "severity until rollover" in text
    assert "highest speed without rollover" in text and "Braking in a turn" in text and "did not finish" not in text
    assert not any(Path(p).is_absolute() for p in links)


def test_ladders_find_the_first_rollover():
    cases = [StabilityCase("tanker-5axle", "box", 0.5, b, manoeuvre="lane-change", amplitude_g=a)
             for b in ("rigid", "pendulum") for a in (0.3, 0.4, 0.5, 0.6)]
    rolled = {("rigid", 0.6), ("pendulum", 0.5), ("pendulum", 0.6)}
    metrics = {c.key: {"rollover": (c.backend, c.amplitude_g) in rolled, "max_ltr": 0.5} for c in cases}
    ladder = A.threshold_of(metrics, cases, lambda c: c.amplitude_g)
    assert ladder[("box", 0.5, "rigid")] == (0.5, 0.6) and ladder[("box", 0.5, "pendulum")] == (0.4, 0.5)
    from tanksim.stability.report_lanes import _compare_text
    assert "in 1 of 1 comparisons" in _compare_text(ladder, "g", "amplitude")
    metrics[cases[6].key]["rollover"] = False                  # the liquid no longer rolls at 0.5 g
    assert "in 0 of 1 comparisons" in _compare_text(A.threshold_of(metrics, cases, lambda c: c.amplitude_g),
                                                    "g", "amplitude")


def test_recordings_of_representative_runs_or_the_reason_for_none():
    from tanksim.plugins import get_plugin_manager
    from tanksim.stability.runner import _recordings, record_keys
    plan = build_plan(("rigid", "quasi-static", "pendulum"), quick=True, braking_backend="vof")
    keys = record_keys(plan, ("rigid", "quasi-static", "pendulum"))
    assert keys == ["lane-change-0.15g-24.4mps-tanker-5axle-box-fill0.500-pendulum",
                    "tilt-table-semitrailer-box-fill0.500-pendulum",
                    "brake-open-4000Nm-tanker-5axle-box-fill0.500-vof-grid24x8"]
    assert record_keys(build_plan(("rigid",), quick=True), ("rigid",))[0].endswith("-rigid")   # no liquid: rigid
    assert _recordings(plan, ("rigid",), get_plugin_manager(), False) == ({}, "recordings were switched off "
                                                                               "(--no-record)")
