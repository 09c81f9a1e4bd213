"""Coefficient tuning with Optuna on Dask, judged on held-out scenes.

A tiny study end to end through a LocalCluster and SQLite storage, its profile read back
by the C++ loader and run in a scenario; a study killed half way and restarted keeps its
earlier trials; the pruning rule; profile errors naming the file and key path.
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

optuna = pytest.importorskip("optuna", reason="hyperspring tune needs optuna (requirements-dev.txt)")

import hyperspring as hs  # noqa: E402
from hyperspring.evaluation import load_family  # noqa: E402
from hyperspring.profile import apply_profile, load_profile, parse_profile  # noqa: E402
from hyperspring.scenario import ScenarioError, load_scenario  # noqa: E402
from hyperspring.tuning import SEARCH_SPACES, TEST_OFFSET, family_with_profile, splits  # noqa: E402
from hyperspring.tuning.runner import should_prune  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CI = ROOT / "scenarios" / "families" / "ci_small.yaml"


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    """A tiny study: 4 trials × 6 training scenes, 4 test scenes, 1 cross family; 2 Dask workers."""
    from hyperspring.tuning import tune

    out = tmp_path_factory.mktemp("tune")
    s = tune(CI, method="hyperelliptic", trials=4, n_train=6, n_test=4, seed=5, out=out, workers=2,
             prune_fraction=0.5, cross=[ROOT / "scenarios" / "families" / "doorway.yaml"], n_cross=3, progress=False)
    return out, s


def test_tiny_study_end_to_end_through_dask_and_sqlite(tiny):
    out, s = tiny
    assert (out / "study.db").is_file()
    study = optuna.load_study(study_name=s["study"], storage=s["storage"])
    states = [t.state for t in study.trials]
    finished = [t for t in study.trials if t.state in (optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.PRUNED)]
    assert len(finished) == 4, states
    first = study.trials[0]
    assert first.user_attrs.get("paper") is True and first.params["n"] == 10 and first.params["B"] == 0.02
    for t in study.trials:
        if t.state == optuna.trial.TrialState.COMPLETE:
            assert t.user_attrs["n"] == 6 and 0 <= t.values[0] <= 1 and t.values[1] > 0
    p = load_profile(out / "profile.yaml")                        # the C++ loader
    assert p.method == "hyperelliptic"
    assert p.tuned_on["train"] == (0, 6) and p.tuned_on["test"] == (TEST_OFFSET, 4)
    assert p.success["test"]["n"] == 4 and p.success["paper_test"]["n"] == 4 and p.success["doorway"]["n"] == 3
    lo, hi = p.success["test"]["ci95"]
    assert lo <= p.success["test"]["rate"] <= hi
    chosen = study.trials[s["chosen_trial"]]
    assert p.coefficients["potential"]["n"] == chosen.params["n"]
    assert p.coefficients["potential"]["d_min"] == pytest.approx(chosen.params["d_max"] + chosen.params["d_gap"])
    assert max(t.values[0] for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE) == chosen.values[0]
    for name in ("report.md", "history.png", "pareto.png", "tune.json"):
        assert (out / name).is_file(), name
    md = (out / "report.md").read_text()
    assert "| coefficient | paper | tuned |" in md and "test split" in md and "other family: doorway" in md
    # the test split's folders are `hyperspring report` folders
    import pandas as pd

    df = pd.read_parquet(out / "test-tuned" / "results.parquet")
    assert sorted(df["scene"]) == list(range(TEST_OFFSET, TEST_OFFSET + 4))
    assert df["success"].sum() == p.success["test"]["successes"]


def test_profile_round_trips_into_a_scenario_run(tiny, tmp_path):
    out, _ = tiny
    p = load_profile(out / "profile.yaml")
    # 1. the CLI's --profile on a shipped scenario: its coefficients replace the file's
    sc = apply_profile(load_scenario(ROOT / "scenarios" / "doorway.yaml"), p)
    assert sc.potential["n"] == p.coefficients["potential"]["n"]
    assert sc.optimizer["k"] == pytest.approx(p.coefficients["optimizer"]["k"])
    assert sc.optimizer["iterations"] == p.coefficients["optimizer"]["iterations"]
    from hyperspring.cli import main

    assert main(["optimize", str(ROOT / "scenarios" / "doorway.yaml"), "--profile", str(out / "profile.yaml"),
                 "--out", str(tmp_path / "opt")]) == 0
    assert (tmp_path / "opt" / "certificate.json").is_file()
    # 2. a scenario naming the profile in method.profile (a family scene, through the C++ loader)
    fam = load_family(CI)
    raw = family_with_profile(fam.raw, p)
    assert raw["scenario"]["method"]["profile"] == p.file
    from hyperspring.evaluation.families import parse_family

    gen = parse_family(raw, fam.source, fam.base_dir).scene(TEST_OFFSET, 5).scenario()
    assert gen.profile_file == p.file and gen.potential["B"] == pytest.approx(p.coefficients["potential"]["B"])
    res = hs.Simulator(gen.with_overrides(quick=True).scene()).run()   # a closed-loop run with the profile
    assert np.isfinite(res.time) and res.time > 0
    # 3. a method other than the profile's is refused
    with pytest.raises(ScenarioError, match="tuned for method hyperelliptic, but --method is baseline"):
        apply_profile(load_scenario(ROOT / "scenarios" / "doorway.yaml"), p, method="baseline")


def test_tiny_adaptive_study_writes_the_adaptive_section_and_round_trips(tmp_path):
    """``adaptive``'s own parameters: 2 trials on 3 training scenes (1 Dask worker), the chosen values in
    the profile's ``coefficients.adaptive``, and that profile in a scenario run."""
    from hyperspring.tuning import tune

    s = tune(CI, method="adaptive", trials=2, n_train=3, n_test=2, seed=4, out=tmp_path / "t", workers=1,
             prune_fraction=1.0, progress=False)
    study = optuna.load_study(study_name=s["study"], storage=s["storage"])
    assert study.trials[0].user_attrs.get("paper") is True
    assert study.trials[0].params == SEARCH_SPACES["adaptive"].paper()
    chosen = study.trials[s["chosen_trial"]]
    p = load_profile(tmp_path / "t" / "profile.yaml")                # the C++ loader
    assert p.method == "adaptive" and set(p.coefficients) == {"adaptive"}
    assert set(p.coefficients["adaptive"]) == set(chosen.params)
    for name, value in chosen.params.items():
        assert p.coefficients["adaptive"][name] == pytest.approx(value), name
    assert isinstance(p.coefficients["adaptive"]["iterations_max"], int)
    # the profile in a scenario run: --profile on a shipped scenario, and method.profile in a family scene
    sc = apply_profile(load_scenario(ROOT / "scenarios" / "doorway.yaml"), p)
    assert sc.method == "adaptive"
    assert {k: sc.adaptive[k] for k in chosen.params} == pytest.approx(p.coefficients["adaptive"])
    assert sc.optimizer_settings().adaptive.iterations_max == p.coefficients["adaptive"]["iterations_max"]
    from hyperspring.cli import main

    prof = str(tmp_path / "t" / "profile.yaml")
    assert main(["optimize", str(ROOT / "scenarios" / "doorway.yaml"), "--profile", prof,
                 "--out", str(tmp_path / "opt")]) == 0
    assert (tmp_path / "opt" / "certificate.json").is_file()
    fam = load_family(CI)
    from hyperspring.evaluation.families import parse_family

    gen = parse_family(family_with_profile(fam.raw, p), fam.source, fam.base_dir).scene(TEST_OFFSET, 4).scenario()
    assert gen.method == "adaptive" and gen.profile_file == p.file
    assert gen.scene().optimizer.adaptive.B_max == pytest.approx(p.coefficients["adaptive"]["B_max"])


def _finished(db: Path, name: str) -> int:
    try:
        st = optuna.load_study(study_name=name, storage=f"sqlite:///{db}")
    except Exception:  # noqa: BLE001 - not created yet
        return 0
    return sum(t.state == optuna.trial.TrialState.COMPLETE for t in st.trials)


def test_killed_study_resumes_with_earlier_trials_kept(tmp_path):
    """A study killed half way (SIGKILL: no clean-up) is resumed by rerunning the same call."""
    code = textwrap.dedent(f"""
        from hyperspring.tuning import tune
        tune({str(CI)!r}, method="baseline", trials=TRIALS, n_train=4, n_test=2, seed=2, out={str(tmp_path)!r},
             workers=1, study="resume", prune_fraction=1.0, progress=False)
    """)
    db = tmp_path / "study.db"
    proc = subprocess.Popen([sys.executable, "-c", code.replace("TRIALS", "200")], start_new_session=True)
    try:
        deadline = time.monotonic() + 300
        while _finished(db, "resume") < 2 and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.5)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)      # the tuner and its LocalCluster workers
        proc.wait()
    before = optuna.load_study(study_name="resume", storage=f"sqlite:///{db}").trials
    kept = {t.number: t.values for t in before if t.state == optuna.trial.TrialState.COMPLETE}
    assert len(kept) >= 2 and proc.returncode != 0, "killed half way (200 trials asked for)"
    target = len(kept) + 2
    subprocess.run([sys.executable, "-c", code.replace("TRIALS", str(target))], check=True, timeout=600)
    after = optuna.load_study(study_name="resume", storage=f"sqlite:///{db}").trials
    done = {t.number: t.values for t in after if t.state == optuna.trial.TrialState.COMPLETE}
    assert len(done) == target
    for number, values in kept.items():                # the earlier trials are kept, unchanged
        assert done[number] == values
    assert not [t for t in after if t.state == optuna.trial.TrialState.RUNNING]
    for t in after:                                    # a trial the kill left running was retried
        if t.state == optuna.trial.TrialState.FAIL:
            assert any(u.user_attrs.get("retry_of") == t.number for u in after)
    assert load_profile(tmp_path / "profile.yaml").tuned_on["trials"] == target


def test_pruning_rule_and_splits():
    assert should_prune(0, 10, 0.5)              # Wilson upper bound of 0/10 is 0.28
    assert not should_prune(3, 10, 0.5)          # 3/10: upper bound 0.60
    assert not should_prune(0, 10, None)         # nothing completed yet
    sp = splits(100, 50)
    assert set(sp["train"]).isdisjoint(sp["test"]) and len(sp["test"]) == 50
    with pytest.raises(ValueError, match="--n-train"):
        splits(0, 5)


def test_search_spaces_hold_the_cpp_parameter_names():
    he = {p.name: p for p in SEARCH_SPACES["hyperelliptic"].params}
    assert set(he) == {"n", "B", "d_max", "d_gap", "k", "iterations", "normalization"}
    section = SEARCH_SPACES["hyperelliptic"].to_method(SEARCH_SPACES["hyperelliptic"].paper())
    assert section == {"potential": {"n": 10, "B": 0.02, "d_max": 1.0, "d_min": 1.25, "normalization": "active"},
                       "optimizer": {"k": 3.0, "iterations": 30}}
    s = hs.OptimizerSettings()                   # the paper's values are the C++ defaults
    assert (s.k, s.iterations, s.baseline_radius, s.baseline_k) == (3.0, 30, 0.6, 0.05)
    assert SEARCH_SPACES["baseline"].to_method(SEARCH_SPACES["baseline"].paper()) == {
        "baseline": {"radius": 0.6, "k": 0.05}, "optimizer": {"k": 3.0}}
    ad = SEARCH_SPACES["adaptive"]                # its "paper" values are the C++ AdaptiveSettings defaults
    defaults = hs.AdaptiveSettings()
    assert ad.to_method(ad.paper()) == {"adaptive": {p.name: getattr(defaults, p.name) for p in ad.params}}
    for p in ad.params:                          # every range's ends pass the C++ validation (the constructor's)
        for value in (p.low, p.high):
            checked = hs.OptimizerSettings(adaptive=hs.AdaptiveSettings(**{p.name: value}))
            assert getattr(checked.adaptive, p.name) == value


GOOD = """format: hyperspring-profile/1
method: baseline
coefficients: {baseline: {radius: 0.4, k: 0.1}, optimizer: {k: 2.0}}
tuned_on: {family: doorway, mode: optimize, seed: 1, train: {first: 0, count: 10}, test: {first: 1000000, count: 10}}
success:
  train: {n: 10, successes: 5, rate: 0.5, ci95: [0.24, 0.76]}
  test: {n: 10, successes: 4, rate: 0.4, ci95: [0.17, 0.69]}
"""


def test_profile_errors_name_file_and_key():
    assert parse_profile(GOOD, "g.yaml").coefficients == {"baseline": {"radius": 0.4, "k": 0.1}, "optimizer": {"k": 2.0}}
    with pytest.raises(ScenarioError, match=r"^b.yaml: coefficients.baseline.radius must be finite and > 0, got -1$"):
        parse_profile(GOOD.replace("radius: 0.4", "radius: -1"), "b.yaml")
    with pytest.raises(ScenarioError, match=r"^b.yaml: coefficients.potential: is not a coefficient of method baseline"):
        parse_profile(GOOD.replace("{baseline: {radius: 0.4, k: 0.1}", "{potential: {n: 4}"), "b.yaml")
    with pytest.raises(ScenarioError, match=r"^b.yaml: success.test.rate: expected successes / n \(0.4\), got 0.9"):
        parse_profile(GOOD.replace("rate: 0.4,", "rate: 0.9,"), "b.yaml")
    with pytest.raises(ValueError, match="--methods must be hyperelliptic alone"):
        from hyperspring.evaluation import evaluate

        p = Path(os.environ.get("TMPDIR", "/tmp")) / "hs_profile_methods.yaml"
        p.write_text(GOOD.replace("method: baseline", "method: hyperelliptic").replace(
            "{baseline: {radius: 0.4, k: 0.1}, optimizer: {k: 2.0}}", "{optimizer: {k: 2.0}}"))
        evaluate(CI, methods=["baseline"], n=1, out=Path(os.environ.get("TMPDIR", "/tmp")) / "hs_nowhere", profile=p)


@pytest.mark.parametrize("path", sorted((ROOT / "scenarios" / "profiles").glob("*.yaml")), ids=lambda p: p.stem)
def test_shipped_profiles_load_and_apply(path):
    p = load_profile(path)
    assert path.stem == f"{p.tuned_on['family']}-{p.method}"
    # shipped studies: training scenes 0..N-1 (N >= 40), at least 100 held-out test scenes (docs/tuning.md)
    assert p.success["test"]["n"] >= 100 and p.tuned_on["train"][0] == 0 and p.tuned_on["train"][1] >= 40
    sc = apply_profile(load_scenario(ROOT / "scenarios" / "doorway.yaml"), p)
    assert sc.method == p.method and sc.profile_file == p.file
