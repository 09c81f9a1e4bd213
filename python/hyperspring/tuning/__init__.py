"""Coefficient tuning with Optuna on Dask, judged on held-out scenes (docs/tuning.md).

``tune`` runs a study (``hyperspring tune``), ``SEARCH_SPACES`` holds each method's search
space, ``tune_report`` writes the comparison of paper and tuned coefficients and the plots.
"""
from .spaces import SEARCH_SPACES, Param, SearchSpace, space, space_table  # noqa: F401
from .study import TEST_OFFSET, family_with_method, family_with_profile, splits  # noqa: F401
# Imported here, not lazily: importing the submodule ``.tune`` binds the package's ``tune`` to the module,
# so a lazy wrapper named ``tune`` became the module after its first call (optuna and dask load inside it).
from .tune import tune  # noqa: F401,E402


def tune_report(*args, **kwargs):
    """See :func:`hyperspring.tuning.report.tune_report`."""
    from .report import tune_report as _report

    return _report(*args, **kwargs)
