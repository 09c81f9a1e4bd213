"""The data files a saved result carries with its scenario, so that an ``.npz`` is self-contained.

A result embeds its scenario file's text (``scenario_yaml``) and, here, the bytes of the
files the scenario loader opened for it (map YAMLs and their images, ``method.profile``
and ``method.adaptive.profiles`` files), keyed by their path relative to the scenario's
folder. Only files resolved below the scenario's folder or the shipped scenarios folder
are embedded, each through the bounded reader (regular files, size limit): no other
string of the scenario decides what is read. ``hyperspring plot`` then works after the scenario and its maps have
moved or been deleted: :func:`materialise` writes them into a private temporary folder
with the same relative layout (removed when the process exits).
"""
from __future__ import annotations

import atexit
import json
import os
import shutil
import tempfile
from pathlib import Path, PurePosixPath
from typing import TYPE_CHECKING, Dict, List, Mapping

import numpy as np
from .shipped import referenced_files
import yaml

from .safe_io import MAX_TEXT_BYTES, read_text, regular_file_problem

if TYPE_CHECKING:
    from .scenario import Scenario

__all__ = ["collect", "pack", "unpack", "materialise"]

_TEMP_DIRS: List[Path] = []


def _opened(scenario: "Scenario") -> List[Path]:
    """The files the C++ loader read for ``scenario`` (maps, their images, profiles)."""
    from . import _core
    from .yaml_limits import safe_load

    files: List[Path] = []
    for spec in (scenario.obstacles, scenario.prior_map):
        for m in spec.maps:
            if m.get("file"):
                files.append(Path(m["file"]))
                files.append(Path(_core.map_image_path(m["file"])))
    if scenario.profile_file:
        files.append(Path(scenario.profile_file))
    source = Path(scenario.base_dir) / scenario.source
    try:
        raw = safe_load(read_text(source, "scenario file"))
        given = raw["method"]["adaptive"]["profiles"] if scenario.adaptive_profiles else []
    except (KeyError, TypeError, ValueError, yaml.YAMLError):
        given = []
    for g in given if isinstance(given, list) else []:
        if isinstance(g, str):
            files.append(Path(g) if Path(g).is_absolute() else Path(scenario.base_dir) / g)
    return files


def collect(scenario: "Scenario") -> Dict[str, bytes]:
    """The files the loader opened for ``scenario``, by POSIX path relative to its folder (may start with ``..``).

    A file outside both the scenario's folder and the shipped scenarios folder is left out
    (the result then needs it at its original place to be plotted).
    """
    from .shipped import scenarios_root

    base = Path(scenario.base_dir).resolve()
    roots = [base]
    try:
        roots.append(scenarios_root().resolve())
    except FileNotFoundError:
        pass
    out: Dict[str, bytes] = {}
    for f in _opened(scenario):
        f = f.resolve()
        if not any(f == r or r in f.parents for r in roots) or regular_file_problem(f):
            continue
        if os.stat(f).st_size > MAX_TEXT_BYTES:
            continue
        out[PurePosixPath(Path(os.path.relpath(f, base))).as_posix()] = f.read_bytes()
    return out


def pack(files: Mapping[str, bytes]) -> Dict[str, np.ndarray]:
    """The ``.npz`` entries of ``files``: ``embedded_names`` (JSON list) and ``embedded_<i>`` (uint8)."""
    names = sorted(files)
    data: Dict[str, np.ndarray] = {"embedded_names": np.array(json.dumps(names))}
    for i, name in enumerate(names):
        data[f"embedded_{i}"] = np.frombuffer(files[name], dtype=np.uint8)
    return data


def unpack(z: Mapping[str, np.ndarray]) -> Dict[str, bytes]:
    """The files packed by :func:`pack` (empty for a result saved without them)."""
    if "embedded_names" not in z:
        return {}
    names = json.loads(str(z["embedded_names"]))
    return {name: np.asarray(z[f"embedded_{i}"], dtype=np.uint8).tobytes() for i, name in enumerate(names)}


def _cleanup() -> None:
    for d in _TEMP_DIRS:
        shutil.rmtree(d, ignore_errors=True)


def materialise(scenario_name: str, scenario_text: str, files: Mapping[str, bytes]) -> Path:
    """Write the scenario text and its files into a fresh temporary folder; returns the scenario's path.

    Relative paths keep their layout; one that leaves the scenario's folder (``../maps/...``)
    gets as many parent folders as it climbs. Absolute or otherwise unsafe names raise ValueError.
    """
    depth = 0
    for name in files:
        parts = PurePosixPath(name).parts
        leading = next((i for i, p in enumerate(parts) if p != ".."), len(parts))
        if PurePosixPath(name).is_absolute() or ".." in parts[leading:] or leading == len(parts):
            raise ValueError(f"embedded file {name!r}: not a relative path below the scenario's folders")
        depth = max(depth, leading)
    root = Path(tempfile.mkdtemp(prefix="hyperspring-result-"))
    if not _TEMP_DIRS:
        atexit.register(_cleanup)
    _TEMP_DIRS.append(root)
    folder = root.joinpath(*[f"d{i}" for i in range(depth)])
    folder.mkdir(parents=True, exist_ok=True)
    for name, content in files.items():
        target = (folder / name).resolve()
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(content)
    path = folder / Path(scenario_name).name
    path.write_text(scenario_text)
    return path
