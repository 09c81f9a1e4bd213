"""Saved copies of the core's declared records and their ``.npz`` columns.

What is copied, written and read back is what ``_core.fields(cls)`` lists for
``SimulationResult`` and, recursively, for the records it holds (``PreplannedPath``,
``ReplanRecord``, ``SimulationEvent``, ``SafetyRecord``): a field declared in C++ is saved
and loaded without an edit here; :func:`save_record` and :func:`load_record` do the same for
any other declared record (an ``OptimizerResult`` with its ``attempts``). Columns (NumPy arrays only, no pickles): a result's arrays
as ``series_<name>``, its scalars in one JSON table, a nested record's fields as
``<prefix><name>``, a list of records as one column per field (variable-length arrays
concatenated, with their row counts in ``<prefix>count``); enumerations by name. Fields a
file lacks (one written before they existed) take their declared defaults.
"""
from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any, Callable, Dict, List, Mapping, Tuple, Union

import numpy as np

from . import _core

PathLike = Union[str, Path]

#: the column prefix of a nested record or list of records (others: ``<name>_``)
PREFIX = {"preplanned": "pre_", "replans_log": "replan_", "events": "event_", "safety_log": "safety_"}
_SCALARS: Dict[str, Callable[[Any], Any]] = {"bool": bool, "int": int, "float": float, "str": str}
_DTYPES = {"bool": np.bool_, "int": np.int64, "float": np.float64, "str": np.str_}


def declared(type_name: str) -> List[Dict[str, Any]]:
    """The declared fields of the core class ``type_name`` (``_core.fields``)."""
    return list(_core.fields(getattr(_core, type_name)))


def kind(type_name: str) -> str:
    """scalar, enum, vector ((2,) float), rows ((N, k) float), list (of records) or record."""
    if type_name in _SCALARS:
        return "scalar"
    if type_name.startswith("(N"):
        return "rows"
    if type_name.startswith("("):
        return "vector"
    if type_name.startswith("list["):
        return "list"
    return "enum" if hasattr(getattr(_core, type_name), "__members__") else "record"


def _width(type_name: str) -> Tuple[int, ...]:
    """Trailing shape of an array type: "(N, 2) float" -> (2,), "(N,) float" -> (), "(3,) float" -> (3,)."""
    dims = [d.strip() for d in type_name[1:type_name.index(")")].split(",") if d.strip()]
    return tuple(int(d) for d in dims if d.isdigit())


class SavedRecord:
    """A declared core record as saved: one attribute per declared field (``type_name``: its class)."""

    def __init__(self, type_name: str, **values: Any) -> None:
        self.type_name = type_name
        self.__dict__.update(values)

    def __getattr__(self, name: str) -> Any:
        raise AttributeError(f"saved {self.__dict__.get('type_name', 'record')} has no field {name!r}")

    def __repr__(self) -> str:
        names = [f["name"] for f in declared(self.type_name)]
        return f"Saved{self.type_name}(" + ", ".join(f"{n}={getattr(self, n)!r}" for n in names) + ")"


def enum_member(type_name: str, value: Any) -> Any:
    """The member of enum ``type_name`` that ``value`` is or names."""
    enum = getattr(_core, type_name)
    if isinstance(value, enum):
        return value
    try:
        return enum.__members__[str(value)]
    except KeyError:
        raise ValueError(f"unknown {type_name} {value!r} (known: {', '.join(enum.__members__)})") from None


def _copy_value(value: Any, type_name: str) -> Any:
    k = kind(type_name)
    if k == "scalar":
        return _SCALARS[type_name](value)
    if k in ("rows", "vector"):
        return np.array(value, dtype=np.float64)
    if k == "enum":
        return enum_member(type_name, value)
    if k == "list":
        inner = type_name[5:-1]
        return [SavedRecord(inner, **copy_fields(v, inner)) for v in value]
    return SavedRecord(type_name, **copy_fields(value, type_name))


def copy_fields(obj: Any, type_name: str) -> Dict[str, Any]:
    """Copies of every declared field of ``obj`` (a core record or a saved one)."""
    return {f["name"]: _copy_value(getattr(obj, f["name"]), f["type"]) for f in declared(type_name)}


def _prefix(name: str) -> str:
    return PREFIX.get(name, f"{name}_")


def columns(obj: Any, type_name: str) -> Tuple[Dict[str, np.ndarray], Dict[str, Any]]:
    """The ``.npz`` arrays of a record's array, record and list fields, and its scalars (JSON-able)."""
    data: Dict[str, np.ndarray] = {}
    scalars: Dict[str, Any] = {}
    for f in declared(type_name):
        name, t = f["name"], f["type"]
        value, k = getattr(obj, name), kind(t)
        if k == "scalar":
            scalars[name] = _SCALARS[t](value)
        elif k == "enum":
            scalars[name] = enum_member(t, value).name
        elif k in ("rows", "vector"):
            data[f"series_{name}"] = np.asarray(value, dtype=np.float64)
        elif k == "record":
            for g in declared(t):
                data[_prefix(name) + g["name"]] = _item_column([getattr(value, g["name"])], g)[0]
        else:
            data.update(_list_columns(value, t[5:-1], _prefix(name)))
    return data, scalars


def _item_column(values: List[Any], f: Mapping[str, Any]) -> Tuple[np.ndarray, np.ndarray]:
    """One field over a list of records: the column and the row count of each value."""
    t, k = f["type"], kind(f["type"])
    counts = np.ones(len(values), dtype=np.int64)
    if k == "scalar":
        return np.array([_SCALARS[t](v) for v in values], dtype=_DTYPES[t]), counts
    if k == "enum":
        return np.array([enum_member(t, v).name for v in values], dtype=np.str_), counts
    if k == "vector":
        return np.array(values, dtype=np.float64).reshape((-1, *_width(t))), counts
    if k == "rows":
        arrays = [np.asarray(v, dtype=np.float64).reshape((-1, *_width(t))) for v in values]
        counts = np.array([len(a) for a in arrays], dtype=np.int64)
        return (np.concatenate(arrays) if arrays else np.zeros((0, *_width(t)))), counts
    raise TypeError(f"cannot save a {t} inside a list of records ({f['name']})")


def _list_columns(items: List[Any], type_name: str, prefix: str) -> Dict[str, np.ndarray]:
    data: Dict[str, np.ndarray] = {}
    shared = None
    for g in declared(type_name):
        column, counts = _item_column([getattr(r, g["name"]) for r in items], g)
        data[prefix + g["name"]] = column
        if kind(g["type"]) != "rows":
            continue
        if shared is None:
            shared = data[prefix + "count"] = counts
        elif not np.array_equal(counts, shared):
            data[f"{prefix}{g['name']}_count"] = counts
    return data


def _scalar_from(value: Any, f: Mapping[str, Any]) -> Any:
    t = f["type"]
    return enum_member(t, value) if kind(t) == "enum" else _SCALARS[t](value)


def split(flat: np.ndarray, counts: np.ndarray) -> List[np.ndarray]:
    offsets = np.concatenate([[0], np.cumsum(counts)]).astype(int)
    return [flat[offsets[i]:offsets[i + 1]] for i in range(len(counts))]


def _read_list(z: Mapping[str, np.ndarray], type_name: str, prefix: str) -> List[SavedRecord]:
    fields = declared(type_name)
    present = [g for g in fields if prefix + g["name"] in z]
    if not present:
        return []
    cols: Dict[str, List[Any]] = {}
    for g in present:
        col = z[prefix + g["name"]]
        if kind(g["type"]) == "rows":
            count_key = f"{prefix}{g['name']}_count" if f"{prefix}{g['name']}_count" in z else prefix + "count"
            cols[g["name"]] = split(col, z[count_key])
        else:
            cols[g["name"]] = list(col)
    n = len(next(iter(cols.values())))
    items = []
    for i in range(n):
        values = {g["name"]: g["default"] for g in fields}
        for g in present:
            v = cols[g["name"]][i]
            values[g["name"]] = v if kind(g["type"]) in ("rows", "vector") else _scalar_from(v, g)
        items.append(SavedRecord(type_name, **values))
    return items


def read_columns(z: Mapping[str, np.ndarray], scalars: Mapping[str, Any], type_name: str) -> Dict[str, Any]:
    """The fields of a record written by :func:`columns` (missing ones: their declared defaults)."""
    out: Dict[str, Any] = {}
    for f in declared(type_name):
        name, t = f["name"], f["type"]
        k = kind(t)
        if k in ("scalar", "enum"):
            out[name] = _scalar_from(scalars[name], f) if name in scalars else f["default"]
        elif k in ("rows", "vector"):
            out[name] = z[f"series_{name}"] if f"series_{name}" in z else f["default"]
        elif k == "record":
            rec = {g["name"]: (z[_prefix(name) + g["name"]] if _prefix(name) + g["name"] in z else g["default"])
                   for g in declared(t)}
            out[name] = SavedRecord(t, **rec)
        else:
            out[name] = _read_list(z, t[5:-1], _prefix(name))
    return out


def save_record(path: "PathLike", obj: Any, type_name: str) -> Path:
    """Write every declared field of a core record (e.g. an ``OptimizerResult``) to ``path`` (.npz), atomically."""
    path = Path(path)
    data, scalars = columns(obj, type_name)
    data["record_json"] = np.array(json.dumps({"type": type_name, "scalars": scalars}))
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile(dir=path.parent, prefix=f".{path.name}.", suffix=".npz", delete=False) as tmp:
        write: Callable[..., None] = np.savez_compressed
        write(tmp, **data)
    os.replace(tmp.name, path)
    return path


def load_record(path: "PathLike", type_name: str) -> SavedRecord:
    """Read a record written by :func:`save_record`; ValueError for a file that is not one of ``type_name``."""
    try:
        with np.load(Path(path), allow_pickle=False) as z:
            head = json.loads(str(z["record_json"]))
            if not isinstance(head, dict) or head.get("type") != type_name:
                raise ValueError(f"holds a {head.get('type') if isinstance(head, dict) else '?'}")
            return SavedRecord(type_name, **read_columns(z, head["scalars"], type_name))
    except (OSError, KeyError, ValueError, TypeError) as e:
        raise ValueError(f"{path}: not a saved {type_name} (.npz): {e}") from None
