"""ROS 2 parameters of the nodes, taken from the scenario's bound settings objects.

:func:`settings_parameters` is the one adapter: it enumerates the fields of the bound settings
types (every public property of ``PotentialParams``, ``OptimizerSettings`` and its
``AdaptiveSettings``, ``ControllerSettings``, ...) generically, so no field list is typed
here; each scalar field becomes a parameter ``GROUP.FIELD`` (``optimizer.adaptive.time_budget``)
with the field's value from the scenario file, its binding's description, and the range its
description states (``> 0``, ``>= 1``, ``in [0, 1)``). :func:`load_params_file` reads a
Nav2-style params YAML (``NODE: {ros__parameters: {...}}``, nested or dotted keys) and
:func:`apply_values` writes values back into the settings objects, which the C++ side validates.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Tuple

from .. import _core
from ..yaml_limits import load_file

__all__ = ["Parameter", "settings_parameters", "load_params_file", "apply_values", "declare_all"]

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|pi"
_INTERVAL = re.compile(rf"in\s*([\[(])\s*({_NUM})\s*,\s*({_NUM})\s*([\])])")
_BOUND = re.compile(rf"(?<![<>=\w])(>=|>|<=|<)\s*({_NUM})(?![\w.])")


@dataclass
class Parameter:
    """One node parameter: name (``GROUP.FIELD``), value, description, range (lo, hi) or None."""

    name: str
    value: Any
    description: str
    lo: Optional[float] = None
    hi: Optional[float] = None
    integer: bool = False


def _number(text: str) -> float:
    return math.pi if text == "pi" else float(text)


def _range(doc: str) -> Tuple[Optional[float], Optional[float]]:
    """(lo, hi) the description states (ROS ranges are closed: ``> 0`` gives lo = 0)."""
    m = _INTERVAL.search(doc)
    if m:
        return _number(m.group(2)), _number(m.group(3))
    lo = hi = None
    for op, num in _BOUND.findall(doc):
        if op.startswith(">"):
            lo = _number(num)
        else:
            hi = _number(num)
    return lo, hi


def _class_doc(cls: type, key: str) -> str:
    """A field's description from its type's numpydoc ``Attributes`` / ``Parameters`` section
    (``name : type`` or ``a, b : type``, then the indented text), for properties bound without one."""
    lines = (cls.__doc__ or "").splitlines()
    for i, line in enumerate(lines):
        head, sep, _ = line.partition(" : ")
        if sep and not line.startswith(" ") and key in (n.strip() for n in head.split(",")):
            body = []
            for nxt in lines[i + 1:]:
                if not nxt.startswith("    "):
                    break
                body.append(nxt.strip())
            return " ".join(body)
    return ""


def _scalar(value: Any) -> Optional[Any]:
    """The parameter value of a field (enums by name), or None for a non-scalar field."""
    if isinstance(value, (bool, int, float, str)):
        return value
    if hasattr(type(value), "__members__") and hasattr(value, "name"):
        return str(value.name)
    return None


def _is_settings(value: Any) -> bool:
    if hasattr(type(value), "__members__"):  # an enum: a scalar
        return False
    return type(value).__module__.startswith("hyperspring") and any(
        isinstance(p, property) for p in vars(type(value)).values())


def settings_parameters(groups: Mapping[str, Any]) -> List[Parameter]:
    """The parameters of bound settings objects, by group name (``{"optimizer": settings, ...}``).

    Every public property of each object's type is enumerated; scalar fields (bool, int, float,
    str, enum) become parameters, nested settings objects are enumerated under ``GROUP.FIELD``,
    other fields (arrays, lists) are left out.
    """
    out: List[Parameter] = []
    for group, obj in groups.items():
        for key, prop in vars(type(obj)).items():
            if key.startswith("_") or not isinstance(prop, property) or prop.fset is None:
                continue
            value = getattr(obj, key)
            if _is_settings(value):
                out.extend(settings_parameters({f"{group}.{key}": value}))
                continue
            plain = _scalar(value)
            if plain is None or (isinstance(plain, float) and not math.isfinite(plain)):
                continue
            doc = (prop.__doc__ or "").strip() or _class_doc(type(obj), key)
            lo, hi = _range(doc) if isinstance(plain, (int, float)) and not isinstance(plain, bool) else (None, None)
            out.append(Parameter(f"{group}.{key}", plain, doc, lo, hi, isinstance(plain, int)
                                 and not isinstance(plain, bool)))
    return out


def _flatten(tree: Mapping[str, Any], prefix: str = "") -> Dict[str, Any]:
    flat: Dict[str, Any] = {}
    for k, v in tree.items():
        name = f"{prefix}{k}"
        if isinstance(v, Mapping):
            flat.update(_flatten(v, name + "."))
        else:
            flat[name] = v
    return flat


def load_params_file(path: str, node: str, known: List[Parameter]) -> Dict[str, Any]:
    """The values for ``node`` in a Nav2-style params YAML (``node`` or ``/**`` section,
    ``ros__parameters``), checked against the ``known`` parameters' names and types.

    Raises ValueError naming the file and the bad key or value.
    """
    if not Path(path).exists():
        raise ValueError(f"params file {path!r} does not exist")
    # the bounded reader: regular files of at most 256 MB, alias limits, a key twice is an error
    raw = load_file(path, "params file") or {}
    if not isinstance(raw, dict):
        raise ValueError(f"params file {path}: expected a mapping of node names")
    values: Dict[str, Any] = {}
    for section in ("/**", node, "/" + node):
        body = raw.get(section)
        if body is None:
            continue
        if not isinstance(body, dict) or not isinstance(body.get("ros__parameters"), dict):
            raise ValueError(f"params file {path}: {section}: expected a 'ros__parameters' mapping")
        values.update(_flatten(body["ros__parameters"]))
    by_name = {q.name: q for q in known}
    for name, v in values.items():
        q = by_name.get(name)
        if q is None:
            if name == "use_sim_time" and isinstance(v, bool):
                continue
            raise ValueError(f"params file {path}: unknown parameter {name!r} for {node}")
        _check_value(q, v, f"params file {path}: {name}")
    return values


def _check_value(q: Parameter, v: Any, where: str) -> None:
    if isinstance(q.value, bool) != isinstance(v, bool) or (
            isinstance(q.value, str) != isinstance(v, str)) or (q.integer and not isinstance(v, int)) or not isinstance(
            v, (bool, int, float, str)):
        raise ValueError(f"{where}: expected {type(q.value).__name__}, got {v!r}")
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        if not math.isfinite(float(v)) or (q.lo is not None and v < q.lo) or (q.hi is not None and v > q.hi):
            raise ValueError(f"{where}: {v!r} is outside [{q.lo}, {q.hi}] ({q.description})")


def _choices(cls: type, field: str) -> List[str]:
    """The allowed values of a declared string field (none for other fields and classes)."""
    if cls not in _core.declared_classes():
        return []
    return next((list(f.get("choices", [])) for f in _core.fields(cls) if f["name"] == field), [])


def apply_values(groups: Mapping[str, Any], values: Mapping[str, Any]) -> None:
    """Writes ``{"GROUP.FIELD": value}`` into the settings objects of :func:`settings_parameters`."""
    for name, v in values.items():
        if name == "use_sim_time":
            continue
        head, _, field = name.rpartition(".")
        obj: Any = None
        for group, root in sorted(groups.items(), key=lambda kv: -len(kv[0])):
            if head == group or head.startswith(group + "."):
                obj = root
                for part in head[len(group):].strip(".").split(".") if head != group else []:
                    obj = getattr(obj, part)
                break
        if obj is None or not hasattr(type(obj), field):
            raise ValueError(f"unknown parameter {name!r}")
        current = getattr(obj, field)
        if hasattr(type(current), "__members__"):
            members = type(current).__members__
            if v not in members:
                raise ValueError(f"{name}: expected one of {', '.join(members)}, got {v!r}")
            v = members[v]
        elif (choices := _choices(type(obj), field)) and v not in choices:  # a registered name (optimizer.model)
            raise ValueError(f"{name}: expected one of {', '.join(choices)}, got {v!r}")
        setattr(obj, field, type(current)(v) if isinstance(current, float) else v)


def declare_all(node: Any, params: List[Parameter]) -> None:
    """Declares every parameter on an rclpy node with its description and range."""
    from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor

    for q in params:
        d = ParameterDescriptor(name=q.name, description=q.description)
        if q.lo is not None or q.hi is not None:
            if q.integer:
                d.integer_range = [IntegerRange(from_value=int(q.lo if q.lo is not None else -2 ** 31),
                                                to_value=int(q.hi if q.hi is not None else 2 ** 31 - 1), step=0)]
            elif isinstance(q.value, float):
                d.floating_point_range = [FloatingPointRange(from_value=float(q.lo if q.lo is not None else -1e300),
                                                             to_value=float(q.hi if q.hi is not None else 1e300),
                                                             step=0.0)]
        node.declare_parameter(q.name, q.value, d)
