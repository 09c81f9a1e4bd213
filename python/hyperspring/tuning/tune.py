"""``tune()``: the whole of ``hyperspring tune`` (docs/tuning.md).

1. Study: create or resume the Optuna study (storage: ``sqlite:///OUT/study.db`` by default), the
   paper's coefficients enqueued as its first trial; run trials on Dask until it holds ``trials``
   finished ones (:class:`~hyperspring.tuning.runner.TrialLoop`).
2. Choice: of the completed trials, the highest training success; ties: shorter mean path.
3. Held-out: the chosen and the paper's coefficients on the test split, and on each ``cross`` family.
4. Output: ``OUT/profile.yaml`` (read back through the C++ loader), ``OUT/tune.json``, the report.
"""
from __future__ import annotations

import contextlib
import hashlib
import json
import math
import os
from pathlib import Path
from typing import Any, Dict, Iterator, List, Optional, Sequence

from ..evaluation.families import Family, load_family, parse_family
from ..evaluation.harness import MODES, dask_client
from ..safe_io import atomic_write_text
from .heldout import record, run_split
from .spaces import space
from .study import COEFF_SECTIONS, DIRECTIONS, TEST_OFFSET, family_with_method, family_with_profile, splits
from ..profile import profile_dict, write_profile
from .report import tune_report
from .runner import TrialLoop, recover_stale
import warnings
from .._optional import optional_module


@contextlib.contextmanager
def storage_errors(storage: str) -> Iterator[None]:
    """A database error of the study's storage (read-only folder, full disk) as an OSError naming it."""
    try:
        yield
    except Exception as e:  # noqa: BLE001 -- only the storage's own error types are turned into OSError
        mod = type(e).__module__
        if not (mod.startswith("sqlalchemy") or mod.startswith("optuna.storages") or mod.startswith("sqlite3")
                or type(e).__name__ == "StorageInternalError"):
            raise
        cause = getattr(e, "orig", None) or e.__cause__ or e
        raise OSError(f"study storage {storage}: cannot be read or written ({type(cause).__name__}: "
                      f"{str(cause).splitlines()[0] if str(cause) else ''})") from None


def open_study(storage: str, name: str, config: Dict[str, Any], seed: int):
    """Create or load the study; a study made with other settings (family, method, split, mode) is refused."""
    optuna = optional_module("optuna")

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    sampler = optuna.samplers.TPESampler(seed=seed, multivariate=True, constant_liar=True,
                                         n_startup_trials=8)
    study = optuna.create_study(study_name=name, storage=storage, directions=list(DIRECTIONS), sampler=sampler,
                                load_if_exists=True)
    old = study.user_attrs.get("hyperspring")
    if old is None:
        study.set_user_attr("hyperspring", config)
        with warnings.catch_warnings():   # experimental in Optuna 5.0; only names the objectives
            warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
            study.set_metric_names(["success_rate", "path_length_mean_m"])
    elif {k: old.get(k) for k in config} != config:
        diff = ", ".join(f"{k}: {old.get(k)!r} ≠ {v!r}" for k, v in config.items() if old.get(k) != v)
        raise ValueError(f"study {name!r} in {storage} was made with other settings ({diff}); "
                         "use another --study name or --storage")
    return study


def choose(study) -> Any:
    """The completed trial with the highest success rate; ties: the shorter mean path, then the earlier."""
    optuna = optional_module("optuna")

    done = study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))
    if not done:
        raise RuntimeError(f"study {study.study_name!r} has no completed trial")
    return min(done, key=lambda t: (-t.values[0], t.values[1], t.number))


def _config(fam: Family, method: str, n_train: int, stage1: int, seed: int, mode: str) -> Dict[str, Any]:
    digest = hashlib.sha256(json.dumps(fam.raw, sort_keys=True, default=str).encode()).hexdigest()[:16]
    return {"family": fam.name, "family_sha": digest, "method": method, "n_train": n_train, "stage1": stage1,
            "seed": seed, "mode": mode}


def tune(family, *, method: str = "hyperelliptic", trials: int = 30, n_train: int = 100, n_test: int = 500,
         seed: int = 0, storage: Optional[str] = None, study: Optional[str] = None, workers: Optional[int] = None,
         scheduler: Optional[str] = None, out, mode: str = "optimize", prune_fraction: float = 0.3,
         cross: Sequence = (), n_cross: Optional[int] = None, chunk: int = 25, progress: bool = True,
         evaluate_only: bool = False, witness: bool = False) -> Dict[str, Any]:
    """Tune ``method``'s coefficients on ``family`` (a file or Family); see the module doc and docs/tuning.md.

    Returns the summary written to ``out/tune.json``; the profile is ``out/profile.yaml``.
    """
    fam = family if isinstance(family, Family) else load_family(family)
    sp = space(method)
    if mode not in MODES:
        raise ValueError(f"--mode: expected one of {', '.join(MODES)}, got {mode!r}")
    if trials < 1:
        raise ValueError(f"--trials: expected a positive number, got {trials}")
    if not 0.0 < prune_fraction <= 1.0:
        raise ValueError(f"--prune-fraction: expected a number in (0, 1], got {prune_fraction}")
    split = splits(n_train, n_test)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    storage = storage or f"sqlite:///{out / 'study.db'}"   # as given: relative to the working directory
    name = study or f"{fam.name}-{method}-{mode}-seed{seed}"
    stage1 = max(1, min(n_train, math.ceil(prune_fraction * n_train)))
    with storage_errors(storage):
        st = open_study(storage, name, _config(fam, method, n_train, stage1, seed, mode), seed)
        if not st.trials:
            st.enqueue_trial(sp.paper(), user_attrs={"paper": True})
        redone = recover_stale(st)
    client, cluster = dask_client(workers, scheduler)
    try:
        with storage_errors(storage):
            nworkers = len(client.scheduler_info().get("workers", {})) or (workers or 1)
            if not evaluate_only:
                TrialLoop(st, fam, sp, client, target=trials, n_train=n_train, stage1=stage1, mode=mode, seed=seed,
                          workers=nworkers, chunk=chunk, progress=progress).run()
            summary = _finish(st, fam, sp, client, out, split, seed, mode, storage, cross, n_cross or n_test,
                              (chunk, witness))
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    summary["recovered_trials"] = redone
    atomic_write_text(out / "tune.json", json.dumps(summary, indent=2, default=str))

    tune_report(out)
    return summary


def _trial_record(t) -> Dict[str, Any]:
    k, n = int(t.user_attrs["successes"]), int(t.user_attrs["n"])
    lo, hi = t.user_attrs["ci95"]
    return {"n": n, "successes": k, "rate": k / n, "ci95": [float(lo), float(hi)]}


def _paper_trial(study):
    optuna = optional_module("optuna")

    done = study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))
    return next((t for t in done if t.user_attrs.get("paper")), None)


def _heldout(client, fam: Family, sp, sections: Dict[str, Dict], indices, seed: int, mode: str, out: Path,
             prefix: str, chunk) -> Dict[str, Dict[str, Any]]:
    """Each labelled set of coefficients on the scenes ``indices`` of ``fam``: {label: rates}."""
    res: Dict[str, Dict[str, Any]] = {}
    for label, section in sections.items():
        same = next((k for k in res if sections[k] == section), None)
        if same is not None:   # the tuned coefficients are the paper's: the same scenes give the same rows
            res[label] = res[same]
            continue
        raw = family_with_method(fam.raw, section, sp.method)
        res[label] = run_split(client, raw, fam.source, str(fam.base_dir), list(indices), sp.method, mode, seed,
                               out / f"{prefix}-{label}", label, *chunk)
    return res


def _finish(st, fam, sp, client, out: Path, split, seed, mode, storage, cross, n_cross, chunk) -> Dict[str, Any]:
    best = choose(st)
    tuned = best.user_attrs["method_section"]
    paper = sp.to_method(sp.paper())
    sections = {"paper": paper, "tuned": tuned}
    test = _heldout(client, fam, sp, sections, split["test"], seed, mode, out, "test", chunk)
    success = {"train": _trial_record(best), "test": record(test["tuned"]["all"]),
               "paper_test": record(test["paper"]["all"])}
    pt = _paper_trial(st)
    if pt is not None:
        success["paper_train"] = _trial_record(pt)
    others = {}
    for f in cross:
        cf = f if isinstance(f, Family) else load_family(f)
        idx = range(TEST_OFFSET, TEST_OFFSET + n_cross)
        others[cf.name] = _heldout(client, cf, sp, sections, idx, cf.seed, mode, out, f"cross-{cf.name}", chunk)
        success[cf.name] = record(others[cf.name]["tuned"]["all"])
        success[f"{cf.name}_paper"] = record(others[cf.name]["paper"]["all"])
    optuna = optional_module("optuna")

    finished = len(st.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,
                                                          optuna.trial.TrialState.PRUNED)))
    tuned_on = {"family": fam.name, "family_file": fam.source, "mode": mode, "seed": int(seed),
                "train": {"first": split["train"].start, "count": len(split["train"])},
                "test": {"first": split["test"].start, "count": len(split["test"])},
                "study": st.study_name, "storage": storage, "trial": int(best.number), "trials": finished}
    doc = profile_dict(method=sp.method, coefficients=tuned, tuned_on=tuned_on, success=success,
                       name=f"{fam.name}-{sp.method}",
                       description=f"{sp.method} coefficients tuned by `hyperspring tune` on {len(split['train'])} "
                                   f"training scenes of {fam.name} ({mode}, family seed {seed}); trial "
                                   f"{best.number} of {finished}.")
    prof = write_profile(doc, out / "profile.yaml")
    _check_round_trip(fam, prof, tuned, sp.method, seed)
    return {"study": st.study_name, "storage": storage, "family": fam.name, "method": sp.method, "mode": mode,
            "seed": int(seed), "split": {k: [v.start, v.stop] for k, v in split.items()}, "chosen_trial": best.number,
            "trials_finished": finished, "coefficients": {"paper": paper, "tuned": tuned},
            "train": {"tuned": success["train"], "paper": success.get("paper_train")},
            "test": test, "cross": others, "profile": str(out / "profile.yaml")}


def _check_round_trip(fam: Family, prof, section: Dict, method: str, seed: int) -> None:
    """Scene 0 built through the profile file (C++ ``method.profile``) has the coefficients evaluated."""
    a = parse_family(family_with_method(fam.raw, section, method), fam.source, fam.base_dir).scene(0, seed).scenario()
    b = parse_family(family_with_profile(fam.raw, prof), fam.source, fam.base_dir).scene(0, seed).scenario()
    for what in COEFF_SECTIONS:
        if getattr(a, what) != getattr(b, what):
            raise RuntimeError(f"profile round trip: {what} {getattr(b, what)} differs from the trial's {getattr(a, what)}")
    if a.method != b.method:
        raise RuntimeError(f"profile round trip: method {b.method} differs from {a.method}")
