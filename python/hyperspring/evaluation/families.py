"""Scene families (``format: hyperspring-family/1``): seeded generators of scenarios.

A family file names a generator (``kind``), distributions for its parameters,
kind-specific data (map files, the BARN worlds) and scenario settings merged into
every generated scenario. :func:`load_family` validates every key and raises
:class:`FamilyError` (a ``ScenarioError``) naming the file, the key path and what
was expected. :meth:`Family.scene` builds scene *i* from the seed derived from
(family seed, i) alone, so a scene never depends on which worker built it or on
the other scenes. The format reference is docs/evaluation.md.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import yaml

from .. import yaml_limits as bounded_yaml
from ..scenario import ScenarioError
from .kinds import registry
from .params import Distribution, FamilyError, ParamSpec, _fail, _unknown, parse_distribution
from ..safe_io import read_text
from ..yaml_limits import short_repr

FORMAT = "hyperspring-family/1"
TOP_KEYS = ("format", "name", "kind", "description", "seed", "parameters", "data", "scenario")
MAP_KINDS = ("map", "building")      # the kinds whose data are ROS maps (data.maps), so --maps applies
SCENARIO_KEYS = ("method", "sensor", "localization", "controller", "simulation", "quick", "path")

__all__ = ["FORMAT", "FamilyError", "Family", "Distribution", "family_with_maps", "family_with_profile", "load_family", "parse_family",
           "scene_seed"]


def scene_seed(family_seed: int, index: int) -> np.random.SeedSequence:
    """The seed sequence of scene ``index``: a function of (family seed, index) only."""
    return np.random.SeedSequence([int(family_seed), int(index)])


# --------------------------------------------------------------------------- the family
@dataclass
class Family:
    """A validated family file: ``scene(i)`` yields scene *i* as a raw scenario dict and its parameters."""

    name: str
    kind: str
    description: str
    seed: int
    source: str                         # file name, for messages
    base_dir: Path                      # folder of the family file (data paths are relative to it)
    parameters: Dict[str, Distribution]
    data: Dict[str, Any]
    scenario: Dict[str, Any]            # merged into every generated scenario
    raw: Dict[str, Any] = field(default_factory=dict, repr=False)

    def sample(self, index: int, seed: Optional[int] = None) -> Tuple[Dict[str, Any], np.random.Generator, int]:
        """Parameters of scene ``index`` (in the kind's fixed order), the scene's generator and its scenario seed."""
        ss = scene_seed(self.seed if seed is None else seed, index)
        rng = np.random.default_rng(ss)
        common = COMMON_PARAMS
        apart = {k for k, s in registry()[self.kind].PARAMS.items() if s.own_stream}
        params = {k: d.sample(rng) for k, d in self.parameters.items() if k not in common and k not in apart}
        own = np.random.default_rng(np.random.SeedSequence(ss.entropy, spawn_key=tuple(ss.spawn_key) + (COMMON_STREAM,)))
        params.update({k: d.sample(own) for k, d in self.parameters.items() if k in common})
        kind_own = np.random.default_rng(np.random.SeedSequence(ss.entropy, spawn_key=tuple(ss.spawn_key) + (KIND_STREAM,)))
        params.update({k: d.sample(kind_own) for k, d in self.parameters.items() if k in apart})
        sim_seed = int(ss.generate_state(1)[0] & 0x7FFFFFFF)
        return params, rng, sim_seed

    def scene(self, index: int, seed: Optional[int] = None):
        """Scene ``index``: a :class:`~hyperspring.evaluation.generators.GeneratedScene`."""
        params, rng, sim_seed = self.sample(index, seed)
        gs = registry()[self.kind].build(self, index, params, rng, sim_seed)
        apply_common_parameters(gs.raw, gs.params)
        return gs

    def merged(self, raw: Dict[str, Any]) -> Dict[str, Any]:
        """``raw`` with the family's ``scenario:`` settings merged in (the family's values win)."""
        out = copy.deepcopy(raw)
        _deep_merge(out, copy.deepcopy(self.scenario))
        return out


def _deep_merge(dst: dict, src: dict) -> None:
    for k, v in src.items():
        if isinstance(v, dict) and isinstance(dst.get(k), dict):
            _deep_merge(dst[k], v)
        else:
            dst[k] = v


def load_family(path) -> Family:
    """Read and validate a family file (raises :class:`FamilyError` naming the file, the key path and what was expected)."""
    p = Path(path)
    if not p.exists():
        raise FamilyError(f"{p}: family file does not exist")
    try:
        raw = bounded_yaml.safe_load(read_text(p, "family file"))
    except ValueError as e:
        raise FamilyError(str(e)) from None
    except yaml.YAMLError as e:
        raise FamilyError(f"{p.name}: not valid YAML: {e}") from None
    return parse_family(raw, source=p.name, base_dir=p.resolve().parent)


def parse_family(raw: Any, source: str = "<string>", base_dir=".") -> Family:
    """Validate an already-parsed family document (see :func:`load_family`)."""
    GENERATORS = registry()
    if not isinstance(raw, dict):
        raise _fail(source, "top level", "a mapping with keys " + ", ".join(TOP_KEYS), raw)
    for k in raw:
        if k not in TOP_KEYS:
            raise _unknown(source, str(k), TOP_KEYS)
    for k in ("format", "name", "kind"):
        if k not in raw:
            raise FamilyError(f"{source}: {k}: missing required key")
    if raw["format"] != FORMAT:
        raise _fail(source, "format", repr(FORMAT), raw["format"])
    if not isinstance(raw["name"], str) or not raw["name"]:
        raise _fail(source, "name", "a non-empty string", raw["name"])
    if raw["kind"] not in GENERATORS:
        raise _fail(source, "kind", "one of " + ", ".join(GENERATORS), raw["kind"])
    gen = GENERATORS[raw["kind"]]
    seed = raw.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise _fail(source, "seed", "an integer >= 0", seed)
    desc = raw.get("description", "")
    if not isinstance(desc, str):
        raise _fail(source, "description", "a string", desc)
    params = _parameters(source, raw.get("parameters"), gen.PARAMS)
    data = gen.parse_data(source, raw.get("data") or {}, Path(base_dir))
    scen = raw.get("scenario") or {}
    if not isinstance(scen, dict):
        raise _fail(source, "scenario", "a mapping with keys " + ", ".join(SCENARIO_KEYS), scen)
    for k in scen:
        if k not in SCENARIO_KEYS:
            raise _unknown(source, f"scenario.{k}", SCENARIO_KEYS)
    fam = Family(name=raw["name"], kind=raw["kind"], description=desc.strip(), seed=seed, source=source,
                 base_dir=Path(base_dir), parameters=params, data=data, scenario=scen, raw=raw)
    _check_scenario_section(fam)
    return fam


# Parameters every kind takes: localisation drift and laser noise of the closed loop.
# Only those the file names are sampled, from a stream of their own (COMMON_STREAM), so
# adding them never changes the kind's own draws; they then override the scenario's
# localization.drift_xy / drift_theta and sensor.laser.noise_std.
COMMON_PARAMS: Dict[str, ParamSpec] = {
    "drift_xy": ParamSpec(0.0, 0.0, 1.0, what="position drift [m/sqrt(m)]"),
    "drift_theta": ParamSpec(0.0, 0.0, 1.0, what="heading drift [rad/sqrt(m)]"),
    "laser_noise": ParamSpec(0.0, 0.0, 0.5, what="laser range noise, standard deviation [m]"),
}
COMMON_STREAM = 1 << 30
KIND_STREAM = COMMON_STREAM + 1         # a kind's own_stream parameters (e.g. map/barn ``planner``)


def _parameters(source: str, raw: Any, specs: Dict[str, ParamSpec]) -> Dict[str, Distribution]:
    raw = raw or {}
    if not isinstance(raw, dict):
        raise _fail(source, "parameters", "a mapping of parameter: distribution", raw)
    common = COMMON_PARAMS
    allowed = tuple(specs) + tuple(common)
    for k in raw:
        if k not in allowed:
            raise _unknown(source, f"parameters.{k}", allowed)
    out = {}
    for k, spec in specs.items():  # the kind's fixed order: the draws never depend on the file's key order
        v = raw.get(k, spec.default)
        out[k] = parse_distribution(source, f"parameters.{k}", v, spec)
    for k, spec in common.items():  # only those the file names
        if k in raw:
            out[k] = parse_distribution(source, f"parameters.{k}", raw[k], spec)
    return out


def apply_common_parameters(raw: Dict[str, Any], params: Dict[str, Any]) -> None:
    """Writes the sampled common parameters (drift, laser noise) into a scenario dict."""
    loc = raw.setdefault("localization", {})
    laser = raw.setdefault("sensor", {}).setdefault("laser", {})
    if "drift_xy" in params:
        loc["drift_xy"] = float(params["drift_xy"])
    if "drift_theta" in params:
        loc["drift_theta"] = float(params["drift_theta"])
    if "laser_noise" in params:
        laser["noise_std"] = float(params["laser_noise"])


def _check_scenario_section(fam: Family) -> None:
    """Settings errors surface at load time, named ``<file>: scenario: <key path>: expected ...``."""
    try:
        fam.scene(0).scenario()
    except FamilyError:
        raise
    except ScenarioError as e:
        text = str(e)
        prefix = f"{fam.source}#0: "
        raise FamilyError(f"{fam.source}: scenario: {text[len(prefix):] if text.startswith(prefix) else text}") from None


def list_params(fam: Family) -> List[str]:
    """The family's parameter names in order."""
    return list(fam.parameters)


def family_with_maps(raw: Dict[str, Any], maps: Dict[str, str]) -> Dict[str, Any]:
    """The family document on other maps (``hyperspring evaluate --maps``): ``data.maps`` replaced by ``maps``
    (name: absolute map YAML path) and the parameter ``map`` drawn uniformly from them."""
    if raw.get("kind") not in MAP_KINDS:
        raise FamilyError(f"--maps: applies to the kinds {', '.join(MAP_KINDS)}; this family's kind is {raw.get('kind')!r}")
    out = copy.deepcopy(raw)
    out["data"] = {"maps": dict(maps)}
    params = out.get("parameters") or {}
    out["parameters"] = dict(params, map={"choice": list(maps)})
    return out


def family_with_profile(raw: Dict[str, Any], profile) -> Dict[str, Any]:
    """The family document whose scenes name ``profile`` (a file) in ``method.profile``; the family's own
    values for the keys the profile sets are dropped (a scenario gives each value in one place)."""
    out = copy.deepcopy(raw)
    scen = out.setdefault("scenario", {}) or {}
    out["scenario"] = scen
    m = scen.get("method")
    m = {} if isinstance(m, str) or m is None else copy.deepcopy(m)
    for sec, vals in profile.coefficients.items():
        own = {k: v for k, v in (m.get(sec) or {}).items() if k not in vals}
        if own:
            m[sec] = own
        else:
            m.pop(sec, None)
    m.pop("default", None)
    m["profile"] = profile.file
    scen["method"] = m
    return out
