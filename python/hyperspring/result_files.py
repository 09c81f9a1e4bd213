"""The data files a saved result carries with its scenario, so that an ``.npz`` is self-contained.

A result embeds its scenario file's text (``scenario_yaml``) and, here, the bytes of every
file that scenario refers to (map YAMLs, their images, data files; found by
:func:`hyperspring.shipped.referenced_files`), keyed by their path relative to the
scenario's folder. ``hyperspring plot`` then works after the scenario and its maps have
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
from typing import Dict, List, Mapping

import numpy as np
from .shipped import referenced_files

__all__ = ["collect", "pack", "unpack", "materialise"]

_TEMP_DIRS: List[Path] = []


def collect(scenario_file: Path) -> Dict[str, bytes]:
    """The files ``scenario_file`` refers to, by their POSIX path relative to its folder (may start with ``..``)."""
    if not scenario_file.is_file():
        return {}
    base = scenario_file.resolve().parent
    return {PurePosixPath(Path(os.path.relpath(f, base))).as_posix(): f.read_bytes()
            for f in referenced_files(scenario_file)}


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
