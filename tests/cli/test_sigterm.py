"""SIGTERM to a running ``tanksim run`` or ``tanksim slosh``: it stops, writes the results and the
recording up to then, and exits with status 143 and a one-line message."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("tanksim_pendulum")
pytest.importorskip("tanksim_viz")

from tanksim.sim.results import RunResult  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
STARTUP_GUARD_S = 300.0   # only guards against a hang; the test never waits on a fixed time


# ``tanksim run`` as the entry point runs it, plus an observer that creates a file once the run has
# stepped past 1 s of simulated time (the sentinel the test waits for)
LAUNCHER = """
import pathlib, sys
from tanksim.plugins import get_plugin_manager, hookimpl

class Sentinel:
    @hookimpl
    def tanksim_step_finished(self, run, time_s):
        if time_s >= 1.0:
            pathlib.Path(sys.argv[1]).touch()

get_plugin_manager().register(Sentinel())
from tanksim.cli.main import main
sys.exit(main(sys.argv[2:]))
"""


def wait_for(proc: subprocess.Popen, sentinel: Path) -> None:
    deadline = time.monotonic() + STARTUP_GUARD_S
    while not sentinel.exists():
        if proc.poll() is not None:
            pytest.fail(f"tanksim ended before it was signalled: {proc.communicate()}")
        if time.monotonic() > deadline:
            proc.kill()
            pytest.fail("the run never reached t = 1 s")
        time.sleep(0.05)


def launch(tmp_path, argv) -> subprocess.Popen:
    """``tanksim argv`` in a subprocess of this checkout, returned once it has stepped past t = 1 s."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(ROOT), str(ROOT / "plugins" / "vof"), str(ROOT / "plugins" / "pendulum"), str(ROOT / "viz"),
         os.environ.get("PYTHONPATH", "")]))
    sentinel = tmp_path / "stepping"
    proc = subprocess.Popen([sys.executable, "-c", LAUNCHER, str(sentinel), *argv],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=tmp_path)
    wait_for(proc, sentinel)
    return proc


def test_sigterm_keeps_results_and_recording(tmp_path):
    out, rrd = tmp_path / "out", tmp_path / "out" / "x.rrd"
    proc = launch(tmp_path, ["run", "--backend", "pendulum", "--t-end", "600", "--dt", "0.002", "--out", str(out),
                             "--rrd", str(rrd), "--no-progress"])
    proc.send_signal(signal.SIGTERM)
    stdout, stderr = proc.communicate()
    assert proc.returncode == 143, stderr
    assert stderr.count("\n") == 1 and "Traceback" not in stderr
    assert stderr.startswith("tanksim: terminated by SIGTERM at the end of the step at t = ")
    assert str(out) in stderr and str(rrd) in stderr

    res = RunResult.load(out)
    m = json.loads((out / "metrics.json").read_text())
    assert m["end_reason"] == "terminated" and 1.0 <= m["final_time_s"] < 600.0
    assert res.error.startswith("RunTerminated: terminated by SIGTERM")
    t = res.series["t_s"]
    assert len(t) > 10 and t[-1] <= m["final_time_s"] and np.all(np.isfinite(res.series["speed_mps"]))
    assert json.loads((out / "config.json").read_text())["config"]["backend"] == "pendulum"

    pytest.importorskip("datafusion", reason="reading recordings back needs datafusion (rerun-sdk[catalog])")
    import pyarrow as pa
    from rerun.chunk import RrdReader
    from tanksim_viz import paths as P

    store = RrdReader(rrd).stream().collect()
    table = store.reader(index="sim_time", contents=P.SPEED).to_arrow_table()
    times = table.column("sim_time").cast(pa.int64()).to_numpy() * 1e-9
    assert times[-1] >= 0.98 and times[-1] <= m["final_time_s"] + 1e-9   # 50 frames per simulated second
    status = store.reader(index=None).to_arrow_table().column(f"{P.STATUS}:TextDocument:text").to_pylist()[0][0]
    assert "stopped early: RunTerminated" in status


def test_slosh_sigterm_writes_the_partial_series(tmp_path):
    accel, series, rrd = tmp_path / "brake.csv", tmp_path / "series.csv", tmp_path / "slosh.rrd"
    accel.write_text("t,ax,ay,az\n0,0,0,0\n0.5,-4.0,0,0\n600,-4.0,0,0\n")
    proc = launch(tmp_path, ["slosh", "--accel", str(accel), "--backend", "pendulum", "--dt", "0.001",
                             "--series", str(series), "--rrd", str(rrd), "--no-progress"])
    proc.send_signal(signal.SIGTERM)
    stdout, stderr = proc.communicate()
    assert proc.returncode == 143, stderr
    assert stderr.count("\n") == 1 and "Traceback" not in stderr
    assert stderr.startswith("tanksim: terminated by SIGTERM; results up to t = ")
    assert f"series in {series}" in stderr and f"recording in {rrd}" in stderr
    assert rrd.stat().st_size > 0

    with open(series) as fh:
        header = fh.readline().strip().split(",")
    data = np.loadtxt(series, delimiter=",", skiprows=1)
    assert header[:7] == ["t", "Fx", "Fy", "Fz", "Mx", "My", "Mz"]
    t = data[:, 0]
    assert t[0] == 0.0 and 1.0 <= t[-1] < 600.0 and np.all(np.diff(t) > 0)
    # the message names the last written step's time
    assert f"t = {t[-1]:.6g} s" in stderr
    # every written step is whole: time and loads finite throughout, each diagnostic from the step the
    # backend first reports it on (the pendulum's range_exceeded_s appears once the slosh has left the
    # model's range, after about 1.5 s of this braking: NaN before, by design)
    assert np.all(np.isfinite(data[:, :7]))
    for col in range(7, data.shape[1]):
        seen = np.isfinite(data[:, col])
        assert seen.any() and np.all(seen[np.argmax(seen):]), header[col]
