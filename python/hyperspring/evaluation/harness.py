"""``evaluate``: run a family's scenes with several methods on Dask; results.parquet and summary.json.

Scenes go to the workers in chunks of consecutive indices; each scene depends on
(family seed, scene index) only, so the table is the same for any worker count and
chunking (rows sorted by scene and method; only ``wall_time`` differs between runs).
Each finished chunk is written to ``DIR/chunks/`` at once; a rerun with the same
settings skips the scenes already there (resume). Lengths in metres, times in seconds.
"""
from __future__ import annotations

import json
import math
import os
import sys
import time
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Sequence, Set

import numpy as np

from .families import Family, FamilyError, family_with_profile, load_family, parse_family
from .. import _core
from ..optimize import optimize_scenario
from ..profile import load_profile
from .sensing import DEFAULT_SENSING, apply_latency_coefficients, apply_sensing, check_sensing, optimize_points
from .stats import summarize
from .oracle import OracleBudget, classify
from .seeds import check_seed_role
from .witness import truth_of
from .._optional import optional_module
from ..interrupts import children_start_deaf

MODES = ("optimize", "closed_loop")
METHODS = ("none", "baseline", "hyperelliptic")
# Every other method of the C++ method table: selectable with --methods, not run by default.
OPTIONAL_METHODS = tuple(m["name"] for m in _core.registered("method") if m["name"] not in METHODS)
# Replanning methods: nothing to run once in optimize mode.
CLOSED_LOOP_ONLY = tuple(m["name"] for m in _core.registered("method") if m["replans"])
NONDETERMINISTIC = ("wall_time", "oracle_wall_time")  # the only columns that differ between otherwise identical runs
ORACLE_BUDGET = OracleBudget()  # the feasibility oracle's budget (docs/evaluation.md, "Feasibility oracle")
COLUMNS = ("family", "mode", "scene", "method", "seed", "success", "failure", "min_clearance", "time", "path_length",
           "replans", "wall_time", "feasible", "oracle", "outcome", "outcome_reason", "object_collided",
           "robot_collided", "witness", "witness_clearance", "preplanned_clearance", "hit_x",
           "hit_y", "error", "robot_clearance", "formation_success", "mover_hits", "mover_walk_ins",
           "min_person_distance", "min_mover_distance", "time_stopped", "time_to_goal", "gave_way")


def _path_length(xy: np.ndarray) -> float:
    xy = np.asarray(xy, dtype=float)[:, :2]
    return float(np.sum(np.linalg.norm(np.diff(xy, axis=0), axis=1))) if len(xy) > 1 else 0.0


def _run_optimize(sc, method: str, sensing: str = DEFAULT_SENSING) -> Dict[str, Any]:
    r = optimize_scenario(sc, method, sensing=optimize_points(sensing))
    c = r.certificate
    hit = np.asarray(c.witness_point, dtype=float) if not c.collision_free else np.full(2, np.nan)
    # The robots' discs against the truth too (object clear but a robot hitting is a failure).
    f = _core.certify_formation(np.ascontiguousarray(r.optimized), sc.object["length"], sc.object["width"],
                                sc.supports[0], sc.supports[1], float(sc.robots["radius"]), truth_of(sc))
    return {"success": bool(c.collision_free), "failure": "" if c.collision_free else "collision",
            "outcome": "reached" if c.collision_free else "failed", "outcome_reason": "" if c.collision_free else "collision",
            "object_collided": not c.collision_free, "robot_collided": not f.collision_free,
            "robot_clearance": float(f.robot_clearance), "formation_success": bool(f.collision_free),
            "min_clearance": float(c.min_clearance), "time": float("nan"),
            "path_length": _path_length(r.optimized), "replans": 0, "hit_x": float(hit[0]), "hit_y": float(hit[1])}


def _run_closed_loop(sc, method: str, sensing: str = DEFAULT_SENSING) -> Dict[str, Any]:
    scene = sc.scene(method)
    apply_latency_coefficients(scene, method)
    sim = _core.Simulator(scene)
    res = sim.run()
    ok = bool(res.reached_goal) and not res.collided and not res.dropped
    failure = "" if ok else ("collision" if res.collided else "dropped" if res.dropped else
                             "blocked" if res.outcome == "blocked" else "timeout" if res.timed_out else
                             "gave_up" if any(e.kind == _core.EventKind.gave_up for e in res.events) else "stopped")
    hits = [e.position for e in res.events if getattr(e.kind, "name", str(e.kind)).endswith("collision")]
    hit = np.asarray(hits[0], dtype=float) if hits else np.full(2, np.nan)
    return {"success": ok, "failure": failure, "outcome": str(res.outcome), "outcome_reason": str(res.outcome_reason),
            "object_collided": bool(res.object_collided), "robot_collided": bool(res.robot_collided),
            "min_clearance": float(res.min_clearance), "time": float(res.time),
            "path_length": float(res.path_length), "replans": int(res.replans), "hit_x": float(hit[0]),
            "hit_y": float(hit[1]), "mover_hits": int(res.mover_hits), "mover_walk_ins": int(res.mover_walk_ins),
            "min_person_distance": float(res.min_person_distance), "min_mover_distance": float(res.min_mover_distance),
            "time_stopped": float(res.time_stopped), "time_to_goal": float(res.time_to_goal),
            "gave_way": int(res.gave_way)}


def evaluate_scene(fam: Family, index: int, methods: Sequence[str], mode: str, seed: int,
                   witness: bool = True, sensing: str = DEFAULT_SENSING) -> List[Dict[str, Any]]:
    """One row per method for scene ``index`` (a scene that cannot be built gives rows with failure 'scene_error').
    ``witness=False`` skips the feasibility oracle (``feasible`` and ``oracle`` are then None; the tuner's trials).
    ``feasible`` is the SE(2) oracle's verdict on the true geometry (:mod:`.oracle`): True when it is
    ``feasible``, False when ``infeasible`` or ``undecided`` (the ``oracle`` column tells which).
    ``sensing``: ``realistic`` or ``ideal`` (evaluation/sensing.py)."""

    t0 = time.perf_counter()
    base = {"family": fam.name, "scene": int(index), "mode": mode}
    try:
        gs = fam.scene(index, seed)
        apply_sensing(gs.raw, sensing)
        sc = gs.scenario()
        truth = truth_of(sc)
        w = classify(sc.scene(), ORACLE_BUDGET) if witness else None
        pre = sc.preplanned()
        cpre = _core.certify_path(np.ascontiguousarray(pre.object_poses), sc.object["length"], sc.object["width"], truth)
        base.update(seed=gs.seed, feasible=(w.verdict == "feasible") if w else None, witness=w.how if w else "",
                    witness_clearance=float("nan"), **(w.row() if w else {"oracle": None}),
                    preplanned_clearance=float(cpre.min_clearance),
                    **{f"param_{k}": v for k, v in gs.params.items()})
    except Exception as e:  # noqa: BLE001 - recorded, not raised: one bad scene must not stop thousands
        return [dict(base, method=m, success=False, failure="scene_error", error=f"{type(e).__name__}: {e}",
                     wall_time=time.perf_counter() - t0) for m in methods]
    setup = time.perf_counter() - t0
    rows = []
    for m in methods:
        t1 = time.perf_counter()
        try:
            out = (_run_optimize if mode == "optimize" else _run_closed_loop)(sc, m, sensing)
            out["error"] = ""
        except Exception as e:  # noqa: BLE001
            out = {"success": False, "failure": "error", "error": f"{type(e).__name__}: {e}"}
        rows.append(dict(base, method=m, **out, wall_time=time.perf_counter() - t1 + setup / len(methods)))
    return rows


def run_chunk(family_raw: Dict[str, Any], source: str, base_dir: str, indices: Sequence[int],
              methods: Sequence[str], mode: str, seed: int, witness: bool = True,
              sensing: str = DEFAULT_SENSING) -> List[Dict[str, Any]]:
    """A worker's task: the rows of a chunk of scenes (the family is re-parsed on the worker)."""
    fam = parse_family(family_raw, source=source, base_dir=base_dir)
    rows: List[Dict[str, Any]] = []
    for i in indices:
        rows.extend(evaluate_scene(fam, i, methods, mode, seed, witness, sensing))
    return rows


# --------------------------------------------------------------------------- storage
def results_frame(rows: List[Dict[str, Any]]):
    pd = optional_module("pandas")

    df = pd.DataFrame(rows)
    if len(df):
        df = df.sort_values(["scene", "method"], kind="stable").reset_index(drop=True)
        first = [c for c in COLUMNS if c in df.columns]
        df = df[first + sorted(c for c in df.columns if c not in first)]
    return df


#: what a chunk records and a resume compares (docs/reliability.md)
CHUNK_SETTINGS = ("family_hash", "seed", "methods", "mode", "sensing", "version")


def chunk_settings(config: Dict[str, Any]) -> Dict[str, str]:
    """The settings a chunk's rows depend on: family file hash, seed, methods, mode, sensing, code version."""
    import hashlib

    raw = json.dumps(config.get("family_file_raw"), sort_keys=True, default=str).encode()
    return {"family_hash": hashlib.sha256(raw).hexdigest()[:16], "seed": str(config["seed"]),
            "methods": ",".join(config["methods"]), "mode": str(config["mode"]),
            "sensing": str(config.get("sensing", DEFAULT_SENSING)), "version": str(_core.__version__)}


def _write_chunk(out: Path, indices: Sequence[int], rows, settings: Dict[str, str]) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    from ..safe_io import atomic_path

    table = pa.Table.from_pandas(results_frame(rows), preserve_index=False)
    meta = dict(table.schema.metadata or {})
    meta[b"hyperspring"] = json.dumps(settings, sort_keys=True).encode()
    d = out / "chunks"
    with atomic_path(d / f"chunk_{indices[0]:07d}_{indices[-1]:07d}.parquet") as tmp:  # a chunk is there or not
        pq.write_table(table.replace_schema_metadata(meta), tmp)


def _chunk_problem(f: Path, settings: Dict[str, str]) -> str:
    """Why chunk ``f`` cannot be trusted by a run with ``settings`` ("" if it can)."""
    import pyarrow.parquet as pq

    try:
        meta = pq.read_schema(f).metadata or {}
    except (OSError, ValueError) as e:
        return f"cannot be read ({type(e).__name__}: {e})"
    try:
        recorded = json.loads(meta.get(b"hyperspring", b"null"))
    except ValueError:
        recorded = None
    if not isinstance(recorded, dict):
        return "records no settings (written by an older version)"
    diff = [f"{k} {recorded.get(k)!r} (this run: {settings[k]!r})" for k in CHUNK_SETTINGS
            if recorded.get(k) != settings[k]]
    return ("was computed with other settings: " + "; ".join(diff)) if diff else ""


def _done_scenes(out: Path, settings: Dict[str, str]) -> set:
    """The scenes of the chunks in ``out/chunks``; ValueError naming a chunk whose settings differ."""
    import pandas as pd

    done: Set[int] = set()
    for f in sorted((out / "chunks").glob("chunk_*.parquet")):
        problem = _chunk_problem(f, settings)
        if problem:
            raise ValueError(f"{f}: {problem}; its rows are not reused: use another --out folder or delete "
                             f"{out / 'chunks'}")
        done.update(int(s) for s in pd.read_parquet(f, columns=["scene"])["scene"].unique())
    return done


def _check_run(out: Path, config: Dict[str, Any]) -> None:
    from ..safe_io import atomic_write_text, read_text

    f = out / "run.json"
    if f.is_file():
        try:
            old = json.loads(read_text(f, "run file"))
        except ValueError as e:
            raise ValueError(f"{f}: not a complete run file ({e}); delete it to start over "
                             "(chunks are checked against their own settings)") from None
        if not isinstance(old, dict):
            raise ValueError(f"{f}: not a run file (expected a JSON object)")
        keys = ("family", "family_file_raw", "methods", "seed", "mode", "sensing")
        if any(old.get(k) != config.get(k) for k in keys):
            raise ValueError(f"{out}: holds a run with other settings ({', '.join(f'{k}={old.get(k)!r}' for k in keys[2:])}"
                             f", family {old.get('family')!r}); use another --out folder")
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(f, json.dumps(config, indent=2, default=str))


class Progress:
    """A one-line progress bar on a stream: scenes done, rate, ETA."""

    def __init__(self, total: int, done: int = 0, stream=sys.stderr, enabled: bool = True):
        self.total, self.done, self.start_done = total, done, done
        self.stream, self.enabled, self.t0 = stream, enabled, time.perf_counter()

    def update(self, n: int) -> None:
        self.done += n
        if not self.enabled:
            return
        el = time.perf_counter() - self.t0
        rate = (self.done - self.start_done) / el if el > 0 else 0.0
        eta = (self.total - self.done) / rate if rate > 0 else float("inf")
        width = 30
        fill = int(width * self.done / max(1, self.total))
        eta_s = f"{eta // 60:.0f}m{eta % 60:02.0f}s" if math.isfinite(eta) else "?"
        self.stream.write(f"\r[{'#' * fill}{'-' * (width - fill)}] {self.done}/{self.total} scenes  "
                          f"{rate:.2f} scenes/s  ETA {eta_s}  ")
        if self.done >= self.total:
            self.stream.write("\n")
        self.stream.flush()


# --------------------------------------------------------------------------- the run
def _chunks(todo: List[int], size: int) -> List[List[int]]:
    return [todo[i:i + size] for i in range(0, len(todo), size)]


def dask_client(workers: Optional[int], scheduler: Optional[str]):
    Client = optional_module("dask.distributed").Client
    LocalCluster = optional_module("dask.distributed").LocalCluster

    if scheduler:
        return Client(scheduler), None
    n = workers or os.cpu_count() or 1
    with children_start_deaf():  # the workers start with Ctrl-C blocked, then ignore it (worker_init)
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",
                               silence_logs=40, preload=["hyperspring.evaluation.worker_init"])
        return Client(cluster), cluster


def evaluate(family, *, methods: Sequence[str] = METHODS, n: int = 100, seed: Optional[int] = None,
             mode: str = "optimize", out, workers: Optional[int] = None, scheduler: Optional[str] = None,
             chunk_size: Optional[int] = None, progress: bool = True, profile=None,
             seed_role: str = "dev", sensing: str = DEFAULT_SENSING) -> Dict[str, Any]:
    """Run scenes 0..n-1 of a family with each method; write ``out/results.parquet`` and ``out/summary.json``.

    Parameters
    ----------
    family : path or Family
        A family file (docs/evaluation.md) or a loaded :class:`Family`.
    methods : names from ``none``, ``baseline``, ``hyperelliptic``.
    n, seed : number of scenes; family seed (default: the file's ``seed``).
    mode : ``optimize`` (the optimiser alone, certified) or ``closed_loop`` (the Box2D simulation).
    out : folder; a rerun with the same settings resumes, skipping the scenes already done.
    workers : LocalCluster worker processes (default: one per core); ``scheduler``: address of an existing
        Dask scheduler (e.g. ``tcp://host:8786``) instead.
    chunk_size : scenes per task (default: about 4 tasks per worker, at most 50 scenes).
    profile : a coefficient profile file (docs/tuning.md) every scene names in ``method.profile``;
        ``methods`` must then be the profile's method alone.
    seed_role : ``dev`` (default: any seed but the family's test seed) or ``test`` (the family's test
        seed alone, :mod:`.seeds`); recorded in run.json and summary.json.
    sensing : ``realistic`` (default: drift, laser noise, sensed points, charged correction latency) or
        ``ideal`` (none of them; ``hyperspring evaluate --ideal``): evaluation/sensing.py. Recorded in
        summary.json and in every chunk (a resume never mixes the two).

    Returns the summary (also in summary.json).
    """
    fam = family if isinstance(family, Family) else load_family(family)
    methods = list(methods)
    if profile is not None:
        fam = _with_profile(fam, profile, methods)
    for m in methods:
        if m not in METHODS + OPTIONAL_METHODS:
            raise FamilyError(f"--methods: expected names from {', '.join(METHODS + OPTIONAL_METHODS)}, got {m!r}")
    if mode not in MODES:
        raise FamilyError(f"--mode: expected one of {', '.join(MODES)}, got {mode!r}")
    if mode == "optimize" and set(methods) & set(CLOSED_LOOP_ONLY):
        raise FamilyError(f"--methods: {', '.join(CLOSED_LOOP_ONLY)} replans in the closed loop; use --mode closed_loop")
    if n < 1:
        raise FamilyError(f"--n: expected a positive number of scenes, got {n}")
    check_sensing(sensing)
    seed = fam.seed if seed is None else int(seed)
    check_seed_role(fam.name, seed, seed_role)
    out = Path(out)
    config = {"family": fam.name, "kind": fam.kind, "family_file": fam.source, "family_file_raw": fam.raw, "family_dir": str(fam.base_dir),
              "methods": methods, "seed": seed, "mode": mode, "seed_role": seed_role,
              "oracle_budget": ORACLE_BUDGET.describe(), "sensing": sensing}
    _check_run(out, config)
    settings = chunk_settings(config)
    done = {s for s in _done_scenes(out, settings) if s < n} if (out / "chunks").is_dir() else set()
    todo = [i for i in range(n) if i not in done]
    t0 = time.perf_counter()
    nworkers = 0
    if todo:
        client, cluster = dask_client(workers, scheduler)
        try:
            nworkers = len(client.scheduler_info().get("workers", {})) or (workers or 1)
            size = chunk_size or max(1, min(50, math.ceil(len(todo) / (4 * nworkers))))
            _submit_all(client, fam, _chunks(todo, size), methods, mode, seed, out,
                        Progress(n, len(done), enabled=progress), settings, sensing)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    return _finish(out, fam, config, n, nworkers, time.perf_counter() - t0, len(todo), summarize)


def _with_profile(fam: Family, profile, methods: Sequence[str]) -> Family:
    """The family whose scenes name ``profile`` in ``method.profile`` (checked: one method, the profile's)."""

    p = load_profile(profile)
    if list(methods) != [p.method]:
        raise FamilyError(f"--profile {p.source}: tuned for {p.method}; --methods must be {p.method} alone, "
                          f"got {','.join(methods)}")
    return parse_family(family_with_profile(fam.raw, p), source=fam.source, base_dir=fam.base_dir)


def _submit_all(client, fam, chunks, methods, mode, seed, out, bar, settings, sensing) -> None:
    as_completed = optional_module("dask.distributed").as_completed

    futures = {client.submit(run_chunk, fam.raw, fam.source, str(fam.base_dir), c, methods, mode, seed, True,
                             sensing, pure=False): c for c in chunks}
    for fut in as_completed(futures):
        c = futures[fut]
        _write_chunk(out, c, fut.result(), settings)
        bar.update(len(c))


def _finish(out: Path, fam, config, n, nworkers, elapsed, ran, summarize) -> Dict[str, Any]:
    pd = optional_module("pandas")

    from ..safe_io import atomic_path, atomic_write_text

    frames = [pd.read_parquet(f) for f in sorted((out / "chunks").glob("chunk_*.parquet"))]
    df = results_frame(pd.concat(frames, ignore_index=True).to_dict("records")) if frames else results_frame([])
    df = df[df["scene"] < n].reset_index(drop=True)
    with atomic_path(out / "results.parquet") as tmp:
        df.to_parquet(tmp, index=False)
    summary = summarize(df)
    summary.update(config={k: v for k, v in config.items() if k != "family_file_raw"}, n=int(n),
                   workers=int(nworkers), wall_seconds_this_run=round(elapsed, 3), scenes_run_this_run=int(ran),
                   scenes_per_second=round(ran / elapsed, 4) if ran and elapsed > 0 else None)
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=2, default=json_default))
    return summary


def json_default(v):
    if isinstance(v, (np.integer,)):
        return int(v)
    if isinstance(v, (np.floating,)):
        return float(v)
    if isinstance(v, np.bool_):
        return bool(v)
    return str(v)
