"""The ``evaluate`` and ``report`` subcommands of the ``hyperspring`` command line."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Union

from .families import Family, family_with_maps, load_family, parse_family
from .harness import METHODS, MODES, OPTIONAL_METHODS, evaluate
from .maps_kinds import find_map_files
from .seeds import ROLES
from .sensing import DEFAULT_SENSING
from ..profile import load_profile
from ..shipped import resolve
from .report import success_table, report
from .._optional import optional_module
from ..interrupts import interrupted

EPILOG = """family files: docs/evaluation.md (format hyperspring-family/1). Exit codes: 0 done,
2 usage or family-file error (the message names the file and the key)."""


def add_commands(sub) -> None:
    """Register ``evaluate`` and ``report`` on the main parser's subparsers."""
    e = sub.add_parser("evaluate", help="run a scene family with several methods on Dask",
                       description="Run scenes 0..N-1 of FAMILY.yaml with each method (the optimiser alone, "
                       "certified, or the closed loop) on a Dask LocalCluster (or --scheduler); write "
                       "DIR/results.parquet and DIR/summary.json. A rerun with the same settings resumes.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    e.add_argument("family", metavar="FAMILY", help="family file, or a shipped family's name (doorway)")
    e.add_argument("--methods", default=",".join(METHODS),
                   help=f"comma-separated from {', '.join(METHODS + OPTIONAL_METHODS)} (default: {','.join(METHODS)})")
    e.add_argument("--n", type=int, default=100, help="number of scenes (default 100)")
    e.add_argument("--seed", type=int, default=None, help="family seed (default: the file's)")
    e.add_argument("--seed-role", choices=ROLES, default="dev",
                   help="dev (default: any seed but the family's test seed) or test (the family's test seed, "
                   "used once for the published table; docs/evaluation.md, Seeds)")
    e.add_argument("--mode", choices=MODES, default="optimize", help="optimize (default) or closed_loop")
    e.add_argument("--out", metavar="DIR", default=None,
                   help="results folder, resumed when it exists (default: out/eval/<family>-<mode>[-ideal])")
    g = e.add_mutually_exclusive_group()
    g.add_argument("--workers", type=int, default=None, help="LocalCluster worker processes (default: one per core)")
    g.add_argument("--scheduler", metavar="ADDRESS", default=None, help="an existing Dask scheduler, tcp://HOST:8786")
    e.add_argument("--chunk-size", type=int, default=None, help="scenes per task (default: automatic)")
    e.add_argument("--no-progress", action="store_true", help="no progress bar")
    e.add_argument("--profile", metavar="FILE", default=None,
                   help="run the scenes with a coefficient profile (docs/tuning.md); --methods must be its method")
    e.add_argument("--maps", metavar="PATH", default=None,
                   help="map and building kinds: run on your own ROS maps instead of the family's (a map YAML, or a "
                   "folder: every *.yaml in it and one folder down with image and resolution keys; "
                   "docs/evaluation.md, Your own building)")
    e.add_argument("--ideal", action="store_true",
                   help="ideal sensing for comparison: no drift, no laser noise, the true obstacle boundaries in "
                   "optimize mode, corrections free in the closed loop (default: realistic, docs/evaluation.md)")

    # Deliberately parallel to the subcommands of hyperspring/cli.py: one add_parser call each.
    r = sub.add_parser("report", help="success tables, breakdowns, plots and worst failures of an evaluation",
                       description="Read DIR/results.parquet; print and write DIR/report.md (Wilson 95 % "
                       "intervals over all and feasible scenes, by parameter bins), success_vs_*.png, "
                       "clearance.png and worst_failures_<method>.png.", epilog=EPILOG,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    r.add_argument("dir", metavar="DIR", help="a folder written by `hyperspring evaluate`")
    r.add_argument("--gallery-method", choices=METHODS + OPTIONAL_METHODS, default="hyperelliptic", help="whose failures to draw")
    r.add_argument("--no-plots", action="store_true", help="tables only")


def cmd_evaluate(args) -> int:
    family = resolve(args.family, "family")
    sensing = "ideal" if args.ideal else DEFAULT_SENSING
    if args.out is None:
        args.out = str(Path("out") / "eval" / f"{family.stem}-{args.mode}{'-ideal' if args.ideal else ''}")
    print(f"hyperspring evaluate: {family.stem}, {args.mode}, {sensing} sensing, {args.n} scenes -> {args.out}/",
          file=sys.stderr)
    pd = optional_module("pandas")

    methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    if args.profile and args.methods == ",".join(METHODS):   # --methods not given: the profile's method
        methods = [load_profile(args.profile).method]
    target: Union[Path, Family] = family
    if args.maps is not None:
        fam = load_family(family)
        maps = find_map_files(args.maps)
        target = parse_family(family_with_maps(fam.raw, maps), source=f"{fam.source} with --maps {args.maps}",
                              base_dir=fam.base_dir)
        print(f"hyperspring evaluate: maps {', '.join(f'{k} ({v})' for k, v in maps.items())}", file=sys.stderr)
    try:
        s = evaluate(target, methods=methods, n=args.n, seed=args.seed, mode=args.mode, out=args.out,
                     workers=args.workers, scheduler=args.scheduler, chunk_size=args.chunk_size,
                     progress=not args.no_progress, profile=args.profile, seed_role=args.seed_role,
                     sensing=sensing)
    except KeyboardInterrupt:
        if not interrupted():  # the Ctrl-C handler printed its own line
            print(f"\nhyperspring evaluate: interrupted; finished chunks are in {args.out}/chunks, rerun the same "
                  "command to resume", file=sys.stderr)
        return 130
    print("\n".join(success_table(pd.read_parquet(f"{args.out}/results.parquet"))))
    print(f"\n{s['n']} scenes ({s.get('feasible_scenes', 0)} feasible, {s.get('infeasible_scenes', 0)} infeasible, "
          f"{s.get('undecided_scenes', 0)} undecided by the SE(2) oracle; {s['config']['seed_role']} seed "
          f"{s['config']['seed']}); "
          f"{args.out}/results.parquet, summary.json", file=sys.stderr)
    return 0


def cmd_report(args) -> int:
    print(report(args.dir, gallery_method=args.gallery_method, plots=not args.no_plots), end="")
    return 0


COMMANDS = {"evaluate": cmd_evaluate, "report": cmd_report}
