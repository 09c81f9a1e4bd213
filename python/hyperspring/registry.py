"""The extension points by name, each listed once.

The C++ ones (obstacle models, robot models, localisers) are listed by
``_core.registered(kind)``; this module derives the Python views of them (the scenario
method names, the model each selects) so that no Python list repeats a C++ table. The
Python ones (scene families, evaluation methods) are :class:`Registry` objects: the
built-ins are added where they are defined, a plug-in adds itself with one
``register`` call (docs/architecture.md, "Extension points").
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Dict, Generic, Iterator, List, Optional, TypeVar

from . import _core

__all__ = ["CPP_KINDS", "Registry", "EvaluationMethod", "registered", "methods", "method_model",
           "evaluation_methods", "default_evaluation_methods", "EVALUATION_METHODS"]

#: The C++ extension points ``_core.registered`` lists.
CPP_KINDS = ("obstacle_model", "robot_model", "localizer")

T = TypeVar("T")


class Registry(Generic[T]):
    """Entries of one Python extension point by name, in registration order.

    ``builtins`` (called on first use) gives the built-in entries, so that defining them
    needs no import-time side effect; :meth:`register` adds a plug-in.
    """

    def __init__(self, kind: str, builtins: Optional[Callable[[], Dict[str, T]]] = None):
        self.kind = kind
        self._builtins = builtins
        self._entries: Optional[Dict[str, T]] = None
        self._plugins: Dict[str, T] = {}

    def _all(self) -> Dict[str, T]:
        if self._entries is None:
            self._entries = dict(self._builtins() if self._builtins else {})
        return {**self._entries, **self._plugins}

    def register(self, name: str, entry: T) -> T:
        """Adds ``entry`` as ``name``; ValueError when the name is empty or taken."""
        if not isinstance(name, str) or not name:
            raise ValueError(f"{self.kind}: a registered name must be a non-empty string, got {name!r}")
        if name in self._all():
            raise ValueError(f"{self.kind} {name!r} is already registered")
        self._plugins[name] = entry
        return entry

    def unregister(self, name: str) -> None:
        """Removes a plug-in (a test's toy entry); KeyError for a built-in or an unknown name."""
        del self._plugins[name]

    def names(self) -> List[str]:
        return list(self._all())

    def get(self, name: str, field: Optional[str] = None) -> T:
        """The entry ``name``; ValueError "<field>: expected one of a, b, got 'x'" otherwise."""
        entries = self._all()
        if name not in entries:
            raise ValueError(f"{field or self.kind}: expected one of {', '.join(entries)}, got {name!r}")
        return entries[name]

    def __contains__(self, name: object) -> bool:
        return name in self._all()

    def __iter__(self) -> Iterator[str]:
        return iter(self._all())


def registered(kind: str) -> List[Dict[str, Any]]:
    """The entries of a C++ extension point (``_core.registered``): name, doc, parameters, ..."""
    return list(_core.registered(kind))


def methods() -> List[str]:
    """The scenario method names, one per registered obstacle model ("baseline" for
    compression_spring), in registration order: what scenario files, the CLI and profiles accept."""
    return [e["method"] for e in _core.registered("obstacle_model")]


def method_model(method: str) -> str:
    """The obstacle model (``OptimizerSettings.model`` name) a scenario method selects."""
    for e in _core.registered("obstacle_model"):
        if e["method"] == method:
            return str(e["name"])
    raise ValueError(f"method: expected one of {', '.join(methods())}, got {method!r}")


@dataclass(frozen=True)
class EvaluationMethod:
    """One row name of an evaluation table: the scenario method it builds the scene with
    (``method``) and, for a plug-in, ``configure`` applied to the built C++ Scene (its
    optimiser settings are what the optimize mode uses too). ``default``: run when
    ``--methods`` is not given."""

    method: str
    configure: Optional[Callable[[Any], None]] = None
    default: bool = True
    doc: str = ""


def _builtin_evaluation_methods() -> Dict[str, EvaluationMethod]:
    # Every registered obstacle model, by its scenario name. The adaptive correction is
    # selectable, not run by default (it is the slowest and is evaluated on its own).
    out = {}
    for e in _core.registered("obstacle_model"):
        out[e["method"]] = EvaluationMethod(method=e["method"], default=e["method"] != "adaptive", doc=e["doc"])
    return out


#: Evaluation methods (``hyperspring evaluate --methods``): the obstacle models and plug-ins.
EVALUATION_METHODS: Registry[EvaluationMethod] = Registry("evaluation method", _builtin_evaluation_methods)


def evaluation_methods() -> List[str]:
    return EVALUATION_METHODS.names()


def default_evaluation_methods() -> List[str]:
    """The methods an evaluation runs by default, in the order rows are listed: none, the
    baseline, then the others (the comparison reads from least to most shape-aware)."""
    names = [n for n in EVALUATION_METHODS.names() if EVALUATION_METHODS.get(n).default]
    order = {"none": 0, "baseline": 1}
    return sorted(names, key=lambda n: order.get(n, 2))
