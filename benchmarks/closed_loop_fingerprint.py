"""Prints the closed-loop result hash (SimulationResult.hash()) of every shipped
scenario with every method, then one line over all of them. Run it before and
after a refactor: equal hashes mean bit-identical closed-loop runs. The last line
is pinned in tests/golden/fingerprints.txt (tests/test_determinism.py).

Usage: python benchmarks/closed_loop_fingerprint.py [SCENARIO.yaml ...]
"""
import sys
from pathlib import Path
from typing import List, Sequence

import hyperspring as hs
from hyperspring.scenario import load_scenario

root = Path(__file__).resolve().parents[1]
DEFAULT_FILES = [str(root / "scenarios" / f"{n}.yaml") for n in ("paper", "doorway", "depot")]


def fingerprint(files: Sequence[str] = DEFAULT_FILES) -> List[str]:
    """One line per scenario and method, then ``ALL <hash>`` over all of them."""
    lines = []
    total = 1469598103934665603
    for f in files:
        sc = load_scenario(f)
        for m in ("hyperelliptic", "baseline", "none"):
            sim = hs.Simulator(sc.scene(m))
            sim.run()
            r = sim.result()
            h = r.hash()
            total = ((total ^ h) * 1099511628211) % (1 << 64)
            lines.append(f"{Path(f).stem:10s} {m:14s} {h:016x} reached={r.reached_goal} collided={r.collided} "
                         f"min_clearance={r.min_clearance:.6f}")
    lines.append(f"ALL {total:016x}")
    return lines


if __name__ == "__main__":
    for line in fingerprint(sys.argv[1:] or DEFAULT_FILES):
        print(line)
