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

from ..registry import EVALUATION_METHODS, default_evaluation_methods
from .families import Family, FamilyError, load_family

MODES = ("optimize", "closed_loop")
#: The methods run by default, and those selectable with --methods only (registry.EVALUATION_METHODS).
METHODS = tuple(default_evaluation_methods())
OPTIONAL_METHODS = tuple(m for m in EVALUATION_METHODS.names() if m not in METHODS)
NONDETERMINISTIC = ("wall_time",)
COLUMNS = ("family", "mode", "scene", "method", "seed", "success", "failure", "min_clearance", "time", "path_length",
           "replans", "wall_time", "feasible", "witness", "witness_clearance", "preplanned_clearance", "hit_x",
           "hit_y", "error", "robot_clearance", "formation_success")        # the only columns that differ between otherwise identical runs


def _path_length(xy: np.ndarray) -> float:
    xy = np.asarray(xy, dtype=float)[:, :2]
    return float(np.sum(np.linalg.norm(np.diff(xy, axis=0), axis=1))) if len(xy) > 1 else 0.0


def _scene(sc, method: str):
    """The C++ Scene of evaluation method ``method``: its scenario method's, configured by a plug-in."""
    entry = EVALUATION_METHODS.get(method, "--methods")
    scene = sc.scene(entry.method)
    if entry.configure is not None:
        entry.configure(scene)
    return scene


def _run_optimize(sc, method: str) -> Dict[str, Any]:
    from ..optimize import optimize_scenario

    from .. import _core
    from .witness import truth_of

    entry = EVALUATION_METHODS.get(method, "--methods")
    if entry.configure is None:
        r = optimize_scenario(sc, entry.method)
    else:
        r = optimize_scenario(sc, entry.method, settings=_scene(sc, method).optimizer)
    c = r.certificate
    hit = np.asarray(c.witness_point, dtype=float) if not c.collision_free else np.full(2, np.nan)
    # Issue 12: the robots' discs against the truth too (object clear but a robot hitting is a failure).
    f = _core.certify_formation(np.ascontiguousarray(r.optimized), sc.object["length"], sc.object["width"],
                                sc.supports[0], sc.supports[1], float(sc.robots["radius"]), truth_of(sc))
    return {"success": bool(c.collision_free), "failure": "" if c.collision_free else "collision",
            "robot_clearance": float(f.robot_clearance), "formation_success": bool(f.collision_free),
            "min_clearance": float(c.min_clearance), "time": float("nan"),
            "path_length": _path_length(r.optimized), "replans": 0, "hit_x": float(hit[0]), "hit_y": float(hit[1])}


def _run_closed_loop(sc, method: str) -> Dict[str, Any]:
    from .. import _core

    sim = _core.Simulator(_scene(sc, method))
    res = sim.run()
    ok = bool(res.reached_goal) and not res.collided and not res.dropped
    failure = "" if ok else ("collision" if res.collided else "dropped" if res.dropped else
                             "timeout" if res.timed_out else "stopped")
    hits = [e.position for e in res.events if getattr(e.kind, "name", str(e.kind)).endswith("collision")]
    hit = np.asarray(hits[0], dtype=float) if hits else np.full(2, np.nan)
    return {"success": ok, "failure": failure, "min_clearance": float(res.min_clearance), "time": float(res.time),
            "path_length": float(res.path_length), "replans": int(res.replans), "hit_x": float(hit[0]),
            "hit_y": float(hit[1])}


def evaluate_scene(fam: Family, index: int, methods: Sequence[str], mode: str, seed: int,
                   witness: bool = True) -> List[Dict[str, Any]]:
    """One row per method for scene ``index`` (a scene that cannot be built gives rows with failure 'scene_error').
    ``witness=False`` skips the feasibility witness (``feasible`` is then None; the tuner's trials)."""
    from .. import _core
    from .witness import find_witness, truth_of

    t0 = time.perf_counter()
    base = {"family": fam.name, "scene": int(index), "mode": mode}
    try:
        gs = fam.scene(index, seed)
        sc = gs.scenario()
        truth = truth_of(sc)
        w = find_witness(gs, sc, truth) if witness else None
        pre = sc.preplanned()
        cpre = _core.certify_path(np.ascontiguousarray(pre.object_poses), sc.object["length"], sc.object["width"], truth)
        base.update(seed=gs.seed, feasible=bool(w.feasible) if w else None, witness=w.how if w else "",
                    witness_clearance=w.clearance if w else float("nan"),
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
            out = (_run_optimize if mode == "optimize" else _run_closed_loop)(sc, m)
            out["error"] = ""
        except Exception as e:  # noqa: BLE001
            out = {"success": False, "failure": "error", "error": f"{type(e).__name__}: {e}"}
        rows.append(dict(base, method=m, **out, wall_time=time.perf_counter() - t1 + setup / len(methods)))
    return rows


def run_chunk(family_raw: Dict[str, Any], source: str, base_dir: str, indices: Sequence[int],
              methods: Sequence[str], mode: str, seed: int, witness: bool = True) -> List[Dict[str, Any]]:
    """A worker's task: the rows of a chunk of scenes (the family is re-parsed on the worker)."""
    from .families import parse_family

    fam = parse_family(family_raw, source=source, base_dir=base_dir)
    rows: List[Dict[str, Any]] = []
    for i in indices:
        rows.extend(evaluate_scene(fam, i, methods, mode, seed, witness))
    return rows


# --------------------------------------------------------------------------- storage
def _frame(rows: List[Dict[str, Any]]):
    import pandas as pd

    df = pd.DataFrame(rows)
    if len(df):
        df = df.sort_values(["scene", "method"], kind="stable").reset_index(drop=True)
        first = [c for c in COLUMNS if c in df.columns]
        df = df[first + sorted(c for c in df.columns if c not in first)]
    return df


def _write_chunk(out: Path, indices: Sequence[int], rows) -> None:
    d = out / "chunks"
    d.mkdir(parents=True, exist_ok=True)
    tmp = d / f".chunk_{indices[0]:07d}_{indices[-1]:07d}.parquet.tmp"
    _frame(rows).to_parquet(tmp, index=False)
    tmp.replace(d / f"chunk_{indices[0]:07d}_{indices[-1]:07d}.parquet")   # atomic: a chunk is there or not


def _done_scenes(out: Path) -> set:
    import pandas as pd

    done: Set[int] = set()
    for f in sorted((out / "chunks").glob("chunk_*.parquet")):
        done.update(int(s) for s in pd.read_parquet(f, columns=["scene"])["scene"].unique())
    return done


def _check_run(out: Path, config: Dict[str, Any]) -> None:
    f = out / "run.json"
    if f.is_file():
        old = json.loads(f.read_text())
        keys = ("family", "family_file_raw", "methods", "seed", "mode")
        if any(old.get(k) != config.get(k) for k in keys):
            raise ValueError(f"{out}: holds a run with other settings ({', '.join(f'{k}={old.get(k)!r}' for k in keys[2:])}"
                             f", family {old.get('family')!r}); use another --out folder")
    out.mkdir(parents=True, exist_ok=True)
    f.write_text(json.dumps(config, indent=2, default=str))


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


def _client(workers: Optional[int], scheduler: Optional[str]):
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",
                           silence_logs=40)
    return Client(cluster), cluster


def evaluate(family, *, methods: Sequence[str] = METHODS, n: int = 100, seed: Optional[int] = None,
             mode: str = "optimize", out, workers: Optional[int] = None, scheduler: Optional[str] = None,
             chunk_size: Optional[int] = None, progress: bool = True, profile=None) -> Dict[str, Any]:
    """Run scenes 0..n-1 of a family with each method; write ``out/results.parquet`` and ``out/summary.json``.

    Parameters
    ----------
    family : path or Family
        A family file (docs/evaluation.md) or a loaded :class:`Family`.
    methods : names from ``registry.evaluation_methods()`` (default: ``METHODS``, the
        registered ones run by default).
    n, seed : number of scenes; family seed (default: the file's ``seed``).
    mode : ``optimize`` (the optimiser alone, certified) or ``closed_loop`` (the Box2D simulation).
    out : folder; a rerun with the same settings resumes, skipping the scenes already done.
    workers : LocalCluster worker processes (default: one per core); ``scheduler``: address of an existing
        Dask scheduler (e.g. ``tcp://host:8786``) instead.
    chunk_size : scenes per task (default: about 4 tasks per worker, at most 50 scenes).
    profile : a coefficient profile file (docs/tuning.md) every scene names in ``method.profile``;
        ``methods`` must then be the profile's method alone.

    Returns the summary (also in summary.json).
    """
    from .stats import summarize

    fam = family if isinstance(family, Family) else load_family(family)
    methods = list(methods)
    if profile is not None:
        fam = _with_profile(fam, profile, methods)
    for m in methods:
        if m not in EVALUATION_METHODS:
            known = default_evaluation_methods() + [n for n in EVALUATION_METHODS if n not in default_evaluation_methods()]
            raise FamilyError(f"--methods: expected names from {', '.join(known)}, got {m!r}")
    if mode not in MODES:
        raise FamilyError(f"--mode: expected one of {', '.join(MODES)}, got {mode!r}")
    if n < 1:
        raise FamilyError(f"--n: expected a positive number of scenes, got {n}")
    seed = fam.seed if seed is None else int(seed)
    out = Path(out)
    config = {"family": fam.name, "kind": fam.kind, "family_file": fam.source, "family_file_raw": fam.raw, "family_dir": str(fam.base_dir),
              "methods": methods, "seed": seed, "mode": mode}
    _check_run(out, config)
    done = {s for s in _done_scenes(out) if s < n} if (out / "chunks").is_dir() else set()
    todo = [i for i in range(n) if i not in done]
    t0 = time.perf_counter()
    nworkers = 0
    if todo:
        client, cluster = _client(workers, scheduler)
        try:
            nworkers = len(client.scheduler_info().get("workers", {})) or (workers or 1)
            size = chunk_size or max(1, min(50, math.ceil(len(todo) / (4 * nworkers))))
            _submit_all(client, fam, _chunks(todo, size), methods, mode, seed, out,
                        Progress(n, len(done), enabled=progress))
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    return _finish(out, fam, config, n, nworkers, time.perf_counter() - t0, len(todo), summarize)


def _with_profile(fam: Family, profile, methods: Sequence[str]) -> Family:
    """The family whose scenes name ``profile`` in ``method.profile`` (checked: one method, the profile's)."""
    from ..profile import load_profile
    from ..tuning.study import family_with_profile
    from .families import parse_family

    p = load_profile(profile)
    if list(methods) != [p.method]:
        raise FamilyError(f"--profile {p.source}: tuned for {p.method}; --methods must be {p.method} alone, "
                          f"got {','.join(methods)}")
    return parse_family(family_with_profile(fam.raw, p), source=fam.source, base_dir=fam.base_dir)


def _submit_all(client, fam, chunks, methods, mode, seed, out, bar) -> None:
    from dask.distributed import as_completed

    futures = {client.submit(run_chunk, fam.raw, fam.source, str(fam.base_dir), c, methods, mode, seed,
                             pure=False): c for c in chunks}
    for fut in as_completed(futures):
        c = futures[fut]
        _write_chunk(out, c, fut.result())
        bar.update(len(c))


def _finish(out: Path, fam, config, n, nworkers, elapsed, ran, summarize) -> Dict[str, Any]:
    import pandas as pd

    frames = [pd.read_parquet(f) for f in sorted((out / "chunks").glob("chunk_*.parquet"))]
    df = _frame(pd.concat(frames, ignore_index=True).to_dict("records")) if frames else _frame([])
    df = df[df["scene"] < n].reset_index(drop=True)
    df.to_parquet(out / "results.parquet", index=False)
    summary = summarize(df)
    summary.update(config={k: v for k, v in config.items() if k != "family_file_raw"}, n=int(n),
                   workers=int(nworkers), wall_seconds_this_run=round(elapsed, 3), scenes_run_this_run=int(ran),
                   scenes_per_second=round(ran / elapsed, 4) if ran and elapsed > 0 else None)
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=_json_default))
    return summary


def _json_default(v):
    if isinstance(v, (np.integer,)):
        return int(v)
    if isinstance(v, (np.floating,)):
        return float(v)
    if isinstance(v, np.bool_):
        return bool(v)
    return str(v)
