"""ROS map_server maps (YAML metadata + PGM/PNG image) to and from :class:`OccupancyGrid`.

Semantics are nav2_map_server's map_io (docs/scenarios.md, "Maps"), implemented once in
C++ (``src/io/map_rules.cpp``): the shade of a pixel is the mean of its R, G, B (and, in
trinary mode, alpha) channels; occupancy ``p = 1 - shade`` (``shade`` with ``negate``);
``p > occupied_thresh`` is occupied (100), ``p < free_thresh`` free (0), the rest unknown
(-1); ``scale`` marks a pixel that is not fully opaque unknown. A fully transparent pixel is
unknown in every mode (a documented departure). Image row 0 is the top (largest y); grids
have row 0 at the lowest y, so rows are flipped. Our grid holds only 0 / 100 / -1, so values
that ``scale`` and ``raw`` would make 1..99 become unknown (-1). Images and grids are limited
to :data:`MAX_MAP_PIXELS` pixels. :func:`grid_from_ros` reads a ROS ``nav_msgs/OccupancyGrid``
data array.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Union

import numpy as np
import yaml

from . import _core
from ._core import OccupancyGrid
import warnings
from ._optional import optional_module
from .safe_io import atomic_write_bytes, atomic_write_text

PathLike = Union[str, "os.PathLike[str]"]

__all__ = ["read_pgm", "write_pgm", "load_ros_map", "save_ros_map", "grid_from_array", "grid_from_ros",
           "map_pixel_values", "MAX_MAP_PIXELS"]

#: the largest map image or grid accepted [pixels] (C++ ``hyperspring::io::kMaxMapPixels``)
MAX_MAP_PIXELS: int = int(_core.MAX_MAP_PIXELS)
map_pixel_values = _core.map_pixel_values

def read_pgm(path: PathLike) -> tuple[np.ndarray, int]:
    """Read a binary (P5, 8 or 16-bit big-endian) or ASCII (P2) PGM image (the C++ reader).

    Returns
    -------
    image : (height, width) ndarray of uint16
        Pixel values in 0..maxval, row 0 the top row of the image.
    maxval : int
        Largest value, 1..65535.

    Raises
    ------
    FileNotFoundError
        The file does not exist.
    ValueError
        Not a PGM, truncated, or samples above maxval (the message names the file).
    """
    image, maxval = _core.read_pgm(os.fspath(path))
    return np.asarray(image), int(maxval)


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
    atomic_write_bytes(path, header + image.astype(dtype).tobytes())


def load_ros_map(yaml_path: PathLike) -> OccupancyGrid:
    """Load a ROS map_server map (the C++ reader, ``hyperspring::io::load_ros_map``).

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

    PGM images are read in C++; other formats (PNG, ...) are decoded here with Pillow (grey,
    grey + alpha, RGB or RGBA, 8 or 16 bits) and converted by the same C++ rules
    (``_core.map_image_to_grid``). Scenario files, read by the C++ loader, need PGM maps.
    An image above :data:`MAX_MAP_PIXELS` pixels raises ValueError before it is decoded.
    """
    yaml_path = os.fspath(yaml_path)
    image_path = Path(_core.map_image_path(yaml_path))  # checks the metadata first
    if image_path.suffix.lower() == ".pgm" or not image_path.is_file():
        return _core.load_ros_map(yaml_path)
    return _load_image_map(image_path, _core.map_metadata(yaml_path))


_BAND = 256  # image rows converted at a time: peak memory is the decoded image plus the grid


def _load_image_map(path: Path, meta: dict) -> OccupancyGrid:
    """The grid of an image Pillow reads, size checked first, converted band by band by the C++ rules."""
    Image = optional_module("PIL.Image")

    try:
        with warnings.catch_warnings():  # our own limit applies, below
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            img = Image.open(path)
    except Image.DecompressionBombError as e:
        raise ValueError(f"{path}: map image is too large ({e}); the limit is {MAX_MAP_PIXELS} pixels") from None
    except OSError as e:
        raise ValueError(f"{path}: cannot read the map image ({e})") from None
    with img:
        width, height = img.size
        if width * height > MAX_MAP_PIXELS:
            raise ValueError(f"{path}: map image is too large: {width}x{height} pixels, the limit is "
                             f"{MAX_MAP_PIXELS} pixels (MAX_MAP_PIXELS)")
        has_alpha = "A" in img.getbands() or "transparency" in img.info
        if img.mode in ("I;16", "I;16B", "I;16L"):
            target, maxval = None, 65535
        elif img.mode in ("L", "1") and not has_alpha:
            target, maxval = "L", 255
        elif img.mode in ("L", "LA", "1", "La") or (img.mode == "P" and img.palette is not None and img.palette.mode == "L"):
            target, maxval = "LA", 255  # grey and alpha
        else:
            target, maxval = ("RGBA" if has_alpha else "RGB"), 255
        cells = np.empty((height, width), dtype=np.int8)
        rules = (maxval, meta["mode"], meta["negate"], meta["occupied_thresh"], meta["free_thresh"])
        try:
            img.load()
            for r0 in range(0, height, _BAND):
                r1 = min(height, r0 + _BAND)
                band = img.crop((0, r0, width, r1))
                if target is None:
                    pixels = np.asarray(band, dtype=np.uint16)
                else:
                    pixels = np.asarray(band if band.mode == target else band.convert(target))
                # image row r is grid row height - 1 - r
                cells[height - r1:height - r0] = _core.map_pixel_values(pixels, *rules, cells=True)[::-1]
        except (OSError, ValueError) as e:
            raise ValueError(f"{path}: cannot decode the map image ({e})") from None
    return OccupancyGrid(cells, meta["resolution"], meta["origin"])


def grid_from_ros(data: "np.typing.ArrayLike", resolution: float, origin=(0.0, 0.0, 0.0), width: int | None = None,
                  height: int | None = None, occupied_threshold: int = 100, free_threshold: int = 0) -> OccupancyGrid:
    """A grid from a ROS ``nav_msgs/OccupancyGrid`` data array.

    Parameters
    ----------
    data : array-like of int
        Occupancy values -1 (unknown) or 0..100, row-major with row 0 at the origin (the lowest
        y), as ``OccupancyGrid.data`` is sent: either flat (``width * height`` values, with
        ``width`` and ``height`` given) or 2-D ``(height, width)``.
    resolution : float
        Cell size [m], > 0 (``info.resolution``).
    origin : (x, y) or (x, y, yaw)
        World pose of cell (0, 0)'s lower-left corner [m, m, rad] (``info.origin``); yaw must be 0.
    width, height : int, optional
        ``info.width`` (cells along x) and ``info.height``; required for flat data, checked for 2-D.
    occupied_threshold, free_threshold : int
        ``v >= occupied_threshold`` is occupied, ``0 <= v <= free_threshold`` free, anything else
        unknown. The defaults (100, 0) read nav2's intermediate values 1..99 as unknown, as AMCL
        does; e.g. (65, 25) reads a ``scale``-mode map by map_server's usual thresholds.

    Raises
    ------
    ValueError
        Wrong size or shape, a value outside -1..100, non-integer data, a rotated origin; the
        message names the argument.
    """
    a = np.asarray(data)
    if a.dtype.kind not in "iu":
        raise ValueError(f"data must hold integers (-1 or 0..100), got dtype {a.dtype}")
    if a.ndim == 2:
        if width is not None and width != a.shape[1] or height is not None and height != a.shape[0]:
            raise ValueError(f"data has shape (height, width) = {a.shape}, but width={width}, height={height}")
        height, width = a.shape
    elif a.ndim == 1:
        if width is None or height is None:
            raise ValueError("flat data needs width and height (info.width, info.height)")
    else:
        raise ValueError(f"data must be flat (width*height,) or (height, width), got shape {a.shape}")
    if a.size and (a.min() < -1 or a.max() > 100):
        k = int(np.flatnonzero((a.ravel() < -1) | (a.ravel() > 100))[0])
        raise ValueError(f"data[{k}] is {a.ravel()[k]}; occupancy values must be -1 (unknown) or 0..100")
    o = np.asarray(origin, dtype=float).ravel()
    if o.shape not in ((2,), (3,)):
        raise ValueError(f"origin must be (x, y) or (x, y, yaw), got {origin!r}")
    o = np.append(o, 0.0) if o.shape == (2,) else o
    return _core.grid_from_ros_data(a.ravel().astype(np.int32), int(width), int(height), float(resolution), o,
                                    int(occupied_threshold), int(free_threshold))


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
    atomic_write_text(yaml_path, yaml.safe_dump(meta, sort_keys=False))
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
