"""``hyperspring ros planner | sim | controller | record | launch | params``: the ROS 2 nodes on the command
line (hooked into hyperspring.cli; docs/ros.md). Needs the ``ros2`` extra."""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any, Callable, Dict

from ..safe_io import atomic_write_text

__all__ = ["add_commands", "COMMANDS"]


def _seconds(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        v = math.nan
    if not (v > 0 and math.isfinite(v)):
        raise argparse.ArgumentTypeError(f"expected a finite number of seconds > 0, got {text!r}")
    return v


def _domain(text: str) -> int:
    from .live import DOMAIN_RANGE

    if not text.isdigit() or not DOMAIN_RANGE[0] <= int(text) < DOMAIN_RANGE[1]:
        raise argparse.ArgumentTypeError(f"expected a ROS domain id in [{DOMAIN_RANGE[0]}, {DOMAIN_RANGE[1] - 1}], "
                                         f"got {text!r}")
    return int(text)


def _common(p: argparse.ArgumentParser, method: bool = True) -> None:
    from ..scenario import METHODS

    p.add_argument("scenario", metavar="SCENARIO", help="scenario file, or a shipped scenario's name (doorway)")
    if method:
        p.add_argument("--method", default=None, help=f"path correction by name ({', '.join(METHODS)}, or any "
                       "registered obstacle model); default: adaptive for the planner, the file's for launch")
    p.add_argument("--quick", action="store_true", help="apply the file's `quick:` reduced settings")
    p.add_argument("--domain-id", type=_domain, default=None, metavar="N",
                   help="ROS_DOMAIN_ID (default: the environment's, else one derived from the process id); "
                   "discovery is always localhost-only")


def _ros_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--ros-args", dest="ros_args", nargs=argparse.REMAINDER, default=[], metavar="ARG",
                   help="the rest goes to ROS 2 as its arguments, e.g. --ros-args -r /robot1/scan:=/tb1/scan "
                   "(remapping; last on the command line)")


def add_commands(sub: Any) -> None:
    """Registers ``hyperspring ros ...`` on the CLI's sub-parsers."""
    ros = sub.add_parser("ros", help="ROS 2 nodes: planner, simulator, controller, launch (needs hyperspring[ros2])",
                         description="Live ROS 2 nodes over DDS on the loopback interface (docs/ros.md): every "
                         "process discovers on localhost only with a domain id of its own, and stops by itself.")
    rs = ros.add_subparsers(dest="ros_command", required=True, metavar="NODE", parser_class=type(ros))
    pl = rs.add_parser("planner", help="the path-correction server")
    _common(pl)
    pl.add_argument("--params-file", metavar="FILE.yaml", default=None,
                    help="Nav2-style params YAML (hyperspring_planner: ros__parameters: ...); "
                    "`hyperspring ros params SCENARIO` prints every parameter")
    pl.add_argument("--duration", type=_seconds, default=3600.0, metavar="S", help="stop after S wall seconds")
    pl.add_argument("--frame", default="map", help="global frame of poses, scans' projection and plans (map)")
    pl.add_argument("--use-sim-time", action="store_true", help="stamp by /clock")
    pl.add_argument("--poses", choices=("odom", "tf"), default="odom",
                    help="the robots' poses from /robotN/odom (default) or from /tf (the base frames' chains to --frame)")
    pl.add_argument("--base-frames", nargs=2, default=["robot1/base_link", "robot2/base_link"], metavar="FRAME",
                    help="with --poses tf: the two robots' frames (robot1/base_link robot2/base_link)")
    pl.add_argument("--no-preplanned", action="store_true",
                    help="wait for /plan or /goal_pose instead of starting from the scenario's preplanned path")
    _ros_args(pl)
    sm = rs.add_parser("sim", help="the Box2D simulator on simulated time")
    _common(sm)
    sm.add_argument("--result", metavar="FILE.npz", default=None, help="write the run (as `hyperspring run`)")
    sm.add_argument("--duration", type=_seconds, default=600.0, metavar="S", help="stop after S wall seconds")
    sm.add_argument("--step-timeout", type=_seconds, default=2.0, metavar="S",
                    help="lockstep: wait at most S wall seconds per period for commands and plans")
    sm.add_argument("--free-running", action="store_true", help="do not wait for commands and plans")
    sm.add_argument("--startup", type=_seconds, default=10.0, metavar="S",
                    help="lockstep: wait at most S wall seconds for the other nodes (and the recorder) at the start")
    sm.add_argument("--wait-recorder", action="store_true",
                    help="before the first period, wait for `hyperspring ros record` to be matched to every topic")
    ct = rs.add_parser("controller", help="path tracking and formation control to cmd_vel")
    _common(ct, method=False)
    ct.add_argument("--duration", type=_seconds, default=3600.0, metavar="S", help="stop after S wall seconds")
    ct.add_argument("--lockstep", action="store_true", help="with `ros sim` in lockstep: answer a scan period's "
                    "odometry once that period's plan arrived (as the in-process simulator replans, then tracks)")
    _ros_args(ct)
    rc = rs.add_parser("record", help="record every topic of a launch to an MCAP bag (stops on SIGINT, then drains)")
    rc.add_argument("bag", metavar="FILE.mcap", help="the bag to write (atomically: a temporary file renamed)")
    rc.add_argument("--domain-id", type=_domain, default=None, metavar="N",
                    help="ROS_DOMAIN_ID (default: the environment's, else one derived from the process id)")
    rc.add_argument("--duration", type=_seconds, default=3600.0, metavar="S", help="stop after S wall seconds")
    rc.add_argument("--counts", metavar="FILE.json", default=None, help="write the message count per topic")
    la = rs.add_parser("launch", help="planner + sim + controller as three processes, recorded to a bag")
    _common(la)
    la.add_argument("--out", metavar="DIR", default=None, help="output folder (default out/<name>-<method>-ros)")
    la.add_argument("--bag", metavar="FILE.mcap", default=None, help="record every topic (default DIR/run.mcap)")
    la.add_argument("--no-bag", action="store_true", help="do not record")
    la.add_argument("--timeout", type=_seconds, default=600.0, metavar="S", help="stop after S wall seconds")
    la.add_argument("--poses", choices=("odom", "tf"), default="odom", help="the planner's pose source (see planner)")
    pa = rs.add_parser("params", help="print the planner's parameters as a Nav2-style params YAML")
    _common(pa)


def _scenario(args: argparse.Namespace) -> Any:
    from ..correction import CORRECTION_METHODS
    from ..scenario import load_scenario
    from ..shipped import resolve

    sc = load_scenario(resolve(args.scenario))
    method = getattr(args, "method", None)  # a registered correcting method becomes the scenario's
    return sc.with_overrides(method=method if method in CORRECTION_METHODS else None, quick=args.quick)


def _method(args: argparse.Namespace, sc: Any, default: str) -> str:
    from .. import _core
    from ..correction import CORRECTION_METHODS

    m = args.method or default
    if m not in CORRECTION_METHODS and m not in _core.obstacle_model_names():
        raise ValueError(f"--method: unknown method {m!r} (known: {', '.join(CORRECTION_METHODS)})")
    return m


def _planner(args: argparse.Namespace) -> int:
    from .planner_node import run_planner

    sc = _scenario(args)
    n = run_planner(sc, _method(args, sc, "adaptive"), params_file=args.params_file, domain_id=args.domain_id,
                    duration=args.duration, frame=args.frame, use_sim_time=args.use_sim_time,
                    preplanned=not args.no_preplanned, ros_args=args.ros_args, poses=args.poses,
                    base_frames=args.base_frames)
    print(f"hyperspring ros planner: {n} plans published", file=sys.stderr)
    return 0


def _sim(args: argparse.Namespace) -> int:
    from .sim_node import run_sim

    sc = _scenario(args)
    try:
        st = run_sim(sc, _method(args, sc, sc.method), result_path=args.result, domain_id=args.domain_id,
                     duration=args.duration, step_timeout=args.step_timeout, lockstep=not args.free_running,
                     wait_recorder=args.wait_recorder, startup=args.startup)
    except RuntimeError as e:
        print(f"hyperspring ros sim: error: {e}", file=sys.stderr)
        return 1
    print(f"hyperspring ros sim: {st.steps} steps in {st.wall:.1f} s wall, {st.plans} plans, "
          f"{st.late_commands} late commands, {st.late_plans} late plans", file=sys.stderr)
    return 0


def _controller(args: argparse.Namespace) -> int:
    from .controller_node import run_controller

    n = run_controller(_scenario(args), domain_id=args.domain_id, duration=args.duration, ros_args=args.ros_args,
                       lockstep=args.lockstep)
    print(f"hyperspring ros controller: {n} command pairs sent", file=sys.stderr)
    return 0


def _record(args: argparse.Namespace) -> int:
    from .recorder import run_recorder

    run_recorder(args.bag, domain_id=args.domain_id, duration=args.duration, counts_path=args.counts)
    return 0


def _launch(args: argparse.Namespace) -> int:
    from ..runs import load_result, metrics, succeeded
    from .launch import launch

    sc = _scenario(args)
    m = _method(args, sc, sc.method)
    out = Path(args.out) if args.out else Path("out") / f"{sc.name}-{m}-ros"
    bag = None if args.no_bag else (args.bag or str(out / "run.mcap"))
    print(f"hyperspring ros launch: {sc.name!r} method {m} -> {out}/", file=sys.stderr)
    try:
        info = launch(args.scenario, m, out, bag=bag, domain_id=args.domain_id, timeout=args.timeout, quick=args.quick,
                      poses=args.poses)
    except RuntimeError as e:
        print(f"hyperspring ros launch: error: {e}", file=sys.stderr)
        return 1
    res = load_result(info["result"])
    met = metrics(res, sc, m)
    met.update(transport="ros2", domain_id=info["domain_id"], launch_wall_time=info["wall"],
               late_commands=res.meta.get("late_commands"), late_plans=res.meta.get("late_plans"))
    atomic_write_text(out / "metrics.json", json.dumps({"scenario": sc.name, "method": m, "seed": sc.seed, **met}, indent=2))
    if info["bag"] is not None:
        print(f"ROS 2 bag: {bag} ({sum(info['bag'].values())} messages on "
              f"{sum(1 for v in info['bag'].values() if v)} topics)", file=sys.stderr)
    keys = ("reached_goal", "collided", "dropped", "time", "min_clearance", "path_length", "max_formation_error")
    print("  ".join(f"{k} {met[k]:.3f}" if isinstance(met[k], float) else f"{k} {met[k]}" for k in keys))
    return 0 if succeeded(res) else 1


def _params(args: argparse.Namespace) -> int:
    import yaml

    from .params import settings_parameters
    from .planner_node import planner_groups

    sc = _scenario(args)
    plist = settings_parameters(planner_groups(sc, _method(args, sc, "adaptive")))
    body = {q.name: q.value for q in plist}
    print(yaml.safe_dump({"hyperspring_planner": {"ros__parameters": body}}, sort_keys=False), end="")
    return 0


_NODES: Dict[str, Callable[[argparse.Namespace], int]] = {
    "planner": _planner, "sim": _sim, "controller": _controller, "record": _record, "launch": _launch, "params": _params}


def _ros(args: argparse.Namespace) -> int:
    try:
        return _NODES[args.ros_command](args)
    except ImportError as e:  # the ros2 extra is missing: a usage error (exit 2), not a traceback
        if "ros2 extra" not in str(e):
            raise
        raise ValueError(str(e)) from None


COMMANDS: Dict[str, Callable[[argparse.Namespace], int]] = {"ros": _ros}
