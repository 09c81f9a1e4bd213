"""Files: scenario files and coefficient profiles read by the C++ loader (C++ ``hyperspring/io``), and
the declared fields of every settings and result class (``fields``, ``declared_classes``), and the
registered entries of each C++ extension point (``registered``: obstacle models, methods, robot
models, localisers, SE(2) planners; scene families are :func:`hyperspring.evaluation.scene_kinds`).
Maps are :mod:`hyperspring.maps`; scenarios as Python objects are :mod:`hyperspring.scenario`."""
from ._core import (MapFileNotFoundError, ProfileFile, ScenarioError, ScenarioFile, declared_classes, fields,
                    load_profile_file, load_scenario_file, parse_profile_text, parse_scenario_text, registered,
                    scenario_with_profile)

__all__ = ["MapFileNotFoundError", "ProfileFile", "ScenarioError", "ScenarioFile", "declared_classes", "fields",
           "load_profile_file",
           "load_scenario_file", "parse_profile_text", "parse_scenario_text", "registered", "scenario_with_profile"]
