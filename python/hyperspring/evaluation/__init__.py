"""Evaluation at scale: scene families, parallel runs on Dask, success rates with Wilson intervals.

``load_family`` reads a family file (docs/evaluation.md), ``evaluate`` runs it
(the ``hyperspring evaluate`` command), ``report`` reads a results folder (the
``hyperspring report`` command).
"""
from .families import FORMAT, Family, FamilyError, load_family, parse_family
from .harness import evaluate
from .kinds import SceneKind, register_kind, registry as scene_kinds
from .report import report

__all__ = ["FORMAT", "Family", "FamilyError", "evaluate", "load_family", "parse_family", "register_kind", "report",
           "scene_kinds", "SceneKind"]
