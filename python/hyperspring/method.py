"""The method: the hyperelliptic potential (Eqs. 1-5), the spring path optimiser (Eqs. 6-9) with its
obstacle models and settings, batches of optimisations and ``correct_path`` by method name
(C++ ``hyperspring/method``)."""
from ._core import (AdaptiveAttempt, AdaptiveCandidate, AdaptiveSettings, HyperellipticPotential, IterationOrder,
                    NetRepulsion, Normalization, ObstacleModel, OptimizerResult, OptimizerSettings, PotentialParams,
                    SpringPathOptimizer, obstacle_model_names, optimize_batch)
from .correction import CORRECTION_METHODS, correct_path

__all__ = ["AdaptiveAttempt", "AdaptiveCandidate", "AdaptiveSettings", "CORRECTION_METHODS", "HyperellipticPotential",
           "IterationOrder", "NetRepulsion", "Normalization", "ObstacleModel", "OptimizerResult", "OptimizerSettings",
           "PotentialParams", "SpringPathOptimizer", "correct_path", "obstacle_model_names", "optimize_batch"]
