"""The SE(2) planner's time and how often a preplanned path is itself collision-free.

On the shipped maps (scenarios/maps: depot, turtlebot3_world) with seeded random start/goal
poses, and on the shipped scenes (their prior maps, start and goal):
  - SE(2) planning time (RRT-Connect; RRT* with a fixed iteration budget), median and p90;
  - whether the A* path (the project's grid planner, clearance 0.3 m, headings interpolated
    start -> goal as the scenes do) and the SE(2) path are collision-free on the prior map:
    the rectangle by certify_path (motion included) and both robot discs (sampled at 2 mm).
Writes benchmarks/results/se2_planning.json and prints the markdown tables of docs/planner.md.
Usage: .venv/bin/python benchmarks/se2_planning.py [--pairs 20] [--seeds 5]
"""
import argparse
import json
import math
from pathlib import Path

import numpy as np

import hyperspring as hs
from hyperspring.maps import load_ros_map
from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SYSTEM = hs.Se2System()  # 2.0 x 0.4 m object, supports +-0.75 m, robot radius 0.2 m
MARGIN = 0.05


def system_clear(poses, obstacles, system=SYSTEM, tol=0.002):
    """Rectangle certified (motion included) and both discs too (sampled at tol): (collision-free, bound)."""
    cert = hs.certify_path(poses, system.length, system.width, obstacles)
    discs = hs.se2_path_clearance(obstacles, poses, system, tol) - tol / 2
    worst = min(cert.clearance_lower_bound, discs)
    return worst > 0.0, worst


def astar_poses(grid, start, goal, points=30, clearance=0.3):
    s = hs.PlannerSettings(clearance=clearance, points=points, heading_rule=hs.HeadingRule.interpolate)
    try:
        r = hs.plan_path(grid, start[:2], goal[:2], s, start_heading=start[2], goal_heading=goal[2])
    except (RuntimeError, ValueError):
        return None
    return np.c_[r.path, r.headings]


def map_pairs(grid, obstacles, n, seed):
    """n start/goal poses >= 3 m apart, centres drawn uniformly over the map's free cells (jittered
    within the cell), headings uniform, each with system clearance >= margin + 5 cm."""
    rng = np.random.default_rng(seed)
    cells = np.asarray(grid.cells).reshape(grid.rows, grid.cols)
    free = np.argwhere(cells == 0)
    origin = np.asarray(grid.origin, dtype=float)[:2]

    def draw():
        while True:
            r, c = free[rng.integers(len(free))]
            q = np.r_[origin + grid.resolution * (np.array([c, r]) + rng.uniform(0, 1, 2)), rng.uniform(-math.pi, math.pi)]
            if hs.se2_system_clearance(obstacles, q, SYSTEM) >= MARGIN + 0.05:
                return q

    pairs = []
    while len(pairs) < n:
        a, b = draw(), draw()
        if np.linalg.norm(a[:2] - b[:2]) >= 3.0:
            pairs.append((a, b))
    return pairs


def plan(obstacles, start, goal, lower, upper, planner, seed, iterations):
    s = hs.Se2PlannerSettings(planner=planner, margin=MARGIN, iterations=iterations, seed=seed,
                              lower=lower, upper=upper, points=30)
    return hs.plan_se2(obstacles, start, goal, settings=s)


def stats(times):
    t = np.asarray(times) * 1e3
    return {"n": int(t.size), "median_ms": float(np.median(t)), "p90_ms": float(np.percentile(t, 90))} if t.size else {}


def on_map(name, pairs_n, seeds):
    grid = load_ros_map(ROOT / f"scenarios/maps/{name}/map.yaml")
    scene = hs.Scene()
    lower = np.array([grid.origin[0], grid.origin[1]])
    upper = lower + grid.resolution * np.array([grid.cols, grid.rows])
    scene.workspace = hs.Workspace(lower=lower, upper=upper, walls=False)
    sets = hs.ObstacleSet()
    sets.add_grid(grid)
    sets.grid_unknown_is_occupied = True
    obstacles = hs.to_obstacles(sets)
    out = {"map": name, "polygons": len(obstacles.polygons), "pairs": []}
    times = {"rrt_connect": [], "rrt_star": []}
    for a, b in map_pairs(grid, obstacles, pairs_n, seed=k_seed(name)):
        row = {"start": a.tolist(), "goal": b.tolist()}
        ast = astar_poses(grid, a, b)
        row["astar_found"] = ast is not None
        row["astar_clear"] = bool(ast is not None and system_clear(ast, obstacles)[0])
        solved = clear = 0
        for seed in range(seeds):
            r = plan(obstacles, a, b, lower, upper, "rrt_connect", seed, 50000)
            times["rrt_connect"].append(r.planning_time)
            solved += r.solved
            clear += bool(r.solved and system_clear(r.object_poses, obstacles)[0])
        rs = plan(obstacles, a, b, lower, upper, "rrt_star", 0, 3000)
        times["rrt_star"].append(rs.planning_time)
        row.update(se2_solved=solved, se2_clear=clear, se2_runs=seeds, rrt_star_solved=bool(rs.solved))
        out["pairs"].append(row)
    out["time"] = {k: stats(v) for k, v in times.items()}
    return out


def k_seed(name):
    return {"depot": 1, "turtlebot3_world": 2}[name]


def on_scene(name, seeds):
    sc = load_scenario(ROOT / f"scenarios/{name}.yaml")
    scene = sc.scene()
    prior = scene.prior_obstacles()
    system = hs.se2_system_for(scene)
    pre = scene.preplanned_path().object_poses
    row = {"scene": name, "preplanned_clear": system_clear(pre, prior, system)[0],
           "preplanned_min": system_clear(pre, prior, system)[1], "times": []}
    solved = clear = 0
    for seed in range(seeds):
        s = hs.se2_settings_for(scene, hs.Se2PlannerSettings(margin=MARGIN, iterations=50000, seed=seed))
        try:
            r = hs.plan_se2(prior, scene.start, scene.goal, system, s)
        except ValueError as e:  # start or goal within the margin on the prior map
            row["error"] = str(e)
            break
        row["times"].append(r.planning_time)
        solved += r.solved
        clear += bool(r.solved and system_clear(r.object_poses, prior, system)[0])
    row.update(se2_solved=solved, se2_clear=clear, se2_runs=seeds, time=stats(row.pop("times")))
    return row


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pairs", type=int, default=20)
    ap.add_argument("--seeds", type=int, default=5)
    args = ap.parse_args()
    maps = [on_map(m, args.pairs, args.seeds) for m in ("depot", "turtlebot3_world")]
    scenes = [on_scene(s, args.seeds) for s in ("paper", "doorway", "corridor_turn", "slalom", "depot")]
    res = {"maps": maps, "scenes": scenes, "margin": MARGIN}
    (ROOT / "benchmarks/results/se2_planning.json").write_text(json.dumps(res, indent=1))
    print("| map | pairs | polygons | A* found | A* path collision-free | SE(2) solved | SE(2) collision-free | "
          "RRT-Connect median / p90 [ms] | RRT* (3000 it.) median / p90 [ms] |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for m in maps:
        p = m["pairs"]
        runs = sum(x["se2_runs"] for x in p)
        tc, ts = m["time"]["rrt_connect"], m["time"]["rrt_star"]
        print(f"| {m['map']} | {len(p)} | {m['polygons']} | {sum(x['astar_found'] for x in p)} | "
              f"{sum(x['astar_clear'] for x in p)} | {sum(x['se2_solved'] for x in p)}/{runs} | "
              f"{sum(x['se2_clear'] for x in p)}/{runs} | {tc['median_ms']:.1f} / {tc['p90_ms']:.1f} | "
              f"{ts['median_ms']:.1f} / {ts['p90_ms']:.1f} |")
    print()
    print("| scene | preplanned path collision-free (prior) | its min clearance [m] | SE(2) solved | "
          "SE(2) collision-free (prior) | RRT-Connect median / p90 [ms] |")
    print("|---|---|---:|---:|---:|---:|")
    for s in scenes:
        t = s.get("time") or {}
        tm = f"{t['median_ms']:.1f} / {t['p90_ms']:.1f}" if t else "—"
        print(f"| {s['scene']} | {'yes' if s['preplanned_clear'] else 'no'} | {s['preplanned_min']:+.3f} | "
              f"{s['se2_solved']}/{s['se2_runs']} | {s['se2_clear']}/{s['se2_runs']} | {tm} |"
              + (f" {s['error']}" if "error" in s else ""))


if __name__ == "__main__":
    main()
