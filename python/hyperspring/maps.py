"""ROS map_server maps (YAML metadata + PGM/PNG image) to and from :class:`OccupancyGrid`.

Semantics follow nav2_map_server's map_io: a pixel of value ``v`` (of ``maxval``)
has occupancy ``p = (maxval - v) / maxval`` (``v / maxval`` with ``negate``);
``p >= occupied_thresh`` is occupied (100), ``p <= free_thresh`` free (0), the
rest unknown (-1). Image row 0 is the top (largest y); grids have row 0 at the
lowest y, so rows are flipped. Our grid holds only 0 / 100 / -1, so values that
``scale`` and ``raw`` would make 1..99 become unknown (-1); see docs/planner.md.
"""
from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Union

import numpy as np
import yaml

from ._core import OccupancyGrid

PathLike = Union[str, "os.PathLike[str]"]

__all__ = ["read_pgm", "write_pgm", "load_ros_map", "save_ros_map", "grid_from_array"]

_MODES = ("trinary", "scale", "raw")


def _pgm_tokens(data: bytes, path: PathLike, count: int):
    """The first ``count`` header tokens of a PGM and the offset just past the last one."""
    tokens, i, n = [], 2, len(data)
    while len(tokens) < count:
        while i < n and data[i : i + 1].isspace():
            i += 1
        if i < n and data[i : i + 1] == b"#":  # comment to end of line
            while i < n and data[i : i + 1] not in (b"\n", b"\r"):
                i += 1
            continue
        start = i
        while i < n and not data[i : i + 1].isspace() and data[i : i + 1] != b"#":
            i += 1
        if start == i:
            raise ValueError(f"{path}: truncated PGM header (expected width, height and maxval)")
        tokens.append(data[start:i])
    return tokens, i


def read_pgm(path: PathLike) -> tuple[np.ndarray, int]:
    """Read a binary (P5) or ASCII (P2) PGM image.

    Parameters
    ----------
    path : str or os.PathLike
        The image file.

    Returns
    -------
    image : (height, width) ndarray of uint16
        Pixel values in 0..maxval, row 0 the top row of the image.
    maxval : int
        Largest value, 1..65535 (16-bit binary samples are big-endian, as the format says).
    """
    data = Path(path).read_bytes()
    magic = data[:2]
    if magic not in (b"P5", b"P2"):
        raise ValueError(f"{path}: not a PGM image (magic must be P5 or P2, got {magic!r})")
    tokens, offset = _pgm_tokens(data, path, 3)
    try:
        width, height, maxval = (int(t) for t in tokens)
    except ValueError:
        raise ValueError(f"{path}: PGM header values must be integers, got {[t.decode(errors='replace') for t in tokens]}") from None
    if width < 1 or height < 1:
        raise ValueError(f"{path}: PGM width and height must be >= 1, got {width}x{height}")
    if not 1 <= maxval <= 65535:
        raise ValueError(f"{path}: PGM maxval must be in 1..65535, got {maxval}")
    count = width * height
    if magic == b"P5":
        offset += 1  # exactly one whitespace byte separates the header from the raster
        dtype = np.dtype(">u2") if maxval > 255 else np.dtype("u1")
        raster = np.frombuffer(data, dtype=dtype, count=-1, offset=offset) if offset <= len(data) else np.empty(0, dtype)
        if raster.size < count:
            raise ValueError(f"{path}: PGM raster holds {raster.size} samples, expected {width}x{height} = {count}")
        image = raster[:count].astype(np.uint16)
    else:
        body = data[offset:].split()
        words = [w for w in body if not w.startswith(b"#")]
        if len(words) < count:
            raise ValueError(f"{path}: ASCII PGM holds {len(words)} samples, expected {width}x{height} = {count}")
        image = np.array([int(w) for w in words[:count]], dtype=np.int64)
        if image.min() < 0 or image.max() > maxval:
            raise ValueError(f"{path}: PGM samples must lie in 0..{maxval}")
        image = image.astype(np.uint16)
    if image.max(initial=0) > maxval:
        raise ValueError(f"{path}: PGM samples must lie in 0..{maxval}, got {int(image.max())}")
    return image.reshape(height, width), maxval


def write_pgm(path: PathLike, image: np.ndarray, maxval: int = 255) -> None:
    """Write a binary (P5) PGM.

    Parameters
    ----------
    path : str or os.PathLike
    image : (height, width) integer ndarray
        Values in 0..maxval, row 0 the top row.
    maxval : int
        1..65535; above 255 samples are written as big-endian 16-bit.
    """
    image = np.asarray(image)
    if image.ndim != 2:
        raise ValueError(f"image must have shape (height, width), got {image.shape}")
    if not 1 <= maxval <= 65535:
        raise ValueError(f"maxval must be in 1..65535, got {maxval}")
    if image.size and (image.min() < 0 or image.max() > maxval):
        raise ValueError(f"image values must lie in 0..{maxval}")
    dtype = ">u2" if maxval > 255 else "u1"
    header = f"P5\n{image.shape[1]} {image.shape[0]}\n{maxval}\n".encode()
    Path(path).write_bytes(header + image.astype(dtype).tobytes())


def _read_image(path: Path, yaml_path: PathLike) -> tuple[np.ndarray, int]:
    if not path.is_file():
        raise FileNotFoundError(f"{yaml_path}: image file {str(path)!r} (key 'image') does not exist")
    if path.suffix.lower() == ".pgm":
        return read_pgm(path)
    from PIL import Image  # PNG and friends; pillow is a declared dependency

    with Image.open(path) as img:
        if img.mode in ("I;16", "I;16B", "I"):
            return np.asarray(img, dtype=np.uint16), 65535
        # Colour: average of the RGB channels as nav2 does; alpha < 1 marks unknown (handled below).
        return np.asarray(img.convert("L"), dtype=np.uint16), 255


def _require(meta: dict, key: str, yaml_path: PathLike):
    if key not in meta:
        raise ValueError(f"{yaml_path}: missing key {key!r}")
    return meta[key]


def _number(meta: dict, key: str, yaml_path: PathLike, default=None) -> float:
    value = meta.get(key, default) if default is not None else _require(meta, key, yaml_path)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{yaml_path}: key {key!r} must be a finite number, got {value!r}")
    return float(value)


def load_ros_map(yaml_path: PathLike) -> OccupancyGrid:
    """Load a ROS map_server map.

    Parameters
    ----------
    yaml_path : str or os.PathLike
        The map's YAML file. Keys: ``image`` (relative to the YAML file, or absolute),
        ``resolution`` [m/px] > 0, ``origin`` [x, y, yaw] of the lower-left pixel [m, m, rad]
        (yaw must be 0), ``negate`` (0/1, default 0), ``occupied_thresh`` and ``free_thresh``
        (0 <= free_thresh <= occupied_thresh <= 1; required for trinary and scale), ``mode``
        (``trinary`` default, ``scale``, ``raw``).

    Returns
    -------
    OccupancyGrid
        (height, width) cells, row 0 the image's bottom row, values 0 / 100 / -1.

    Raises
    ------
    FileNotFoundError
        The YAML or the image does not exist.
    ValueError
        Unparsable file, missing key or bad value (the message names the file and the key).
    """
    yaml_path = Path(yaml_path)
    if not yaml_path.is_file():
        raise FileNotFoundError(f"map YAML {str(yaml_path)!r} does not exist")
    try:
        meta = yaml.safe_load(yaml_path.read_text())
    except yaml.YAMLError as e:
        raise ValueError(f"{yaml_path}: not valid YAML ({e})") from None
    if not isinstance(meta, dict):
        raise ValueError(f"{yaml_path}: expected a mapping of keys, got {type(meta).__name__}")

    image_name = _require(meta, "image", yaml_path)
    if not isinstance(image_name, str) or not image_name:
        raise ValueError(f"{yaml_path}: key 'image' must be a file name, got {image_name!r}")
    resolution = _number(meta, "resolution", yaml_path)
    if resolution <= 0:
        raise ValueError(f"{yaml_path}: key 'resolution' must be > 0, got {resolution!r}")
    origin = _require(meta, "origin", yaml_path)
    if (not isinstance(origin, (list, tuple)) or len(origin) != 3
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in origin)):
        raise ValueError(f"{yaml_path}: key 'origin' must be [x, y, yaw] of finite numbers, got {origin!r}")
    if origin[2] != 0:
        raise ValueError(f"{yaml_path}: key 'origin' has yaw {origin[2]!r}; rotated maps are unsupported (yaw must be 0)")
    mode = meta.get("mode", "trinary")
    if mode not in _MODES:
        raise ValueError(f"{yaml_path}: key 'mode' must be one of {', '.join(_MODES)}, got {mode!r}")
    negate = meta.get("negate", 0)
    if negate not in (0, 1) or isinstance(negate, float):
        raise ValueError(f"{yaml_path}: key 'negate' must be 0 or 1, got {negate!r}")
    if mode != "raw":
        occupied = _number(meta, "occupied_thresh", yaml_path)
        free = _number(meta, "free_thresh", yaml_path)
        if not 0.0 <= occupied <= 1.0:
            raise ValueError(f"{yaml_path}: key 'occupied_thresh' must be in [0, 1], got {occupied!r}")
        if not 0.0 <= free <= occupied:
            raise ValueError(f"{yaml_path}: key 'free_thresh' must be in [0, occupied_thresh = {occupied!r}], got {free!r}")

    image_path = Path(image_name)
    if not image_path.is_absolute():
        image_path = yaml_path.parent / image_path
    image, maxval = _read_image(image_path, yaml_path)
    values = image.astype(np.float64)
    if mode == "raw":
        # The value is the cell as-is; 0 and 100 are representable, 1..99 (intermediate
        # occupancy) and > 100 become unknown.
        cells = np.where(values == 0, 0, np.where(values == 100, 100, -1))
    else:
        p = values / maxval if negate else (maxval - values) / maxval
        # trinary and scale agree on the two ends; scale's in-between 1..99 is unknown here.
        cells = np.where(p >= occupied, 100, np.where(p <= free, 0, -1))
    return OccupancyGrid(np.ascontiguousarray(cells[::-1], dtype=np.int8), resolution, (float(origin[0]), float(origin[1])))


def save_ros_map(grid: OccupancyGrid, yaml_path: PathLike, image: str | None = None) -> Path:
    """Save a grid as a trinary ROS map (as map_saver writes it).

    Pixels: free 254, occupied 0, unknown 205, with ``occupied_thresh`` 0.65 and
    ``free_thresh`` 0.196 (205 reads back as unknown, 254 as free, 0 as occupied).

    Parameters
    ----------
    grid : OccupancyGrid
    yaml_path : str or os.PathLike
        The YAML file to write; the PGM goes beside it.
    image : str, optional
        Image file name relative to the YAML (default: the YAML's stem + ``.pgm``).

    Returns
    -------
    pathlib.Path
        The image's path.
    """
    yaml_path = Path(yaml_path)
    image = image or yaml_path.with_suffix(".pgm").name
    cells = grid.cells
    pixels = np.full(cells.shape, 205, dtype=np.uint8)
    pixels[cells == 0] = 254
    pixels[cells == 100] = 0
    image_path = yaml_path.parent / image
    write_pgm(image_path, pixels[::-1])
    meta = {
        "image": image,
        "mode": "trinary",
        "resolution": float(grid.resolution),
        "origin": [float(grid.origin[0]), float(grid.origin[1]), 0.0],
        "negate": 0,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
    }
    yaml_path.write_text(yaml.safe_dump(meta, sort_keys=False))
    return image_path


def grid_from_array(occupied: np.ndarray, resolution: float = 0.05, origin=(0.0, 0.0),
                    unknown: np.ndarray | None = None) -> OccupancyGrid:
    """A grid from boolean masks, row 0 at the lowest y.

    Parameters
    ----------
    occupied : (rows, cols) array-like of bool
        True for occupied cells.
    resolution : float
        Cell size [m], > 0.
    origin : (2,) array-like
        World position of cell (0, 0)'s lower-left corner [m].
    unknown : (rows, cols) array-like of bool, optional
        True for unknown cells (occupied wins where both are set).
    """
    occupied = np.asarray(occupied, dtype=bool)
    if occupied.ndim != 2:
        raise ValueError(f"occupied must have shape (rows, cols), got {occupied.shape}")
    cells = np.zeros(occupied.shape, dtype=np.int8)
    if unknown is not None:
        unknown = np.asarray(unknown, dtype=bool)
        if unknown.shape != occupied.shape:
            raise ValueError(f"unknown must have the shape of occupied {occupied.shape}, got {unknown.shape}")
        cells[unknown] = -1
    cells[occupied] = 100
    return OccupancyGrid(cells, resolution, origin)
