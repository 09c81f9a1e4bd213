"""The published tables: every family on its test seed, once, realistic beside ideal; the README's headline.

    # the published run (once; refuses a test seed the ledger has already used unless --force):
    .venv/bin/python scripts/publish_tables.py --seed-role test --workers 2
    # a development dry run (any seed but a test seed; writes only where --tables names):
    .venv/bin/python scripts/publish_tables.py --seed-role dev --seed 101 --n 2 --n-building 2 \\
        --tables docs/evaluation/published_tables_dev_example.md --out out/publish-dev

For each family (doorway, clutter_aisle, slalom, corridor_turn, barn, map: n = 1000; building: n = 300)
and each sensing (realistic: drift, laser noise, sensed obstacle points, charged correction latency;
ideal: none of them) it runs ``hyperspring evaluate`` in closed-loop mode with adaptive, se2_replan,
hyperelliptic and none, then writes one table per family: success over all scenes and over the
scenes the SE(2) oracle finds feasible (Wilson 95 %), the oracle's undecided count, reached /
blocked / failed and collision counts, ideal beside realistic; then the estimate of the full run's
CPU cost from the measured per-scene cost, and the README headline block (realistic).

With ``--seed-role test`` the tables go between the markers of docs/evaluation.md and the
headline between those of README.md, and every family's test seed is entered in the committed
ledger benchmarks/results/test_seed_ledger.json *before* it runs: a second test run of a family
is refused (exit 2) unless ``--force`` (an interrupted run with the same settings resumes).
A development run never touches the ledger, docs/evaluation.md or README.md.
"""
from __future__ import annotations

import argparse
import datetime
import json
import sys
from pathlib import Path
from typing import Any, Dict, List, Optional

from hyperspring.evaluation import evaluate
from hyperspring.evaluation.oracle import OracleBudget
from hyperspring.evaluation.params import FamilyError
from hyperspring.evaluation.report import format_rate
from hyperspring.evaluation.seeds import TEST_SEEDS, check_seed_role
from hyperspring.evaluation.stats import feasible_mask, oracle_counts, outcome_counts, rate, wilson
from hyperspring._optional import optional_module
from hyperspring.safe_io import atomic_write_text

ROOT = Path(__file__).resolve().parent.parent
FAMILIES = {"doorway": 1000, "clutter_aisle": 1000, "slalom": 1000, "corridor_turn": 1000, "barn": 1000,
            "map": 1000, "building": 300}
METHODS = ("adaptive", "se2_replan", "hyperelliptic", "none")
SENSINGS = ("realistic", "ideal")
MODE = "closed_loop"
LEDGER = ROOT / "benchmarks" / "results" / "test_seed_ledger.json"
LEDGER_FORMAT = "hyperspring-test-seed-ledger/1"
DOC, README = ROOT / "docs" / "evaluation.md", ROOT / "README.md"
TABLES_MARK = ("<!-- published tables: begin (scripts/publish_tables.py) -->",
               "<!-- published tables: end -->")
HEADLINE_MARK = ("<!-- headline: begin (scripts/publish_tables.py) -->", "<!-- headline: end -->")


class UsageError(Exception):
    """Bad arguments or a refused run: printed, exit 2."""


def _now() -> str:
    return datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


# --------------------------------------------------------------------------- the ledger of used test seeds
def read_ledger(path: Path) -> Dict[str, Any]:
    if not path.exists():
        return {"format": LEDGER_FORMAT, "used": {}}
    try:
        led = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise UsageError(f"{path}: not a readable ledger ({e})") from e
    if not isinstance(led, dict) or led.get("format") != LEDGER_FORMAT or not isinstance(led.get("used"), dict):
        raise UsageError(f"{path}: expected {{format: {LEDGER_FORMAT}, used: {{family: entry}}}}")
    return led


def check_test_seed(path: Path, family: str, settings: Dict[str, Any], force: bool) -> None:
    """UsageError when the ledger has used ``family``'s test seed (finished, or started with other settings)."""
    old = read_ledger(path)["used"].get(family)
    if old is not None and not force:
        if old.get("finished"):
            raise UsageError(f"test seed {old.get('seed')} of {family!r} was used on {old['finished']} "
                             f"({path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}); a test seed is "
                             "used once: pass --force to run it again (and say so beside the tables)")
        if old.get("settings") != settings:
            raise UsageError(f"test seed {old.get('seed')} of {family!r} was started on {old.get('started')} with "
                             f"other settings ({old.get('settings')}); only the same run may resume (--force overrides)")


def claim_test_seed(path: Path, family: str, seed: int, settings: Dict[str, Any], force: bool) -> None:
    """Enter ``family``'s test seed in the ledger before it runs; refuse a seed already used."""
    check_test_seed(path, family, settings, force)
    led = read_ledger(path)
    old = led["used"].get(family)
    entry = dict(old or {}, seed=seed, settings=settings, started=(old or {}).get("started") or _now(), finished=None)
    if old is not None and force:
        entry["forced"] = int(old.get("forced", 0)) + 1
    led["used"][family] = entry
    atomic_write_text(path, json.dumps(led, indent=2, sort_keys=True) + "\n")


def finish_test_seed(path: Path, family: str) -> None:
    led = read_ledger(path)
    led["used"][family]["finished"] = _now()
    atomic_write_text(path, json.dumps(led, indent=2, sort_keys=True) + "\n")


# --------------------------------------------------------------------------- the tables
def _cpu(g) -> str:
    return f"{g['wall_time'].median():.2f}" if len(g) else "—"


def family_table(name: str, seed: int, role: str, frames: Dict[str, Any]) -> List[str]:
    """One family's table: per method, realistic and ideal rows side by side."""
    any_df = next(iter(frames.values()))
    c = oracle_counts(any_df)
    n = int(any_df["scene"].nunique())
    lo, hi = wilson(c["undecided"], n)
    lines = [f"#### {name} ({role} seed {seed}, {n} scenes, closed loop)", "",
             f"SE(2) oracle: {c['feasible']} feasible, {c['infeasible']} infeasible, **{c['undecided']} undecided** "
             f"({100 * c['undecided'] / max(n, 1):.1f} % [{100 * lo:.1f}, {100 * hi:.1f}]).", "",
             "| method | sensing | success, all scenes | success, feasible scenes | reached / blocked / failed "
             "| collisions (object, robot) | median wall time per scene [s] |",
             "|---|---|---|---|---|---|---:|"]
    for m in METHODS:
        for sensing in SENSINGS:
            df = frames.get(sensing)
            if df is None:
                continue
            g = df[df["method"] == m]
            if not len(g):
                continue
            o = outcome_counts(g)
            coll = (f"{o['collisions']}" if o["object_collisions"] is None
                    else f"{o['collisions']} ({o['object_collisions']}, {o['robot_collisions']})")
            lines.append(f"| {m} | {sensing} | {format_rate(rate(g['success']))} | "
                         f"{format_rate(rate(g[feasible_mask(g)]['success']))} | {o['reached']} / {o['blocked']} / "
                         f"{o['failed']} | {coll} | {_cpu(g)} |")
    return lines + [""]


def headline(results: Dict[str, Dict[str, Any]], role: str, seeds: Dict[str, int]) -> List[str]:
    """The README block: adaptive under realistic sensing and charged latency, per family."""
    lines = [f"`adaptive` under realistic sensing (drift 0.03 m/√m and 0.015 rad/√m, 2 cm laser noise) with "
             f"its correction latency charged, closed loop, {role} seeds "
             f"({', '.join(f'{f} {s}' for f, s in seeds.items())}); ideal sensing beside it. Generated by "
             "`scripts/publish_tables.py`; every table: [docs/evaluation.md](docs/evaluation.md).", "",
             "| family | scenes (feasible, undecided) | success, feasible scenes | success, all scenes | ideal: feasible scenes |",
             "|---|---|---|---|---|"]
    for fam, frames in results.items():
        real = frames.get("realistic")
        if real is None:
            continue
        c = oracle_counts(real)
        a = real[real["method"] == "adaptive"]
        ideal = frames.get("ideal")
        ai = ideal[ideal["method"] == "adaptive"] if ideal is not None else None
        id_txt = format_rate(rate(ai[feasible_mask(ai)]["success"])) if ai is not None and len(ai) else "—"
        lines.append(f"| {fam} | {int(real['scene'].nunique())} ({c['feasible']}, {c['undecided']}) | "
                     f"{format_rate(rate(a[feasible_mask(a)]['success']))} | {format_rate(rate(a['success']))} | "
                     f"{id_txt} |")
    return lines


def cost_estimate(results: Dict[str, Dict[str, Any]], targets: Dict[str, int], workers: int) -> List[str]:
    """The full run's CPU cost from the measured per-scene cost (mean wall time per scene and method, plus
    the oracle once per scene and sensing), scaled to the published scene counts."""
    lines = ["| family | measured scenes | CPU s per scene (all methods, both sensings, oracle) | published n | "
             "estimated CPU hours |", "|---|---:|---:|---:|---:|"]
    total = 0.0
    for fam, frames in results.items():
        per_scene = 0.0
        measured = 0
        for df in frames.values():
            measured = max(measured, int(df["scene"].nunique()))
            per_scene += float(df.groupby("method")["wall_time"].mean().sum())
            if "oracle_wall_time" in df:
                per_scene += float(df.drop_duplicates("scene")["oracle_wall_time"].fillna(0.0).mean())
        hours = per_scene * targets[fam] / 3600.0
        total += hours
        lines.append(f"| {fam} | {measured} | {per_scene:.1f} | {targets[fam]} | {hours:.1f} |")
    lines.append(f"| all | | | | **{total:.1f}** (≈ {total / max(workers, 1):.1f} h elapsed with {workers} worker{'s' if workers != 1 else ''}) |")
    return lines


def replace_block(path: Path, marks, body: List[str]) -> None:
    text = path.read_text()
    begin, end = marks
    if text.count(begin) != 1 or text.count(end) != 1 or text.index(begin) > text.index(end):
        raise UsageError(f"{path}: expected the markers {begin!r} and {end!r} once each, in that order")
    head, rest = text.split(begin)
    _, tail = rest.split(end)
    atomic_write_text(path, head + begin + "\n" + "\n".join(body).rstrip() + "\n" + end + tail)


# --------------------------------------------------------------------------- the run
def _parse(argv: Optional[List[str]]) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--seed-role", choices=("dev", "test"), required=True)
    ap.add_argument("--seed", type=int, default=None, help="development seed (dev only; test: each family's own)")
    ap.add_argument("--families", default=",".join(FAMILIES), help="comma-separated (default: all seven)")
    ap.add_argument("--n", type=int, default=None, help="scenes per family (test: at least the published 1000)")
    ap.add_argument("--n-building", type=int, default=None, help="scenes of building (test: at least 300)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default=None, help="results folders (default out/publish-<role>)")
    ap.add_argument("--tables", default=None, help="dev: the file to write the tables, estimate and headline into")
    ap.add_argument("--ledger", default=str(LEDGER), help=argparse.SUPPRESS)
    ap.add_argument("--force", action="store_true", help="test: run a test seed the ledger already has")
    a = ap.parse_args(argv)
    fams = [f.strip() for f in a.families.split(",") if f.strip()]
    bad = [f for f in fams if f not in FAMILIES]
    if bad or not fams:
        raise UsageError(f"--families: expected names from {', '.join(FAMILIES)}, got {a.families!r}")
    a.families = fams
    a.targets = {f: (a.n_building if f == "building" and a.n_building else a.n or FAMILIES[f]) for f in fams}
    if a.seed_role == "test":
        if a.seed is not None:
            raise UsageError("--seed: a test run uses each family's test seed (hyperspring.evaluation.seeds)")
        if a.tables is not None:
            raise UsageError("--tables: a test run writes docs/evaluation.md and README.md")
        short = {f: n for f, n in a.targets.items() if n < FAMILIES[f]}
        if short:
            raise UsageError(f"--n: the published tables need n >= {FAMILIES} scenes, got {short}")
    else:
        if a.seed is None or a.tables is None:
            raise UsageError("--seed-role dev needs --seed (a development seed) and --tables FILE")
        if Path(a.tables).resolve() in (DOC.resolve(), README.resolve()):
            raise UsageError(f"--tables: {a.tables} holds the test-seed tables; write a dev run elsewhere")
        if any(n < 1 for n in a.targets.values()):
            raise UsageError("--n: expected a positive number of scenes")
    a.out = Path(a.out or ROOT / "out" / f"publish-{a.seed_role}")
    return a


def run(a: argparse.Namespace) -> Dict[str, Dict[str, Any]]:
    """Evaluate every family in both sensings; the results' frames by family and sensing."""
    pd = optional_module("pandas")
    results: Dict[str, Dict[str, Any]] = {}
    a.seeds = {f: TEST_SEEDS[f] if a.seed_role == "test" else int(a.seed) for f in a.families}
    settings = {f: {"n": a.targets[f], "methods": list(METHODS), "sensings": list(SENSINGS), "mode": MODE,
                    "oracle_budget": OracleBudget().describe()} for f in a.families}
    for fam in a.families:               # every refusal before anything runs
        check_seed_role(fam, a.seeds[fam], a.seed_role)
        if a.seed_role == "test":
            check_test_seed(Path(a.ledger), fam, settings[fam], a.force)
    for fam in a.families:
        seed = a.seeds[fam]
        if a.seed_role == "test":
            claim_test_seed(Path(a.ledger), fam, seed, settings[fam], a.force)
        results[fam] = {}
        for sensing in SENSINGS:
            out = a.out / f"{fam}-{MODE}-{sensing}"
            print(f"[publish] {fam} {sensing} {a.seed_role} seed {seed} n={a.targets[fam]} -> {out} ({_now()})",
                  file=sys.stderr, flush=True)
            evaluate(ROOT / "scenarios" / "families" / f"{fam}.yaml", methods=list(METHODS), n=a.targets[fam],
                     seed=seed, mode=MODE, out=out, workers=a.workers, progress=False, seed_role=a.seed_role,
                     sensing=sensing)
            results[fam][sensing] = pd.read_parquet(out / "results.parquet")
        if a.seed_role == "test":
            finish_test_seed(Path(a.ledger), fam)
    return results


def write(a: argparse.Namespace, results: Dict[str, Dict[str, Any]]) -> None:
    tables: List[str] = []
    for fam, frames in results.items():
        tables += family_table(fam, a.seeds[fam], a.seed_role, frames)
    full = {f: FAMILIES[f] for f in results}
    est = ["Estimated CPU cost of the published run (n as published) from this run's per-scene cost:", ""]
    est += cost_estimate(results, full, a.workers)
    head = headline(results, a.seed_role, a.seeds)
    if a.seed_role == "test":
        replace_block(DOC, TABLES_MARK, tables + est)
        replace_block(README, HEADLINE_MARK, head)
        return
    note = [f"# Published-tables dry run on a DEVELOPMENT seed ({a.seed}) — not the published numbers", "",
            f"`scripts/publish_tables.py --seed-role dev --seed {a.seed} --n {a.n} --n-building {a.targets.get('building', a.n_building)} --families {','.join(a.families)}`, "
            f"{_now()}. The same script on the test seeds writes docs/evaluation.md and the README headline.", "",
            "## Tables", ""]
    body = note + tables + ["## CPU cost", ""] + est + ["", "## README headline block", ""] + head
    atomic_write_text(Path(a.tables), "\n".join(body) + "\n")


def main(argv: Optional[List[str]] = None) -> int:
    try:
        a = _parse(argv)
        results = run(a)
        write(a, results)
    except (UsageError, FamilyError) as e:
        print(f"publish_tables: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
