"""``report``: success tables (Wilson 95 %), per-parameter breakdowns, plots and a gallery of the worst failures."""
from __future__ import annotations

import re
from pathlib import Path
from typing import List

import numpy as np

from ..safe_io import atomic_write_text, read_json, save_figure
from .stats import feasible_mask, bins, oracle_counts, outcome_counts, param_columns, rate, wilson
from .. import _core
from ..optimize import optimize_scenario
from .families import parse_family
from .._optional import optional_module


def format_rate(r) -> str:
    if not r["n"]:
        return "—"
    lo, hi = r["ci95"]
    return f"{100 * r['rate']:.1f} % [{100 * lo:.1f}, {100 * hi:.1f}] ({r['successes']}/{r['n']})"


def _feasible(g):
    return g[feasible_mask(g)]


def success_table(df) -> List[str]:
    """Per method: success over all scenes beside success over the oracle's feasible ones (Wilson 95 %),
    reached / blocked / failed, collisions caused by the object or a robot, failure kinds, clearance."""
    lines = ["| method | success, all scenes | success, feasible scenes | reached / blocked / failed | "
             "collisions (object, robot) | failures | median min clearance [m] |",
             "|---|---|---|---|---|---|---:|"]
    for m, g in df.groupby("method", sort=True):
        fails = ", ".join(f"{k} {v}" for k, v in g["failure"].value_counts().sort_index().items() if k) or "—"
        o = outcome_counts(g)
        err = f" (+{o['errors']} errors)" if o["errors"] else ""
        lines.append(f"| {m} | {format_rate(rate(g['success']))} | {format_rate(rate(_feasible(g)['success']))} | "
                     f"{o['reached']} / {o['blocked']} / {o['failed']}{err} | {_collisions(o)} | {fails} | {g['min_clearance'].median():+.3f} |")
    return lines


_NUMBER = re.compile(r"(?<!E\()(?<![A-Za-z])[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?")  # not the 2 of SE(2)


def outcome_reasons(df) -> List[str]:
    """Why each run that did not reach was blocked or failed, per method: the runs' ``outcome_reason``
    with their numbers replaced by #, most frequent first (a run without a reason: "(no reason given)")."""
    lines = ["| method | outcome | why | runs |", "|---|---|---|---:|"]
    if "outcome" not in df:
        return lines + ["| — | — | results written before outcomes were recorded | — |"]
    for m, g in df.groupby("method", sort=True):
        bad = g[g["outcome"].fillna("").astype(str) != "reached"]
        why = bad["outcome_reason"].fillna("").astype(str) if "outcome_reason" in bad else bad["outcome"].map(str).map(_empty)
        err = bad["error"].fillna("").astype(str) if "error" in bad else why.map(_empty)
        why = why.where(why != "", err).map(lambda w: _NUMBER.sub("#", w) if w else "(no reason given)")
        out = bad["outcome"].fillna("").astype(str).replace("", "error")
        for (o, w), n in _count(zip(out, why)):
            lines.append(f"| {m} | {o} | {w} | {n} |")
    return lines


def _empty(_: str) -> str:
    return ""


def _count(pairs) -> List[tuple]:
    """((outcome, why), count) most frequent first, then by outcome and why."""
    counts: dict = {}
    for p in pairs:
        counts[p] = counts.get(p, 0) + 1
    return sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))


def _collisions(o) -> str:
    if o["object_collisions"] is None:
        return f"{o['collisions']} (not recorded)"
    return f"{o['collisions']} ({o['object_collisions']}, {o['robot_collisions']})"


def oracle_line(df, budget: str = "") -> str:
    """The denominators: how many scenes the SE(2) oracle found feasible, infeasible, or left undecided."""
    c = oracle_counts(df)
    n = int(df["scene"].nunique())
    if "oracle" not in df:
        return (f"{c['feasible']} of {n} scenes with the generator's feasibility witness (results written before the "
                "SE(2) oracle: \"feasible\" is that weaker witness).")
    lo, hi = wilson(c["undecided"], n)
    text = (f"SE(2) feasibility oracle on the true geometry: {c['feasible']} feasible, {c['infeasible']} infeasible, "
            f"{c['undecided']} undecided ({100 * c['undecided'] / max(n, 1):.1f} % [{100 * lo:.1f}, {100 * hi:.1f}])")
    if c["not_run"]:
        text += f", {c['not_run']} not classified (scene errors or no oracle)"
    return text + (f"; budget: {budget}." if budget else ".")


def breakdown(df, col: str) -> List[str]:
    """Success per bin of one parameter, per method, over all and over feasible scenes."""
    labels, lab = bins(df[col])
    methods = sorted(df["method"].unique())
    feas = feasible_mask(df)
    lines = [f"| {col[6:]} | scenes (feasible) | " + " | ".join(f"{m}: all | {m}: feasible" for m in methods) + " |",
             "|---|---:|" + "---|---|" * len(methods)]
    for b in labels:
        sel = lab == b
        cells = []
        for m in methods:
            mm = sel & (df["method"] == m)
            cells += [format_rate(rate(df[mm]["success"])), format_rate(rate(df[mm & feas]["success"]))]
        nsc = df[sel]["scene"].nunique()
        nfe = df[sel & feas]["scene"].nunique()
        lines.append(f"| {b} | {nsc} ({nfe}) | " + " | ".join(cells) + " |")
    return lines


def plot_success(df, col: str, path: Path, title: str = "") -> Path:
    matplotlib = optional_module("matplotlib")
    matplotlib.use("Agg")
    plt = optional_module("matplotlib.pyplot")

    labels, lab = bins(df[col])
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    x = np.arange(len(labels))
    for k, m in enumerate(sorted(df["method"].unique())):
        rs = [rate(df[(lab == b) & (df["method"] == m)]["success"]) for b in labels]
        y = np.array([r["rate"] for r in rs])
        lo = np.array([r["ci95"][0] for r in rs])
        hi = np.array([r["ci95"][1] for r in rs])
        ax.errorbar(x + 0.08 * (k - 1), y, yerr=[np.maximum(y - lo, 0), np.maximum(hi - y, 0)], marker="o", capsize=3, label=m)
    ax.set_xticks(x, labels, rotation=20, fontsize=8)
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel(col[6:])
    ax.set_ylabel("success rate (Wilson 95 %)")
    return _finish(fig, ax, title, path)


def _finish(fig, ax, title: str, path: Path) -> Path:
    """Title, legend, layout; writes the figure to `path` and closes it."""
    plt = optional_module("matplotlib.pyplot")

    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path, dpi=100)
    plt.close(fig)
    return path


def plot_clearance(df, path: Path, title: str = "") -> Path:
    matplotlib = optional_module("matplotlib")
    matplotlib.use("Agg")
    plt = optional_module("matplotlib.pyplot")

    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    vals = df["min_clearance"].dropna()
    edges = np.linspace(max(vals.min(), -1.0), min(vals.max(), 1.0), 40).tolist() if len(vals) else 10
    for m, g in df.groupby("method", sort=True):
        ax.hist(g["min_clearance"].dropna().clip(-1, 1), bins=edges, histtype="step", lw=1.5, label=m)
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_xlabel("min clearance [m] (exact; < 0: penetration)")
    ax.set_ylabel("scenes")
    return _finish(fig, ax, title, path)


def gallery(df, run: dict, path: Path, method: str, count: int = 6) -> Path:
    """The ``count`` worst failures of ``method`` (smallest clearance), re-built from their seeds and re-run."""
    matplotlib = optional_module("matplotlib")
    matplotlib.use("Agg")
    plt = optional_module("matplotlib.pyplot")


    fails = df[(df["method"] == method) & (~df["success"].astype(bool)) & (df["failure"] != "scene_error")]
    worst = fails.sort_values(["min_clearance", "scene"]).head(count)
    raw = run["family_file_raw"]
    fam = parse_family(raw, source=run["family_file"], base_dir=run.get("family_dir", "."))
    cols = 3
    rows = max(1, -(-len(worst) // cols))
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 4.2 * rows), squeeze=False)
    for ax in axes.flat:
        ax.set_axis_off()
    for ax, (_, r) in zip(axes.flat, worst.iterrows()):
        ax.set_axis_on()
        _draw_failure(ax, fam, r, run, method, optimize_scenario)
    fig.tight_layout()
    save_figure(fig, path, dpi=80)
    plt.close(fig)
    return path


def _draw_failure(ax, fam, r, run, method, optimize) -> None:
    from .. import plotting

    sc = fam.scene(int(r["scene"]), run["seed"]).scenario()
    pre = sc.preplanned()
    if run["mode"] == "optimize":
        poses = optimize(sc, method).optimized
    else:
        poses = np.asarray(_core.Simulator(sc.scene(method)).run().object_true)
    hit = np.array([[r["hit_x"], r["hit_y"]]]) if np.isfinite(r.get("hit_x", np.nan)) else None
    plotting.plot_trajectory(ax, sc, poses, method=method, planned=np.asarray(pre.object_poses), collisions=hit,
                             footprints=10, show_legend=False,
                             title=f"scene {int(r['scene'])}: {r['failure']}, clearance {r['min_clearance']:+.3f} m")


def report(folder, *, gallery_method: str = "hyperelliptic", gallery_count: int = 6, plots: bool = True) -> str:
    """Read ``folder/results.parquet``; write ``folder/report.md`` and the PNGs; return the Markdown."""
    pd = optional_module("pandas")

    d = Path(folder)
    if not (d / "results.parquet").is_file():
        raise FileNotFoundError(f"{d}: no results.parquet (run `hyperspring evaluate ... --out {d}` first)")
    df = pd.read_parquet(d / "results.parquet")
    run = read_json(d / "run.json", "run file")
    role = run.get("seed_role", "dev")
    md = [f"## {run['family']} ({run['mode']}): {df['scene'].nunique()} scenes, {role} seed {run['seed']}", "",
          oracle_line(df, run.get("oracle_budget", "")) + " Success with Wilson 95 % intervals over all scenes "
          "and over the feasible ones.", ""]
    md += success_table(df)
    md += ["", "### why not reached", ""] + outcome_reasons(df)
    cols = param_columns(df)
    for c in cols:
        md += ["", f"### by {c[6:]}", ""] + breakdown(df, c)
    if plots:
        title = f"{run['family']} ({run['mode'].replace('_', ' ')}), {df['scene'].nunique()} scenes, seed {run['seed']}"
        md += ["", "### plots", ""]
        for c in cols:
            p = plot_success(df, c, d / f"success_vs_{c[6:]}.png", title)
            md.append(f"![success vs {c[6:]}]({p.name})")
        md.append(f"![clearance]({plot_clearance(df, d / 'clearance.png', title).name})")
        if gallery_method in set(df["method"]) and not df[(df["method"] == gallery_method) & ~df["success"]].empty:
            g = gallery(df, run, d / f"worst_failures_{gallery_method}.png", gallery_method, gallery_count)
            md += ["", f"### worst failures ({gallery_method})", "", f"![worst failures]({g.name})"]
    text = "\n".join(md) + "\n"
    atomic_write_text(d / "report.md", text)
    return text
