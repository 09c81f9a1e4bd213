"""The seeds policy of the published tables: development seeds for design and tuning, one test seed per family.

Every seed but a family's test seed is a *development* seed: use those to design, tune and compare.
The *test* seed of a family is used once, for the published table (docs/evaluation.md, "Seeds").
``evaluate`` records the role of its seed in ``run.json`` and ``summary.json`` and refuses a
development run on a test seed and a test run on any other seed.
"""
from __future__ import annotations

from typing import Dict, Optional

from .params import FamilyError

ROLES = ("dev", "test")

#: The test seed of each shipped family (by the family's ``name``); never used before these tables.
TEST_SEEDS: Dict[str, int] = {
    "doorway": 7101, "corridor_turn": 7102, "clutter_aisle": 7103, "slalom": 7104, "map": 7105,
    "barn": 7106, "building": 7107, "doorway_misplaced": 7108,
}


def check_seed_role(family: str, seed: int, role: str, test_seeds: Optional[Dict[str, int]] = None) -> None:
    """FamilyError unless ``seed`` may be used in ``role`` for ``family``."""
    table = TEST_SEEDS if test_seeds is None else test_seeds
    if role not in ROLES:
        raise FamilyError(f"--seed-role: expected one of {', '.join(ROLES)}, got {role!r}")
    test = table.get(family)
    if role == "test":
        if test is None:
            raise FamilyError(f"--seed-role test: family {family!r} has no test seed (families with one: "
                              f"{', '.join(sorted(table))})")
        if seed != test:
            raise FamilyError(f"--seed-role test: the test seed of {family!r} is {test}, got --seed {seed}")
    elif test is not None and seed == test:
        raise FamilyError(f"--seed {seed}: the test seed of {family!r}, kept for the published table; "
                          "use another seed for development or --seed-role test")
