"""The committed fuzz corpus (fuzz/corpus/<target>/), replayed without atheris: every seed and
every input a fuzzing run found (regress-* files) must end in a finite result or a documented
exception (fuzz/targets.py). Deterministic; the time-boxed fuzzing itself runs in scripts/test.sh."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest

FUZZ = Path(__file__).resolve().parent.parent / "fuzz"
sys.path.insert(0, str(FUZZ))
import targets  # noqa: E402

CASES = [(t, f) for t in targets.TARGETS for f in sorted((FUZZ / "corpus" / t).glob("*"))]


def test_every_target_has_seeds():
    for t in targets.TARGETS:
        assert any((FUZZ / "corpus" / t).glob("*")), f"no seed corpus for {t}"


@pytest.mark.parametrize("target,path", CASES, ids=[f"{t}/{p.name}" for t, p in CASES])
def test_corpus_input_keeps_the_invariant(target, path):
    targets.TARGETS[target](path.read_bytes())


def test_invariant_check_catches_a_nan():
    with pytest.raises(targets.FuzzFinding):
        targets._finite("x", [1.0, float("nan")])


# Inputs the fuzzers found, fixed with ("results checked finite before they are
# reported"): a 1e300 m path segment gave NaN optimiser points; H = n = B = 1e300 gave an
# infinite potential value. Both now raise ValueError or return finite values.
KNOWN = sorted((FUZZ / "known").glob("*"))


@pytest.mark.parametrize("path", KNOWN, ids=[p.name for p in KNOWN])
def test_known_finding_keeps_the_invariant(path, monkeypatch):
    monkeypatch.setattr(targets, "TOLERATE_NONFINITE", False)
    targets.TARGETS[path.name.split("-")[0]](path.read_bytes())
