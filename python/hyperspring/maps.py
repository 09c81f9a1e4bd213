"""ROS map_server maps (YAML metadata + PGM/PNG image) to and from :class:`OccupancyGrid`.

Semantics follow nav2_map_server's map_io: a pixel of value ``v`` (of ``maxval``)
has occupancy ``p = (maxval - v) / maxval`` (``v / maxval`` with ``negate``);
``p >= occupied_thresh`` is occupied (100), ``p <= free_thresh`` free (0), the
rest unknown (-1). Image row 0 is the top (largest y); grids have row 0 at the
lowest y, so rows are flipped. Our grid holds only 0 / 100 / -1, so values that
``scale`` and ``raw`` would make 1..99 become unknown (-1); see docs/planner.md.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Union

import numpy as np
import yaml

from . import _core
from ._core import OccupancyGrid

PathLike = Union[str, "os.PathLike[str]"]

__all__ = ["read_pgm", "write_pgm", "load_ros_map", "save_ros_map", "grid_from_array"]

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
    Path(path).write_bytes(header + image.astype(dtype).tobytes())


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

    PGM images are read in C++; other formats (PNG, ...) are decoded here with Pillow and
    converted by the same C++ rules (``_core.map_image_to_grid``). Scenario files, read by the
    C++ loader, need PGM maps.
    """
    yaml_path = os.fspath(yaml_path)
    image_path = Path(_core.map_image_path(yaml_path))  # checks the metadata first
    if image_path.suffix.lower() == ".pgm" or not image_path.is_file():
        return _core.load_ros_map(yaml_path)
    from PIL import Image  # PNG and friends; pillow is a declared dependency

    with Image.open(image_path) as img:
        if img.mode in ("I;16", "I;16B", "I"):
            pixels, maxval = np.asarray(img, dtype=np.uint16), 65535
        else:  # colour: the luminance, as nav2 does
            pixels, maxval = np.asarray(img.convert("L"), dtype=np.uint16), 255
    return _core.map_image_to_grid(yaml_path, np.ascontiguousarray(pixels), maxval)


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
