"""The `adaptive` correction on a family's scenes with a given attempt/time budget
(optimize mode, as `hyperspring evaluate` does it: the same scenes, points and truth), and
with each option switched off. Prints success (object and robot discs against the truth)
with Wilson intervals. Usage:
    python benchmarks/adaptive_budget.py FAMILY.yaml --n N --seed S --budget SECONDS --attempts K [--off OPTION]
(an option name from AdaptiveSettings' switches, or check_every: end-only self-checks)
        [--failures-of RUN_DIR]
--failures-of re-runs only the scenes where `adaptive` failed in an evaluation folder
(`hyperspring evaluate ... --out RUN_DIR`, same family and seed), e.g. with a larger budget.
"""
import argparse

import numpy as np

import hyperspring as hs
from hyperspring.evaluation.families import load_family
from hyperspring.evaluation.stats import wilson
from hyperspring.evaluation.witness import truth_of
from hyperspring.optimize import optimize_scenario


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("family")
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--budget", type=float, default=5.0)
    ap.add_argument("--attempts", type=int, default=24)
    ap.add_argument("--off", default="", help="comma-separated AdaptiveSettings flags to switch off")
    ap.add_argument("--failures-of", default=None, help="evaluation folder: re-run only its adaptive failures")
    a = ap.parse_args()
    fam = load_family(a.family)
    seed = fam.seed if a.seed is None else a.seed
    ok = certified = 0
    attempts, seconds, lengths = [], [], []
    scenes = list(range(a.n))
    if a.failures_of:
        import pandas as pd

        df = pd.read_parquet(f"{a.failures_of}/results.parquet")
        scenes = sorted(int(i) for i in df[(df["method"] == "adaptive") & ~df["success"].astype(bool)]["scene"])
        a.n = len(scenes)
        print(f"re-running the {a.n} adaptive failures of {a.failures_of}: {scenes}")
    for i in scenes:
        sc = fam.scene(i, seed).scenario()
        base = optimize_scenario(sc, "none")  # the harness's sensed points
        pre = sc.preplanned()
        s = sc.optimizer_settings("adaptive")
        s.adaptive.time_budget, s.adaptive.max_attempts = a.budget, a.attempts
        for flag in filter(None, a.off.split(",")):
            setattr(s.adaptive, flag, 0 if flag == "check_every" else False)  # check_every 0: end-only checks
        r = hs.correct_path(sc.potential_object(), pre.P, pre.theta, base.points, method="adaptive", settings=s)
        f = hs.certify_formation(np.ascontiguousarray(r.object_poses), sc.object["length"], sc.object["width"],
                                 sc.supports[0], sc.supports[1], float(sc.robots["radius"]), truth_of(sc))
        ok += bool(f.collision_free)
        certified += r.certified_attempt >= 0
        attempts.append(len(r.attempts))
        seconds.append(r.correction_seconds)
        lengths.append(float(np.linalg.norm(np.diff(r.object_poses[:, :2], axis=0), axis=1).sum()))
    lo, hi = wilson(ok, a.n) if a.n else (float("nan"), float("nan"))
    print(f"{fam.name} seed {seed} n {a.n} budget {a.budget}s attempts<={a.attempts} off=[{a.off}]: "
          f"success {100 * ok / max(a.n, 1):.1f} % [{100 * lo:.1f}, {100 * hi:.1f}] ({ok}/{a.n}), "
          f"self-certified {certified}, median attempts {np.median(attempts):.0f}, "
          f"median correction {1e3 * np.median(seconds):.1f} ms, median path {np.median(lengths):.2f} m")


if __name__ == "__main__":
    main()
