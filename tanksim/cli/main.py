"""``tanksim`` command line: one subcommand module per command.

Each subcommand module has ``add_parser(subparsers)`` and ``run(args) -> int``.
Errors exit non-zero with a one-line message, no traceback: 2 for an error, 130 for Ctrl-C,
143 for SIGTERM (a run then stops at the end of its step and its results are written first,
see :mod:`tanksim.sim.signals`).
"""

from __future__ import annotations

import argparse
import importlib
import sys

SUBCOMMANDS = ("run", "backends", "slosh", "paper", "rollover", "sweep")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="tanksim", description="Road-tanker braking and slosh simulation")
    sub = parser.add_subparsers(dest="command", required=True)
    for name in SUBCOMMANDS:
        try:
            module = importlib.import_module(f"tanksim.cli.{name}_cmd")
        except ModuleNotFoundError as exc:
            if exc.name == f"tanksim.cli.{name}_cmd":
                continue  # command not built yet
            raise
        module.add_parser(sub)
    return parser


EXIT_TERMINATED = 128 + 15   # the shell's status for SIGTERM


def main(argv: list[str] | None = None) -> int:
    from ..errors import Terminated
    from ..sim.signals import terminate_on_sigterm

    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        with terminate_on_sigterm() as request:
            code = int(args.func(args) or 0)
            if request is not None and request.requested:
                # the signal's exception was swallowed where it landed (a library's catch-all): the
                # command went on to its end, but the caller asked it to stop and hears so
                raise Terminated(f"terminated by {request.signal_name}; the command had run to its end")
            return code
    except Terminated as exc:
        print(f"tanksim: {exc}", file=sys.stderr)
        return EXIT_TERMINATED
    except KeyboardInterrupt:
        print("tanksim: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # one line, no traceback
        if getattr(args, "debug", False):
            raise
        print(f"tanksim: error: {error_line(exc, hasattr(args, 'debug'))}", file=sys.stderr)
        return 2


def error_line(exc: BaseException, has_debug: bool) -> str:
    """The one-line message of an error: its text for the errors a user can cause (bad input, files,
    unknown names, a failed run); for anything else, an internal error, its type too and how to see
    the traceback."""
    from ..errors import TanksimError

    text = str(exc) or type(exc).__name__
    if isinstance(exc, (TanksimError, ValueError, OSError, LookupError)):
        return text
    return (f"internal error ({type(exc).__name__}: {text})"
            + ("; rerun with --debug for the traceback" if has_debug else ""))


if __name__ == "__main__":
    sys.exit(main())
