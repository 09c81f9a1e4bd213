"""Evaluation at scale: scene families, parallel runs on Dask, success rates with Wilson intervals.

``load_family`` reads a family file (docs/evaluation.md), ``evaluate`` runs it
(the ``hyperspring evaluate`` command), ``report`` reads a results folder (the
``hyperspring report`` command).
"""
from .families import FORMAT, Family, FamilyError, load_family, parse_family  # noqa: F401


def evaluate(*args, **kwargs):
    """See :func:`hyperspring.evaluation.harness.evaluate`."""
    from .harness import evaluate as _evaluate

    return _evaluate(*args, **kwargs)


def report(*args, **kwargs):
    """See :func:`hyperspring.evaluation.report.report`."""
    from .report import report as _report

    return _report(*args, **kwargs)
