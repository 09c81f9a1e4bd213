"""Coefficient tuning with Optuna on Dask, judged on held-out scenes (docs/tuning.md).

``tune`` runs a study (``hyperspring tune``), ``SEARCH_SPACES`` holds each method's search
space, ``tune_report`` writes the comparison of paper and tuned coefficients and the plots.
Optuna and Dask are imported when a study runs, not with the package.
"""
from .report import tune_report
from .spaces import SEARCH_SPACES, Param, SearchSpace, space, space_table
from .study import TEST_OFFSET, family_with_method, family_with_profile, splits
from .tune import tune

__all__ = ["SEARCH_SPACES", "Param", "SearchSpace", "TEST_OFFSET", "family_with_method", "family_with_profile", "space",
           "space_table", "splits", "tune", "tune_report"]
