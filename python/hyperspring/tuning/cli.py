"""The ``tune`` subcommand of the ``hyperspring`` command line (docs/tuning.md)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..interrupts import interrupted
from .spaces import SEARCH_SPACES
from ..evaluation.families import load_family
from ..shipped import resolve
from .report import comparison
from .tune import tune

EPILOG = """Objectives: training success rate (maximise), mean path length (minimise). Training scenes are the
family's scenes 0..N_TRAIN-1, test scenes 1000000..1000000+N_TEST-1, both at the family seed --seed.
Rerunning the same command resumes the study (the trials already finished are kept). Exit codes:
0 done, 2 usage or family-file error, 130 interrupted (rerun to resume)."""


def add_commands(sub) -> None:
    t = sub.add_parser("tune", help="tune a method's coefficients on a family with Optuna on Dask",
                       description="Search METHOD's coefficients (search spaces: docs/tuning.md) on the training "
                       "split of FAMILY.yaml in an Optuna study stored in --storage (SQLite in DIR by default), the "
                       "trials' scenes on Dask; evaluate the chosen and the paper's coefficients on the held-out "
                       "test split (and --cross families); write DIR/profile.yaml, DIR/tune.json, DIR/report.md.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    t.add_argument("family", metavar="FAMILY", help="family file, or a shipped family's name (doorway, families/doorway)")
    t.add_argument("--method", choices=list(SEARCH_SPACES), default="hyperelliptic", help="method to tune")
    t.add_argument("--trials", type=int, default=30, help="finished trials the study should hold (default 30)")
    t.add_argument("--n-train", type=int, default=100, help="training scenes per trial (default 100)")
    t.add_argument("--n-test", type=int, default=500, help="held-out test scenes (default 500)")
    t.add_argument("--seed", type=int, default=None, help="family seed for both splits and the sampler "
                   "(default: the file's)")
    t.add_argument("--mode", choices=("optimize", "closed_loop"), default="optimize", help="as for evaluate")
    t.add_argument("--storage", metavar="URL", default=None,
                   help="Optuna RDB storage URL (default sqlite:///DIR/study.db)")
    t.add_argument("--study", metavar="NAME", default=None, help="study name (default FAMILY-METHOD-MODE-seedS)")
    g = t.add_mutually_exclusive_group()
    g.add_argument("--workers", type=int, default=None, help="LocalCluster worker processes (default: one per core)")
    g.add_argument("--scheduler", metavar="ADDRESS", default=None, help="an existing Dask scheduler, tcp://HOST:8786")
    t.add_argument("--prune-fraction", type=float, default=0.3,
                   help="fraction of the training scenes after which a trial may be pruned (default 0.3)")
    t.add_argument("--cross", default="", metavar="F1.yaml,F2.yaml",
                   help="other families (files or shipped names) to evaluate the paper's and the tuned coefficients on")
    t.add_argument("--n-cross", type=int, default=None, help="scenes per --cross family (default: --n-test)")
    t.add_argument("--witness", action="store_true",
                   help="feasibility witnesses on the held-out splits (rates over feasible scenes too; slower)")
    t.add_argument("--evaluate-only", action="store_true", help="no new trials: choose, evaluate and report")
    t.add_argument("--out", metavar="DIR", default=None,
                   help="output folder (default: out/tune/<family>-<method>-<mode>)")
    t.add_argument("--no-progress", action="store_true", help="no per-trial lines on stderr")


def cmd_tune(args) -> int:
    # `kill PID` (SIGTERM) stops as Ctrl-C does (the command line's handler, hyperspring.interrupts):
    # the one line, trials in flight failed and re-enqueued, exit 130 within a second
    fam = load_family(resolve(args.family, "family"))
    cross = [resolve(c.strip(), "family") for c in args.cross.split(",") if c.strip()]
    if args.out is None:
        args.out = str(Path("out") / "tune" / f"{fam.name}-{args.method}-{args.mode}")
        print(f"hyperspring tune: {fam.name} -> {args.out}/", file=sys.stderr)
    try:
        s = tune(fam, method=args.method, trials=args.trials, n_train=args.n_train, n_test=args.n_test,
                 seed=fam.seed if args.seed is None else args.seed, storage=args.storage, study=args.study,
                 workers=args.workers, scheduler=args.scheduler, out=args.out, mode=args.mode,
                 prune_fraction=args.prune_fraction, cross=cross, n_cross=args.n_cross,
                 progress=not args.no_progress, evaluate_only=args.evaluate_only, witness=args.witness)
    except KeyboardInterrupt:
        if not interrupted():  # the Ctrl-C handler printed its own line
            print(f"\nhyperspring tune: interrupted; the finished trials are in the study, rerun the same command "
                  "to resume", file=sys.stderr)
        return 130

    print("\n".join(comparison(s)))
    print(f"\nprofile: {s['profile']}; report: {args.out}/report.md", file=sys.stderr)
    return 0


COMMANDS = {"tune": cmd_tune}
