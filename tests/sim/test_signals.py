"""SIGTERM during a run (in this process): the run stops at the end of the step and keeps its result."""

import contextlib
import signal

import pytest

from tanksim.errors import RunTerminated, SimulationError, Terminated
from tanksim.plugins import hookimpl
from tanksim.sim.manoeuvre import Manoeuvre
from tanksim.sim.signals import terminate_on_sigterm
from tanksim.sim.simulation import Simulation, SimulationConfig


class SendSigterm:
    """Sends this process SIGTERM from inside the step at ``at_s``; hears how the run ends."""

    def __init__(self, at_s):
        self.at_s, self.sent_at, self.finished = at_s, None, None

    @hookimpl
    def tanksim_step_finished(self, run, time_s):
        if self.sent_at is None and time_s >= self.at_s:
            self.sent_at = time_s
            signal.raise_signal(signal.SIGTERM)

    @hookimpl
    def tanksim_run_finished(self, run, result, error):
        self.finished = (result, error)


def sim():
    return Simulation(SimulationConfig(backend="rigid", dt_s=2e-3, t_end_s=5.0,
                                       manoeuvre=Manoeuvre.straight_braking(5000.0, 0.1)))


@pytest.fixture
def previous_handler():
    """A Python SIGTERM handler in place before the run (so a failure cannot kill the test run)."""
    calls = []
    old = signal.signal(signal.SIGTERM, lambda signum, frame: calls.append(signum))
    yield calls
    signal.signal(signal.SIGTERM, old)


def test_run_stops_at_the_end_of_the_step_and_keeps_its_result(previous_handler):
    before = signal.getsignal(signal.SIGTERM)
    send = SendSigterm(0.3)
    with pytest.raises(RunTerminated, match="terminated by SIGTERM at the end of the step at t = 0.3") as exc:
        sim().run(observers=[send])
    err = exc.value
    assert isinstance(err, SimulationError) and err.time_s == pytest.approx(send.sent_at)
    m = err.result.metrics
    assert m["end_reason"] == "terminated" and m["final_time_s"] == pytest.approx(send.sent_at)
    assert m["steps"] == round(send.sent_at / 2e-3) + 1          # the step it arrived in was completed
    assert err.result.series["t_s"][-1] <= send.sent_at
    assert send.finished[1] is err and send.finished[0] is err.result
    # the handler of before the run is back, and got the signal once the run had ended
    assert signal.getsignal(signal.SIGTERM) is before
    assert previous_handler == [signal.SIGTERM]


def test_in_a_command_a_terminated_run_stops_the_command(previous_handler):
    """Under terminate_on_sigterm (the CLI): the run ends with RunTerminated; a further run of the
    same command does not start; outside a run SIGTERM raises Terminated at once."""
    with terminate_on_sigterm():
        with pytest.raises(RunTerminated):
            sim().run(observers=[SendSigterm(0.1)])
        with pytest.raises(Terminated, match="no further run started"):
            sim().run()
    with terminate_on_sigterm():
        with pytest.raises(Terminated, match="terminated by SIGTERM"):
            signal.raise_signal(signal.SIGTERM)
    assert previous_handler == []                 # the command's handler took the signals


class SwallowedSigterm(SendSigterm):
    """SIGTERM arriving inside a library call that swallows every exception (as rerun's logging
    calls do: a Python signal handler's exception raised there becomes a warning)."""

    @hookimpl
    def tanksim_step_finished(self, run, time_s):
        try:
            super().tanksim_step_finished(run, time_s)
        except Exception:  # noqa: BLE001 - the library's catch-all
            pass


def slosh(observer):
    from tanksim.fluid import LIQUID_PRESETS, TankGeometry
    from tanksim.fluid.rigid import RigidBackend
    from tanksim.plugins import make_plugin_manager
    from tanksim.slosh import PrescribedMotion, run_slosh

    backend = RigidBackend(TankGeometry(4.0, 1.52, 1.76), LIQUID_PRESETS["water"], 0.5)
    motion = PrescribedMotion([0.0, 10.0], [[-4.0, 0.0, 0.0], [-4.0, 0.0, 0.0]])
    return run_slosh(backend, motion, 10.0, 0.01, progress=False, pm=make_plugin_manager(), observers=[observer])


@pytest.mark.parametrize("command", [False, True], ids=["library", "command"])
def test_a_slosh_run_stops_at_the_end_of_the_step_even_when_the_signal_lands_in_a_catch_all(previous_handler,
                                                                                         command):
    """The slosh loop defers SIGTERM like the coupled run: a signal arriving inside a library's
    catch-all (which would swallow the exception raised there) still ends the run after that step,
    and the observers hear the end with the result up to it."""
    send = SwallowedSigterm(0.3)
    with terminate_on_sigterm() if command else contextlib.nullcontext():
        with pytest.raises(Terminated, match="terminated by SIGTERM"):
            slosh(send)
    result, error = send.finished
    assert isinstance(error, Terminated)
    assert result.t[-1] == pytest.approx(send.sent_at) and len(result.t) == round(send.sent_at / 0.01) + 1
    assert previous_handler == ([] if command else [signal.SIGTERM])


def test_the_command_exits_143_when_the_signal_was_swallowed_where_it_landed(previous_handler, monkeypatch, capsys):
    """A SIGTERM taken by the command's handler whose exception a library swallowed: the command
    runs to its end, then exits with the status of a terminated process, saying so."""
    from tanksim.cli import backends_cmd, main as cli

    def swallowing(args):
        try:
            signal.raise_signal(signal.SIGTERM)
        except Terminated:
            pass
        return 0

    monkeypatch.setattr(backends_cmd, "run", swallowing)
    assert cli.main(["backends"]) == cli.EXIT_TERMINATED
    err = capsys.readouterr().err
    assert err == "tanksim: terminated by SIGTERM; the command had run to its end\n"
    assert previous_handler == []
