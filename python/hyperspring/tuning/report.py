"""The report of a tuning run: paper and tuned coefficients side by side, their success on the
training split, the held-out test split and the other families (Wilson 95 %), and the plots of
the optimisation history, the Pareto front and the parameter importances (``OUT/report.md``).
``hyperspring report OUT`` writes it for a folder of ``hyperspring tune``."""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Dict, List

from ..evaluation.report import format_rate
from .._optional import optional_module
from ..safe_io import atomic_write_text, read_json, save_figure


def _flat(section: Dict[str, Dict[str, Any]]) -> Dict[str, Any]:
    return {f"{sec}.{k}": v for sec, vals in section.items() for k, v in vals.items()}


def _val(v) -> str:
    return f"{v:.4g}" if isinstance(v, float) else str(v)


def comparison(summary: Dict[str, Any]) -> List[str]:
    """The Markdown tables: coefficients, then success per split (paper | tuned)."""
    c = summary["coefficients"]
    paper, tuned = _flat(c["paper"]), _flat(c["tuned"])
    md = [f"## {summary['family']}: {summary['method']} coefficients, paper vs tuned ({summary['mode']})", "",
          f"Study `{summary['study']}` ({summary['trials_finished']} finished trials), chosen trial "
          f"{summary['chosen_trial']}; family seed {summary['seed']}; training scenes "
          f"[{summary['split']['train'][0]}, {summary['split']['train'][1]}), test scenes "
          f"[{summary['split']['test'][0]}, {summary['split']['test'][1]}).", "",
          "| coefficient | paper | tuned |", "|---|---|---|"]
    md += [f"| `{k}` | {_val(paper.get(k, '—'))} | {_val(tuned.get(k, '—'))} |" for k in sorted(set(paper) | set(tuned))]
    md += ["", "| scenes | paper: success (all) | tuned: success (all) | paper: feasible only | tuned: feasible only |",
           "|---|---|---|---|---|"]
    tr = summary["train"]
    md.append(f"| training split ({summary['family']}) | {format_rate(tr['paper']) if tr.get('paper') else '—'} | "
              f"{format_rate(tr['tuned'])} | — | — |")
    t = summary["test"]
    md.append(f"| **test split ({summary['family']})** | {format_rate(t['paper']['all'])} | {format_rate(t['tuned']['all'])} | "
              f"{format_rate(t['paper']['feasible'])} | {format_rate(t['tuned']['feasible'])} |")
    for name, r in summary.get("cross", {}).items():
        md.append(f"| other family: {name} | {format_rate(r['paper']['all'])} | {format_rate(r['tuned']['all'])} | "
                  f"{format_rate(r['paper']['feasible'])} | {format_rate(r['tuned']['feasible'])} |")
    return md


def _plots(study, out: Path) -> List[str]:
    matplotlib = optional_module("matplotlib")
    matplotlib.use("Agg")
    plt = optional_module("matplotlib.pyplot")
    optuna = optional_module("optuna")

    trials = study.get_trials(deepcopy=False)
    done = [t for t in trials if t.state == optuna.trial.TrialState.COMPLETE]
    pruned = [t for t in trials if t.state == optuna.trial.TrialState.PRUNED]
    md = []
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.plot([t.number for t in done], [t.values[0] for t in done], "o", label="complete")
    ax.plot([t.number for t in pruned], [t.user_attrs.get("stage1", {}).get("rate", float("nan")) for t in pruned],
            "x", color="tab:red", label="pruned (stage-1 rate)")
    best, xs, ys = -1.0, [], []
    for t in sorted(done, key=lambda t: t.number):
        best = max(best, t.values[0])
        xs.append(t.number)
        ys.append(best)
    ax.step(xs, ys, where="post", color="k", lw=1, label="best so far")
    ax.set_xlabel("trial")
    ax.set_ylabel("training success rate")
    ax.set_ylim(-0.02, 1.02)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, out / "history.png", dpi=100)
    plt.close(fig)
    md.append("![optimisation history](history.png)")
    if done:
        front = {t.number for t in study.best_trials}
        fig, ax = plt.subplots(figsize=(6.4, 3.6))
        ax.plot([t.values[1] for t in done], [t.values[0] for t in done], "o", alpha=0.5, label="trials")
        f = sorted((t for t in done if t.number in front), key=lambda t: t.values[1])
        ax.plot([t.values[1] for t in f], [t.values[0] for t in f], "o-", color="tab:red", label="Pareto front")
        ax.set_xlabel("mean path length [m] (minimise)")
        ax.set_ylabel("training success rate (maximise)")
        ax.legend(fontsize=8)
        fig.tight_layout()
        save_figure(fig, out / "pareto.png", dpi=100)
        plt.close(fig)
        md.append("![Pareto front](pareto.png)")
    md += _importance_plot(study, done, out)
    return md


def _importance_plot(study, done, out: Path) -> List[str]:
    plt = optional_module("matplotlib.pyplot")
    optuna = optional_module("optuna")

    if len(done) < 4:
        return ["(parameter importances need at least 4 completed trials)"]
    try:
        # PED-ANOVA (Optuna's own, no scikit-learn; fANOVA would need it), on the completed trials
        import warnings

        with warnings.catch_warnings():   # its notice that it ranks for low target values: hence the minus
            warnings.simplefilter("ignore", UserWarning)
            imp = optuna.importance.get_param_importances(study, target=lambda t: -t.values[0],
                                                          evaluator=optuna.importance.PedAnovaImportanceEvaluator())
    except (RuntimeError, ValueError, ImportError) as e:   # e.g. every trial with the same success rate
        return [f"(parameter importances not computed: {e})"]
    atomic_write_text(out / "importances.json", json.dumps(imp, indent=2))
    fig, ax = plt.subplots(figsize=(6.4, 3.2))
    names = list(imp)[::-1]
    ax.barh(names, [imp[n] for n in names])
    ax.set_xlabel("importance for the training success rate (PED-ANOVA)")
    fig.tight_layout()
    save_figure(fig, out / "importances.png", dpi=100)
    plt.close(fig)
    return ["![parameter importances](importances.png)"]


def tune_report(folder, plots: bool = True) -> str:
    """Read ``folder/tune.json`` (and the study for the plots); write ``folder/report.md``; return it."""
    optuna = optional_module("optuna")

    d = Path(folder)
    summary = read_json(d / "tune.json", "tuning summary")
    md = comparison(summary)
    if plots:
        study = optuna.load_study(study_name=summary["study"], storage=summary["storage"])
        md += ["", "### plots", ""] + _plots(study, d)
    md += ["", f"Profile: `{Path(summary['profile']).name}`; per-split folders (`hyperspring report DIR`): "
           + ", ".join(f"`{p.name}`" for p in sorted(d.iterdir()) if (p / "results.parquet").is_file())]
    text = "\n".join(md) + "\n"
    atomic_write_text(d / "report.md", text)
    return text
