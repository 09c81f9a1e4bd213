"""The parameters of scene families: their error type, their distributions in the file
syntax (constant, uniform, integer, choice) and the spec each generator declares per
parameter (default, range, choices). The generators and the family loader both build on it.
"""
from __future__ import annotations

import difflib
import math
from dataclasses import dataclass
from typing import Any, Optional, Tuple

import numpy as np

from ..scenario import ScenarioError
from ..yaml_limits import short_repr

__all__ = ["FamilyError", "Distribution", "ParamSpec", "parse_distribution", "to_number"]


class FamilyError(ScenarioError):
    """A family file is unreadable or invalid; the message names the file, the key path and what was expected."""


def _fail(source: str, key: str, expected: str, got: Any = None, show: bool = True) -> FamilyError:
    msg = f"{source}: {key}: expected {expected}"
    if show:
        msg += f", got {short_repr(got, 80)}"
    return FamilyError(msg)


def _unknown(source: str, key: str, allowed) -> FamilyError:
    last = key.rsplit(".", 1)[-1]
    hint = difflib.get_close_matches(last, list(allowed), n=1, cutoff=0.6)
    return FamilyError(f"{source}: {key}: unknown key" + (f" (did you mean {hint[0]!r}?)" if hint else "")
                       + f"; allowed keys: {', '.join(allowed)}")


def to_number(v: Any) -> Optional[float]:
    """A finite number from a number or an ``"<n>deg"`` string (radians); None when it is neither."""
    if isinstance(v, bool):
        return None
    if isinstance(v, (int, float)):
        return float(v) if math.isfinite(v) else None
    if isinstance(v, str) and v.strip().endswith("deg"):
        try:
            x = float(v.strip()[:-3])
        except ValueError:
            return None
        return math.radians(x) if math.isfinite(x) else None
    return None


# --------------------------------------------------------------------------- distributions
@dataclass(frozen=True)
class Distribution:
    """One parameter's distribution: ``const`` (a value), ``uniform`` [lo, hi], ``integer`` [lo, hi], ``choice``."""

    kind: str
    values: Tuple[Any, ...]

    def sample(self, rng: np.random.Generator) -> Any:
        if self.kind == "const":
            return self.values[0]
        if self.kind == "uniform":
            return float(rng.uniform(self.values[0], self.values[1]))
        if self.kind == "integer":
            return int(rng.integers(self.values[0], self.values[1] + 1))
        return self.values[int(rng.integers(len(self.values)))]

    def support(self) -> Tuple[Any, ...]:
        """The values it can take: (lo, hi) for ranges, every value for choices."""
        return self.values


def parse_distribution(source: str, key: str, v: Any, spec: "ParamSpec") -> Distribution:
    """A distribution from the file: a constant, ``{uniform: [lo, hi]}``, ``{integer: [lo, hi]}`` or ``{choice: [...]}``."""
    what = ("a constant, {uniform: [lo, hi]}, {integer: [lo, hi]} or {choice: [v1, v2, ...]}"
            + f" of {spec.what}")
    if isinstance(v, dict):
        if len(v) != 1 or next(iter(v)) not in ("uniform", "integer", "choice"):
            raise _fail(source, key, what, v)
        (kind, arg), = v.items()
        sub = f"{key}.{kind}"
        if not isinstance(arg, list) or (kind != "choice" and len(arg) != 2) or not arg:
            raise _fail(source, sub, "a list [lo, hi] with lo <= hi" if kind != "choice" else "a non-empty list", arg)
        vals = tuple(spec.check(source, f"{sub}[{i}]", a) for i, a in enumerate(arg))
        if kind == "integer" and not all(float(x).is_integer() for x in vals):
            raise _fail(source, sub, "two integers [lo, hi]", arg)
        if kind == "uniform" and spec.integer:
            raise _fail(source, key, f"{{integer: [lo, hi]}} or {{choice: [...]}} ({key.rsplit('.', 1)[-1]} is an integer)", v)
        if kind != "choice" and vals[0] > vals[1]:
            raise _fail(source, sub, "a list [lo, hi] with lo <= hi", arg)
        if kind == "integer":
            vals = tuple(int(x) for x in vals)
        return Distribution(kind, vals)
    return Distribution("const", (spec.check(source, key, v),))


@dataclass(frozen=True)
class ParamSpec:
    """A generator parameter: its default distribution (file syntax) and the values it accepts."""

    default: Any
    lo: Optional[float] = None
    hi: Optional[float] = None
    integer: bool = False
    choices: Optional[Tuple[Any, ...]] = None
    what: str = "numbers"
    string: bool = False
    own_stream: bool = False            # drawn on a stream of its own (KIND_STREAM): never shifts the kind's draws

    def check(self, source: str, key: str, v: Any) -> Any:
        if self.string:
            if not isinstance(v, str) or not v:
                raise _fail(source, key, f"a non-empty string ({self.what})", v)
            return v
        if self.choices is not None:
            if v not in self.choices:
                raise _fail(source, key, "one of " + ", ".join(map(str, self.choices)), v)
            return v
        x = to_number(v)
        if x is None or (self.integer and not x.is_integer()):
            raise _fail(source, key, f"{'an integer' if self.integer else 'a number'} ({self.what})", v)
        if (self.lo is not None and x < self.lo) or (self.hi is not None and x > self.hi):
            raise _fail(source, key, f"a value in [{self.lo:g}, {self.hi:g}] ({self.what})", v)
        return int(x) if self.integer else x
