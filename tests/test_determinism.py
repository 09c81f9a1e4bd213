"""The pinned determinism fingerprints (tests/golden/fingerprints.txt): the closed loop of
the shipped paper, doorway and depot scenes with every method, bit for bit. The optimiser's
fingerprint is checked by ctest (PinnedResultFingerprint). Updating a golden value is a
deliberate commit that says why."""
import importlib.util
import platform
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "tests" / "golden" / "fingerprints.txt"


def golden(key: str) -> str:
    values = [line.split(": ", 1)[1].strip() for line in GOLDEN.read_text().splitlines()
              if line.startswith(key + ": ")]
    assert len(values) == 1, f"{GOLDEN}: expected one line '{key}: ...', found {len(values)}"
    return values[0]


def test_the_golden_file_holds_both_fingerprints():
    assert golden("result_fingerprint").startswith("ALL 53 cases ")
    assert golden("closed_loop_fingerprint").startswith("ALL ")


@pytest.mark.skipif(platform.machine() not in ("x86_64", "AMD64") or platform.system() != "Linux",
                    reason="the golden value is pinned for the reference build (x86-64 Linux); "
                           "another platform's floating point may round differently")
def test_closed_loop_fingerprint_is_pinned():
    spec = importlib.util.spec_from_file_location("closed_loop_fingerprint",
                                                  ROOT / "benchmarks" / "closed_loop_fingerprint.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    lines = module.fingerprint()
    assert lines[-1] == golden("closed_loop_fingerprint"), (
        "the closed-loop results changed bit for bit:\n" + "\n".join(lines) +
        f"\nIf intended, update {GOLDEN.name} in a commit of its own that says why.")
