"""The search space of each method: one registry, one entry per method (docs/tuning.md).

An entry lists its parameters (name, type, range, the paper's value) and how a trial's
values become a scenario file's ``method:`` section (the sections and keys of
docs/scenarios.md, which are the C++ settings' own: ``PotentialParams`` n, B, d_max,
d_min, normalization; ``OptimizerSettings`` k, iterations, and baseline_radius /
baseline_k as ``baseline.radius`` / ``baseline.k``; ``AdaptiveSettings`` fields in the
``adaptive`` section). A new method is one more entry in :data:`SEARCH_SPACES`.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

from .. import _core


@dataclass(frozen=True)
class Param:
    """One searched coefficient. ``kind``: ``int``, ``float``, ``log`` (float, log-uniform) or ``choice``."""

    name: str
    kind: str
    low: Any = None
    high: Any = None
    choices: Tuple[Any, ...] = ()
    paper: Any = None
    unit: str = ""
    meaning: str = ""

    def suggest(self, trial):
        if self.kind == "int":
            return trial.suggest_int(self.name, self.low, self.high)
        if self.kind == "float":
            return trial.suggest_float(self.name, self.low, self.high)
        if self.kind == "log":
            return trial.suggest_float(self.name, self.low, self.high, log=True)
        return trial.suggest_categorical(self.name, list(self.choices))

    def range_text(self) -> str:
        if self.kind == "choice":
            return ", ".join(str(c) for c in self.choices)
        return f"[{self.low:g}, {self.high:g}]" + (" log" if self.kind == "log" else "") + \
            (" integer" if self.kind == "int" else "")


@dataclass(frozen=True)
class SearchSpace:
    """A method's parameters and ``to_method``: trial values → ``method:`` section (plain dicts)."""

    method: str
    params: Tuple[Param, ...]
    to_method: Callable[[Dict[str, Any]], Dict[str, Dict[str, Any]]]
    note: str = ""

    def suggest(self, trial) -> Dict[str, Any]:
        return {p.name: p.suggest(trial) for p in self.params}

    def paper(self) -> Dict[str, Any]:
        return {p.name: p.paper for p in self.params}


def _hyperelliptic(v: Dict[str, Any]) -> Dict[str, Dict[str, Any]]:
    return {"potential": {"n": int(v["n"]), "B": float(v["B"]), "d_max": float(v["d_max"]),
                          "d_min": float(v["d_max"]) + float(v["d_gap"]), "normalization": str(v["normalization"])},
            "optimizer": {"k": float(v["k"]), "iterations": int(v["iterations"])}}


def _baseline(v: Dict[str, Any]) -> Dict[str, Dict[str, Any]]:
    return {"baseline": {"radius": float(v["r0"]), "k": float(v["k_c"])}, "optimizer": {"k": float(v["k"])}}


def _adaptive(v: Dict[str, Any]) -> Dict[str, Dict[str, Any]]:
    """The trial's values as the ``method.adaptive`` section (AdaptiveSettings' field names)."""
    ints = ("iterations_max",)
    return {"adaptive": {k: (int(x) if k in ints else float(x)) for k, x in v.items()}}


K = Param("k", "log", 0.3, 30.0, paper=3.0, meaning="spring constant k_i (Eq. 6), non-dimensional")
# The normalisations as the C++ declaration names them.
_NORMALIZATIONS = tuple(next(f for f in _core.fields(_core.PotentialParams) if f["name"] == "normalization")["choices"])

SEARCH_SPACES: Dict[str, SearchSpace] = {
    "hyperelliptic": SearchSpace("hyperelliptic", (
        Param("n", "int", 2, 20, paper=10, meaning="hyperellipse exponent (Eq. 1)"),
        Param("B", "log", 0.002, 0.1, paper=0.020, unit="m", meaning="push coefficient (Eq. 4)"),
        Param("d_max", "float", 0.1, 2.0, paper=1.0, meaning="d below which the push saturates (Eq. 4)"),
        Param("d_gap", "float", 0.0, 1.5, paper=0.25, meaning="d_min − d_max ≥ 0: the cut-off beyond d_max"),
        K,
        Param("iterations", "int", 10, 80, paper=30, meaning="Newton iterations per point"),
        Param("normalization", "choice", choices=_NORMALIZATIONS, paper="active",
              meaning="how the pushes are normalised (docs/method.md §6)"),
    ), _hyperelliptic, note="d_min is searched as d_max + d_gap so every trial satisfies d_min ≥ d_max"),
    "baseline": SearchSpace("baseline", (
        Param("r0", "float", 0.1, 1.5, paper=0.6, unit="m", meaning="influence radius r0 (baseline.radius)"),
        Param("k_c", "log", 0.005, 1.0, paper=0.05, meaning="compression-spring constant k_c (baseline.k)"),
        K,
    ), _baseline),
    "adaptive": SearchSpace("adaptive", (
        Param("B_max", "float", 0.04, 0.15, paper=0.08, unit="m", meaning="push coefficient at full intrusion"),
        Param("intrusion_scale", "float", 0.05, 0.3, paper=0.15, unit="m",
              meaning="intrusion depth at which B reaches B_max"),
        Param("iterations_max", "int", 60, 200, paper=120, meaning="iteration budget at full intrusion"),
        Param("proximity_power", "float", 0.0, 4.0, paper=2.0, meaning="p of the proximity weights (d_ref/d)^p"),
        Param("bending_k", "float", 0.0, 1.0, paper=0.3, meaning="bending-spring stiffness relative to k"),
        Param("shift_step", "float", 0.1, 0.5, paper=0.25, unit="m", meaning="lateral shift of the shifted candidates"),
    ), _adaptive, note="the 'paper' values are the C++ AdaptiveSettings defaults (the paper has no adaptive method)"),
}


def space(method: str) -> SearchSpace:
    """The registry entry of ``method``; a ValueError naming the methods that have one otherwise."""
    if method not in SEARCH_SPACES:
        raise ValueError(f"--method: expected one of {', '.join(SEARCH_SPACES)} (methods with a search space), "
                         f"got {method!r}")
    return SEARCH_SPACES[method]


def space_table(methods: Optional[Sequence[str]] = None) -> List[str]:
    """The search spaces as a Markdown table (docs/tuning.md is generated from this)."""
    lines = ["| method | parameter | range | paper's value | meaning |", "|---|---|---|---|---|"]
    for m in methods or SEARCH_SPACES:
        for p in SEARCH_SPACES[m].params:
            unit = f" {p.unit}" if p.unit else ""
            lines.append(f"| {m} | `{p.name}` | {p.range_text()}{unit} | {p.paper} | {p.meaning} |")
    return lines
