"""``tanksim rollover``: the tanker stability study (static rollover thresholds by tank shape, fill and
liquid model), written into one folder (see :mod:`tanksim.stability`)."""

from __future__ import annotations


def add_parser(sub):
    p = sub.add_parser("rollover", help="the tanker stability study: rollover thresholds by shape, fill and liquid",
                       description="Tilt-table and ramp-steer rollover thresholds of the paper's tractor-semitrailer "
                                   "and of tanker-5axle with box, circular, elliptic and modified-oval tanks of equal "
                                   "volume, for rigid cargo, the quasi-static load shift and sloshing liquid, and "
                                   "tanker-5axle braking with an open tank, compartments and baffles (vof); writes "
                                   "REPORT.md, figures, data and every run into one folder.")
    p.add_argument("--out", metavar="DIR", default="rollover-report", help="output folder (default ./rollover-report)")
    p.add_argument("--backends", metavar="A,B,...", default=None,
                   help="liquid models to compare (default rigid,quasi-static,pendulum,vof, those installed; rigid is "
                        "always run; vof runs the tilt tables and the single lane change of the full study)")
    p.add_argument("--quick", action="store_true", help="reduced form: a few cases (the CI run)")
    p.add_argument("--no-record", action="store_true", help="no 3-D recordings")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=0, metavar="N",
                       help="run the cases on N local Dask worker processes (default 0: one after the other)")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="run the cases on an existing Dask cluster (recordings are written by the workers: use "
                            "a shared folder or --no-record)")
    p.add_argument("--debug", action="store_true", help="show tracebacks")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..output_paths import check_writable_dir
    from ..stability.runner import run_rollover

    check_writable_dir(args.out, "--out")
    backends = args.backends.split(",") if args.backends is not None else None
    report = run_rollover(args.out, backends=backends, quick=args.quick, workers=args.workers,
                          scheduler=args.scheduler, record=not args.no_record)
    print(f"report: {report}")
    return 0
