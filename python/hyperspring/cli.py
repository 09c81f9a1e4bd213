"""The `hyperspring` command line: run scenarios, the paper's demo, figures, the optimiser alone.

Exit codes (also in every ``--help``): 0 success; 1 the run failed its goal
(collided, dropped, timed out; for `optimize`: the optimised path is not
collision-free); 2 usage or scenario error; 3 a run's outcome differs from the
scenario's ``expected:`` section (a warning names the run). ``plot`` exits 0
once it has written its figures and prints the plotted run's status.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any, Dict, List, Mapping, NoReturn, Optional

import numpy as np

from .ros import cli as ros_cli, nodes_cli as ros_nodes_cli
from .optimize import (SENSING_CHOICES, OptimizeOutcome, certificate_dict, optimize_scenario, pose_clearances,
                       read_points)
from ._optional import PLOT_HINT, missing_extra, plotting_available, require_plotting
from .shipped import resolve, scenarios_root, COMMANDS as shipped_commands
from .run_figures import (GIF_SIZE, GIF_SIZE_QUICK, demo_figures, gif_px, optimize_figure, plotting_dpi, status,
                          step, write_run_figures)
from . import example_files
from .example_files import COMMANDS as example_commands
from ._optional import PlottingUnavailable
from .interrupts import guarded, interrupted

if TYPE_CHECKING:
    from ._core import Scene
    from .runs import ResultLike
    from .scenario import Scenario

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_UNEXPECTED = 0, 1, 2, 3
EXIT_INTERRUPTED = 130  # Ctrl-C (128 + SIGINT), as shells report it
from .correction import CORRECTION_METHODS
from .scenario import METHODS, ScenarioError, load_scenario
from . import shipped
from ._core import EventKind, __version__
from .evaluation import cli as evaluation_cli
from .evaluation.cli import COMMANDS as evaluation_commands
from .profile import load_scenario_with_profile
from .runs import metrics, run_scenario, save_result, succeeded, load_result, scenario_of
from .tuning import cli as tuning_cli
from .tuning.cli import COMMANDS as tuning_commands
from .tuning.report import tune_report
from ._optional import optional_module
from .safe_io import atomic_path, atomic_write_text, safe_name  # safe_name: a scenario's name as one path component

EPILOG = """exit codes:
  0  success (the run reached its goal without collision or drop; optimize: path certified collision-free;
     plot: the figures were written, whatever the plotted run's outcome, which is printed)
  1  the run failed its goal (collided, dropped or timed out; optimize: the path is not collision-free;
     demo: the hyperelliptic run failed)
  2  usage error or invalid scenario file (the message names the file and the key)
  3  demo, run: a run's outcome (collided, reached goal) differs from the scenario's `expected:` section
     (a WARNING on stderr names the run); under --quick's reduced settings only with --strict (else the
     WARNING alone, and the exit code of the run's goal)
  130 interrupted (Ctrl-C)

scenarios: a file, or the name of a shipped one (`hyperspring scenarios` lists them; e.g. `hyperspring run doorway`).
scenario files: `hyperspring scenarios --format` prints the format (docs/scenarios.md, hyperspring-scenario/1). SI units."""


def packaged_scenario(name: str = "paper") -> Path:
    """A scenario file shipped inside the package (the demo works from a fresh install)."""
    return scenarios_root() / f"{name}.yaml"


def _seed(text: str) -> int:
    """--seed: an integer in [0, 2**64 - 1] (argparse turns the ValueError into a usage error, exit 2)."""
    value = int(text)
    if not 0 <= value < 2 ** 64:
        raise ValueError(text)
    return value


def _positive(text: str) -> float:
    """A finite number > 0 (e.g. --spacing)."""
    value = float(text)
    if not (np.isfinite(value) and value > 0.0):
        raise ValueError(text)
    return value


def _dpi(text: str) -> int:
    """--dpi: an integer in [20, 1200]."""
    value = int(text)
    if not 20 <= value <= 1200:
        raise ValueError(text)
    return value


_seed.__name__ = "seed (an integer in [0, 2**64 - 1])"
_dpi.__name__ = "dpi (an integer in [20, 1200])"
_positive.__name__ = "finite number > 0"


def _out_dir(path: Path) -> Path:
    """Creates the output folder; a path naming a file (or under one) is a usage error (exit 2)."""
    if path.exists() and not path.is_dir():
        raise ValueError(f"--out {path}: exists and is not a folder")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ValueError(f"--out {path}: cannot create the folder: {e.strerror or e}") from None
    return path


def _note_replaced(out: Path, marker: str) -> None:
    """Says on stderr that ``out`` holds an earlier run's results (``marker``), which this run replaces."""
    if (out / marker).is_file():
        _log(f"note: {out}/ holds an earlier run's results ({marker}); this run replaces them "
             "(--out DIR writes elsewhere)")


def _validated_scene(sc: "Scenario", method: str) -> "Scene":
    """The scenario's scene for `method`, fully validated (start and goal free included), the error naming the file."""
    scene = sc.scene(method)
    try:
        scene.validate()
    except ValueError as e:
        raise ScenarioError(f"{sc.source}: {e}") from None
    return scene


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # usage errors exit 2, as argparse does, with our prog prefix
        self.print_usage(sys.stderr)
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


def _figure_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--dpi", type=_dpi, default=110, metavar="N",
                   help="dots per inch of the figures (default 110; 20 ... 1200)")
    p.add_argument("--format", choices=("png", "pdf", "svg"), default="png", dest="fig_format",
                   help="file format of the figures (default png; the GIF stays a GIF)")


def _output_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--strict", action="store_true",
                   help="exit 3 when an outcome differs from the scenario's `expected:` also under --quick "
                   "(without --quick a difference always exits 3)")
    p.add_argument("--gif-size", type=int, default=GIF_SIZE, metavar="PX",
                   help=f"width and height of the GIF in pixels (default {GIF_SIZE}; --quick: {GIF_SIZE_QUICK})")
    _figure_options(p)


def _sensing_options(o: argparse.ArgumentParser) -> None:
    """``optimize``'s --sensing and --scan-seed."""
    o.add_argument("--sensing", choices=SENSING_CHOICES, default="truth",
                   help="obstacle points from the true boundaries (truth, default) or from simulated laser scans "
                   "along the preplanned path (scans)")
    o.add_argument("--scan-seed", type=_seed, default=None, metavar="N",
                   help="seed of the scans' noise and dropouts (default: the scenario's seed)")


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="hyperspring", description=(__doc__ or "").splitlines()[0], epilog=EPILOG,
                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"hyperspring {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser, metavar="COMMAND")

    d = sub.add_parser("demo", help="the paper's scenario with the method off, on, and the baseline",
                       description="Run the paper's scenario (Sec. IV) with no avoidance, the compression-spring "
                       "baseline and the hyperelliptic method; write Fig. 3, 4, 7(a)/(b), the time series, an "
                       "animated GIF and metrics.json to DIR and print a summary table. Exit 0 when the "
                       "hyperelliptic run reaches the goal without collision and every run's outcome matches "
                       "the scenario's `expected:` section (else a WARNING and exit 3, see below).",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    d.add_argument("--out", metavar="DIR", default="out/demo", help="output folder (default: out/demo)")
    d.add_argument("--quick", action="store_true",
                   help="reduced settings from the scenario's `quick:` section (fewer beams, coarser "
                   "physics), a short low-resolution GIF: for tests and a fast look")
    d.add_argument("--scenario", metavar="FILE", default=None,
                   help="another scenario (a file or a shipped name) instead of the packaged paper.yaml")
    d.add_argument("--no-gif", action="store_true", help="skip the animation")
    _output_options(d)

    r = sub.add_parser("run", help="simulate one scenario with one method",
                       description="Simulate SCENARIO.yaml in closed loop and write result.npz, metrics.json and "
                       "figures (trajectory, time series; --gif: animation) to DIR.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    r.add_argument("scenario", metavar="SCENARIO", help="scenario file, or a shipped scenario's name (doorway)")
    r.add_argument("--method", choices=METHODS, default=None,
                   help="path correction: hyperelliptic (the paper), baseline (compression springs), none "
                   "(track the preplanned path), adaptive, se2_replan (SE(2) replanning); default: method.default")
    r.add_argument("--seed", type=_seed, default=None, metavar="N", help="override the file's seed (noise, drift)")
    r.add_argument("--out", metavar="DIR", default=None, help="output folder (default: out/<name>-<method>)")
    r.add_argument("--quick", action="store_true", help="apply the file's `quick:` reduced settings")
    r.add_argument("--realistic", action="store_true",
                   help="apply the file's `realistic:` drift and laser noise (`expected` is not enforced)")
    r.add_argument("--gif", action="store_true", help="also write an animated GIF of the run")
    ros_cli.add_run_args(r)
    _output_options(r)

    pl = sub.add_parser("plot", help="re-plot a saved result",
                        description="Re-draw the figures of a result.npz written by `run` or `demo` (the result "
                        "embeds its scenario file; maps are read beside the original file). Exits 0 once the figures are written and prints the "
                        "plotted run's outcome (succeeded or FAILED).", epilog=EPILOG,
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    pl.add_argument("result", metavar="RESULT.npz", help="a result written by `hyperspring run`")
    pl.add_argument("--out", metavar="DIR", default=None, help="output folder (default: beside RESULT)")
    pl.add_argument("--gif", action="store_true", help="also write the animated GIF")
    pl.add_argument("--gif-size", type=int, default=GIF_SIZE, metavar="PX",
                    help=f"width and height of the GIF in pixels (default {GIF_SIZE})")
    _figure_options(pl)

    o = sub.add_parser("optimize", help="the path optimiser alone (no physics), with the exact certificate",
                       description="Optimise the scenario's preplanned path against obstacle points and certify "
                       "the result on the exact true geometry. Points: by default sampled from the true "
                       "obstacles' boundaries (and walls) within laser range (sensor.laser.range_max) of the "
                       "preplanned path; with --sensing scans the returns of simulated laser scans of both robots "
                       "at each preplanned pose (occlusion, range limit, the scenario's noise); or read from "
                       "--points. Writes path.csv (object poses and both robots' "
                       "points), certificate.json and optimize.png to DIR.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    o.add_argument("scenario", metavar="SCENARIO", help="scenario file, or a shipped scenario's name (doorway)")
    o.add_argument("--points", metavar="FILE", default=None,
                   help="obstacle points [m], world frame: .csv (two columns x,y; '#' comments) or .npy (M×2)")
    o.add_argument("--method", choices=list(CORRECTION_METHODS), default=None, help="obstacle model")
    o.add_argument("--spacing", type=_positive, default=0.02, metavar="M",
                   help="spacing of the sampled boundary points [m] (default 0.02)")
    _sensing_options(o)
    o.add_argument("--out", metavar="DIR", default=None, help="output folder (default: out/<name>-optimize-<method>)")
    ros_cli.add_optimize_args(o)
    _figure_options(o)

    sub.add_parser("version", help="print the version")

    for module in (evaluation_cli, shipped, example_files, tuning_cli, ros_nodes_cli):
        module.add_commands(sub)
    for name in ("run", "optimize"):
        sub.choices[name].add_argument("--profile", metavar="FILE", default=None,
                                       help="a coefficient profile (docs/tuning.md): its method and coefficients")
    return p


@guarded  # Ctrl-C: one line, exit 130 within a second (hyperspring.interrupts, docs/reliability.md)
def main(argv: Optional[List[str]] = None) -> int:
    """Run the command line with ``argv`` (default: ``sys.argv[1:]``); returns the exit code."""
    args = build_parser().parse_args(argv)
    try:
        if args.command == "version":
            print(__version__)
            return EXIT_OK
        return {"demo": cmd_demo, "run": cmd_run, "plot": cmd_plot, "optimize": cmd_optimize,
                **evaluation_commands, **shipped_commands, **example_commands, **tuning_commands,
                **ros_nodes_cli.COMMANDS, "report": cmd_report}[args.command](args)
    except (ScenarioError, ImportError, OSError, ValueError) as e:
        if interrupted():  # what Ctrl-C broke on its way out (an import, a file being written): one line only
            return EXIT_INTERRUPTED
        if isinstance(e, ScenarioError):
            print(f"hyperspring: scenario error: {e}", file=sys.stderr)
            return EXIT_USAGE
        if isinstance(e, ImportError):  # an optional feature without its extra: the one-line install hint
            msg = missing_extra(e, args.command)
            if msg is None:
                raise
            print(f"hyperspring: error: {msg}", file=sys.stderr)
            return EXIT_USAGE
        print(f"hyperspring: error: {e}", file=sys.stderr)
        return EXIT_USAGE


# --------------------------------------------------------------------------- helpers
def _log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def _table(rows: Dict[str, dict]) -> str:
    head = f"{'method':<15}{'collided':>9}{'reached':>9}{'min clear [m]':>15}{'time [s]':>10}" \
           f"{'path [m]':>10}{'max form. err [mm]':>20}{'outcome':>10}  why"
    lines = [head, "-" * len(head)]
    for m, r in rows.items():
        t = f"{r['time']:.1f}" if r["reached_goal"] else "—"
        lines.append(f"{m:<15}{'yes' if r['collided'] else 'no':>9}{'yes' if r['reached_goal'] else 'no':>9}"
                     f"{r['min_clearance']:>+15.3f}{t:>10}{r['path_length']:>10.2f}"
                     f"{r['max_formation_error'] * 1000:>20.1f}{r.get('outcome', ''):>10}  {r.get('outcome_reason', '')}")
    return "\n".join(lines)


def _check_expected(name: str, method: str, met: Mapping[str, Any], quick: bool = False) -> bool:
    """False, after a WARNING on stderr, when a run's metrics differ from the scenario's expectation."""
    if met.get("matches_expected", True):
        return True
    exp = met["expected"]
    want = ", ".join(f"{k} {v}" for k, v in exp.items() if v is not None)
    got = ", ".join(f"{k} {met[k]}" for k, v in exp.items() if v is not None)
    why = (" (with --quick's reduced settings; `expected` records the full settings' outcome; --strict makes "
           "this exit 3)") if quick else ""
    _log(f"WARNING: {name}/{method}: outcome differs from the scenario's expected section: expected {want}, "
         f"got {got}{why}")
    return False


def has_randomness(scene: "Scene") -> bool:
    """Whether a ``hyperspring.Scene`` draws random numbers (laser noise or dropout, odometry drift)."""
    laser, loc = scene.laser, scene.localization
    return bool(laser.noise_std > 0 or laser.dropout_probability > 0 or loc.drift_xy > 0 or loc.drift_theta > 0)


def _figures_possible(command: str, gif: bool) -> bool:
    """Whether figures can be drawn; a GIF asked for without matplotlib/Pillow is a usage error."""
    if gif:
        require_plotting(f"{command} --gif")
    if plotting_available():
        return True
    _log(f"note: figures skipped: matplotlib and Pillow are not installed ({PLOT_HINT})")
    return False


# --------------------------------------------------------------------------- commands
def _exit_code(succeeded_goal: bool, as_expected: bool, quick: bool = False, strict: bool = False) -> int:
    """0 / 1 by the run's goal; 3 when an outcome differs from `expected` (under --quick only with --strict)."""
    if not as_expected and (strict or not quick):
        return EXIT_UNEXPECTED
    return EXIT_OK if succeeded_goal else EXIT_FAILED


def cmd_report(args: argparse.Namespace) -> int:
    """``hyperspring report DIR``: the report of an evaluation folder, or of a tuning folder (it has tune.json)."""
    if (Path(args.dir) / "tune.json").is_file():
        print(tune_report(args.dir, plots=not args.no_plots), end="")
        return 0
    return evaluation_commands["report"](args)


def cmd_demo(args: argparse.Namespace) -> int:
    """``hyperspring demo``: the paper's scene with the three methods, figures, GIF, metrics.json, a table."""

    path = resolve(args.scenario) if args.scenario else packaged_scenario("paper")
    base = load_scenario(path)
    sc = base.with_overrides(quick=args.quick)
    figures = _figures_possible("hyperspring demo", False)
    gif = figures and not args.no_gif
    gif_px(args.gif_size, args.quick)
    out = _out_dir(Path(args.out))
    _note_replaced(out, "metrics.json")
    _log(f"hyperspring demo: scenario {base.name!r} ({path}){' [quick]' if args.quick else ''} -> {out}/")
    results, table = {}, {}
    for m in ("none", "baseline", "hyperelliptic"):
        _log(f"  running method {m} ...")
        t0 = time.perf_counter()
        res = run_scenario(sc, m, progress=sys.stderr,
                           record_scans=0 if (not gif or m != "hyperelliptic") else (60 if args.quick else 120))
        wall = time.perf_counter() - t0
        took = f"{wall * 1000:.0f} ms" if wall < 1.0 else f"{wall:.1f} s"
        _log(f"  {m}: done in {took} of wall time, {res.time:.1f} s simulated")
        res.meta["quick"] = bool(args.quick)
        results[m] = res
        table[m] = metrics(res, base, m)
        save_result(out / f"result_{m}.npz", res)
    if figures:
        demo_figures(out, sc, results, gif=gif, quick=args.quick, gif_size=args.gif_size, fmt=args.fig_format,
                     dpi=args.dpi)
    summary = {"scenario": base.name, "scenario_file": str(path), "quick": bool(args.quick), "methods": table}
    atomic_write_text(out / "metrics.json", json.dumps(summary, indent=2))
    print(_table(table))
    print(f"\n{'figures, animation and ' if figures else ''}metrics.json in {out}/")
    as_expected = all([_check_expected(base.name, m, met, args.quick) for m, met in table.items()])
    return _exit_code(succeeded(results["hyperelliptic"]), as_expected, args.quick, args.strict)


def cmd_run(args: argparse.Namespace) -> int:
    """``hyperspring run``: one scenario, one method; result.npz, metrics.json, figures."""

    base = load_scenario_with_profile(resolve(args.scenario), args.profile, args.method)
    sc = base.with_overrides(method=args.method, seed=args.seed, quick=args.quick, realistic=args.realistic)
    m = sc.method
    _validated_scene(sc, m)
    figures = _figures_possible("hyperspring run", args.gif)
    gif_px(args.gif_size, args.quick)
    out = _out_dir(Path(args.out) if args.out else Path("out") / f"{safe_name(sc.name)}-{m}")
    _note_replaced(out, "result.npz")
    _log(f"hyperspring run: {sc.name!r} method {m} seed {sc.seed} -> {out}/")
    if args.seed is not None and not has_randomness(sc.scene(m)):
        _log(f"note: {sc.name!r} has no randomness (laser noise, dropout and odometry drift are all 0): "
             "--seed does not change the run")
    recorder = ros_cli.recorder_for(args)
    res = run_scenario(sc, m, progress=sys.stderr, record_scans=120 if args.gif else 0, on_step=recorder)
    if recorder is not None:
        counts = ros_cli.write_bag(args, sc, res, recorder)
        _log(f"ROS 2 bag: {args.bag} ({sum(counts.values())} messages on {len(counts)} topics)")
    res.meta["quick"] = bool(args.quick)
    res.meta["realistic"] = bool(args.realistic)
    save_result(out / "result.npz", res)
    met = metrics(res, base, m)
    atomic_write_text(out / "metrics.json", json.dumps({"scenario": sc.name, "method": m, "seed": sc.seed, **met}, indent=2))
    if figures:
        write_run_figures(out, sc, res, m, gif=args.gif, quick=args.quick, gif_size=args.gif_size,
                          fmt=args.fig_format, dpi=args.dpi)
    print(_table({m: met}))
    as_expected = True if args.realistic else _check_expected(sc.name, m, met, args.quick)
    return _exit_code(succeeded(res), as_expected, args.quick, args.strict)


def cmd_plot(args: argparse.Namespace) -> int:
    """``hyperspring plot``: re-draw a saved run's figures; exit 0 once written (the run's status is printed)."""
    require_plotting("hyperspring plot")
    res = load_result(args.result)
    base = scenario_of(res)
    sc = base.with_overrides(seed=res.meta.get("seed"), quick=bool(res.meta.get("quick", False)))
    out = Path(args.out) if args.out else Path(args.result).resolve().parent
    files = write_run_figures(out, sc, res, res.meta["method"], gif=args.gif, gif_size=args.gif_size,
                              fmt=args.fig_format, dpi=args.dpi)
    for f in files:
        print(f)
    verdict = "succeeded" if succeeded(res) else "FAILED"
    print(f"plotted run: {res.meta.get('scenario', sc.name)}/{res.meta['method']} {verdict} ({status(res)}; "
          f"min clearance {res.min_clearance:+.3f} m)")
    return EXIT_OK


def cmd_optimize(args: argparse.Namespace) -> int:
    """``hyperspring optimize``: the optimiser alone, certified; path.csv, certificate.json, optimize.png."""
    sc = load_scenario_with_profile(resolve(args.scenario), args.profile, args.method)
    m = args.method or sc.method
    points = read_points(args.points) if args.points else None
    poses, bag_info = None, None
    if args.bag:
        if args.points:
            raise ValueError("give either --points or --bag, not both")
        poses, points, bag_info = ros_cli.bag_inputs(args)
    _validated_scene(sc, m)
    out = _out_dir(Path(args.out) if args.out else Path("out") / f"{safe_name(sc.name)}-optimize-{m}")
    _note_replaced(out, "certificate.json")
    with step(f"optimising {sc.name!r} with {m} and certifying it"):
        r = optimize_scenario(sc, m, points, args.spacing, object_poses=poses, sensing=args.sensing,
                              seed=args.scan_seed)
    c0, c1 = r.certificate_preplanned, r.certificate
    header = "x,y,theta,p_x,p_y,q_x,q_y"
    with atomic_path(out / "path.csv") as tmp:  # complete or absent, never truncated
        np.savetxt(tmp, np.column_stack([r.optimized, r.P, r.Q]), delimiter=",", header=header,
                   comments="# ", fmt="%.9g")
    res = r.result
    report = {"scenario": sc.name, "method": m, "obstacle_points": int(len(r.points)),
              "sensing": "points file" if points is not None else args.sensing,
              "certificate_preplanned": certificate_dict(c0), "certificate": certificate_dict(c1),
              "optimizer": {"updates": int(res.updates), "sweeps": int(res.sweeps), "converged": bool(res.converged),
                            "spring_energy": float(res.spring_energy), "active_points": int(res.active_points),
                            "smallest_distance": float(res.smallest_distance)}}
    if bag_info is not None:
        report["bag"] = bag_info
    atomic_write_text(out / "certificate.json", json.dumps(report, indent=2))
    figure = _figures_possible("hyperspring optimize", False)
    if figure:
        with step("drawing the figure"), plotting_dpi(args.dpi):
            optimize_figure(out / f"optimize.{args.fig_format}", sc, r)
    print(f"preplanned: min clearance {c0.min_clearance:+.4f} m "
          f"({'collision-free' if c0.collision_free else 'collides'})")
    print(f"optimised ({m}): min clearance {c1.min_clearance:+.4f} m "
          f"({'collision-free' if c1.collision_free else 'collides'}), {len(r.points)} obstacle points")
    print(f"written: {out}/path.csv, certificate.json{f', optimize.{args.fig_format}' if figure else ''}")
    return EXIT_OK if c1.collision_free else EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main())
