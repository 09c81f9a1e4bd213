"""ROS map loading (real maps and every mode on small maps), saving, OccupancyGrid
validation, box merging and inflation."""
from pathlib import Path

import numpy as np
import pytest

import hyperspring as hs
from hyperspring.maps import grid_from_array, load_ros_map, read_pgm, save_ros_map, write_pgm

MAPS = Path(__file__).resolve().parent.parent / "scenarios" / "maps"


def write_map(tmp_path, pixels, maxval=255, name="m", **meta):
    """Writes pixels (top row first) as a P5 PGM plus YAML; returns the YAML path."""
    write_pgm(tmp_path / f"{name}.pgm", np.asarray(pixels), maxval)
    keys = {"image": f"{name}.pgm", "resolution": 0.1, "origin": [1.0, -2.0, 0.0], "negate": 0,
            "occupied_thresh": 0.65, "free_thresh": 0.25}
    keys.update(meta)
    lines = [f"{k}: {v}" for k, v in keys.items() if v is not None]
    path = tmp_path / f"{name}.yaml"
    path.write_text("\n".join(lines) + "\n")
    return path


# ---- the real maps -------------------------------------------------------------------------

def test_turtlebot3_world_loads_with_known_cells():
    g = load_ros_map(MAPS / "turtlebot3_world" / "map.yaml")
    assert (g.rows, g.cols) == (384, 384)
    assert g.resolution == pytest.approx(0.05)
    np.testing.assert_allclose(g.origin, [-10.0, -10.0])
    assert g.cells.dtype == np.int8 and g.cells.shape == (384, 384)
    # Found by printing the cells around the world origin: the centre pillar's ring of occupied
    # cells spans rows/cols 197..202 (hollow inside, unknown); (-0.5, 0) is open floor.
    assert g.cell_of((0.02, 0.12)) == (202, 200)
    assert g.cells[202, 200] == 100
    assert g.cells[g.cell_of((-0.5, 0.0))] == 0
    assert g.cells[g.cell_of((0.0, 0.0))] == -1  # inside the pillar, never seen by the laser
    assert g.cells[g.cell_of((-9.0, -9.0))] == -1  # outside the arena


def test_depot_loads_with_known_cells():
    g = load_ros_map(MAPS / "depot" / "map.yaml")
    assert (g.rows, g.cols) == (307, 604)  # image 604 px wide, 307 high
    assert g.resolution == pytest.approx(0.05)
    np.testing.assert_allclose(g.origin, [0.0, 0.0])
    # Found by listing cells whose whole 3x3 neighbourhood is occupied: (123, 426) is the middle
    # one, at (21.325, 6.175). (5, 7.5) lies in a large open aisle.
    assert g.cell_of((21.325, 6.175)) == (123, 426)
    assert (g.cells[122:125, 425:428] == 100).all()
    assert (g.cells[g.cell_of((5.0, 7.5))] == 0)
    # free_thresh 0.25 > (255 - 205)/255: the grey border reads as free, so nothing is unknown.
    assert not (g.cells == -1).any()


@pytest.mark.parametrize("name", ["turtlebot3_world", "depot"])
def test_merge_covers_the_real_maps_exactly_with_few_boxes(name):
    g = load_ros_map(MAPS / name / "map.yaml")
    for unknown in (False, True):
        boxes = hs.planning.merge_occupied_boxes(g, unknown_is_occupied=unknown)
        cover = np.zeros((g.rows, g.cols), dtype=int)
        idx = np.rint((boxes - np.r_[g.origin, g.origin]) / g.resolution).astype(int)
        for c0, r0, c1, r1 in idx:
            assert c0 < c1 and r0 < r1
            cover[r0:r1, c0:c1] += 1
        blocked = (g.cells == 100) | (unknown & (g.cells == -1))
        np.testing.assert_array_equal(cover, blocked.astype(int))
        assert len(boxes) < blocked.sum() / 3
    polys = hs.planning.merge_occupied_cells(g)
    assert polys.shape == (len(hs.planning.merge_occupied_boxes(g)), 4, 2)
    x, y = polys[..., 0], polys[..., 1]
    area = 0.5 * (x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y).sum(axis=1)
    assert (area > 0).all()  # counter-clockwise


def test_boundary_points_lie_on_occupied_cells():
    g = load_ros_map(MAPS / "depot" / "map.yaml")
    pts = hs.planning.occupied_boundary_points(g)
    assert pts.shape[1] == 2 and 0 < len(pts) <= (g.cells == 100).sum()
    rc = np.floor((pts - g.origin) / g.resolution).astype(int)
    assert (g.cells[rc[:, 1], rc[:, 0]] == 100).all()


# ---- modes on small maps -------------------------------------------------------------------

PIXELS = np.array([[0, 100, 200], [254, 255, 150]], dtype=np.uint8)  # top row first
# p = (255 - v)/255: 1.0, 0.608, 0.216 / 0.004, 0.0, 0.412


def test_trinary_thresholds_and_row_flip(tmp_path):
    g = load_ros_map(write_map(tmp_path, PIXELS))
    # Row 0 of the grid is the image's bottom row.
    np.testing.assert_array_equal(g.cells, [[0, 0, -1], [100, -1, 0]])
    np.testing.assert_allclose(g.origin, [1.0, -2.0])
    assert g.resolution == pytest.approx(0.1)
    # Thresholds are strict, as nav2's: p = 0.75 exactly (pixel 25 of 100) is not > 0.75, and
    # p = 0.25 (pixel 75) is not < 0.25; one step further each way decides.
    g = load_ros_map(write_map(tmp_path, [[25, 24, 75, 76]], maxval=100, occupied_thresh=0.75, free_thresh=0.25))
    np.testing.assert_array_equal(g.cells, [[-1, 100, -1, 0]])


def test_negate(tmp_path):
    g = load_ros_map(write_map(tmp_path, PIXELS, negate=1))
    # p = v/255: 0, 0.392, 0.784 / 0.996, 1.0, 0.588
    np.testing.assert_array_equal(g.cells, [[100, 100, -1], [0, -1, 100]])


def test_scale_mode_keeps_the_ends_and_marks_between_unknown(tmp_path):
    g = load_ros_map(write_map(tmp_path, PIXELS, mode="scale"))
    np.testing.assert_array_equal(g.cells, [[0, 0, -1], [100, -1, 0]])


def test_raw_mode(tmp_path):
    g = load_ros_map(write_map(tmp_path, [[0, 100, 50], [101, 255, 0]], mode="raw",
                               occupied_thresh=None, free_thresh=None))
    np.testing.assert_array_equal(g.cells, [[-1, -1, 0], [0, 100, -1]])


def test_ascii_pgm_with_comments_and_16_bit(tmp_path):
    (tmp_path / "a.pgm").write_text("P2\n# a comment\n3 2 # trailing\n# another\n255\n0 255 205\n254 0 0\n")
    img, maxval = read_pgm(tmp_path / "a.pgm")
    assert maxval == 255
    np.testing.assert_array_equal(img, [[0, 255, 205], [254, 0, 0]])
    yaml_path = tmp_path / "a.yaml"
    yaml_path.write_text("image: a.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 0\n"
                         "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    np.testing.assert_array_equal(load_ros_map(yaml_path).cells, [[0, 100, 100], [100, 0, -1]])
    deep = np.array([[0, 65535], [30000, 65000]], dtype=np.uint16)
    g = load_ros_map(write_map(tmp_path, deep, maxval=65535, name="deep"))
    np.testing.assert_array_equal(g.cells, [[-1, 0], [100, 0]])
    np.testing.assert_array_equal(read_pgm(tmp_path / "deep.pgm")[0], deep)


def test_round_trip(tmp_path):
    rng = np.random.default_rng(5)
    cells = rng.choice(np.array([0, 100, -1], dtype=np.int8), size=(17, 23))
    g = hs.OccupancyGrid(cells, 0.025, (-3.5, 4.25))
    image = save_ros_map(g, tmp_path / "saved.yaml")
    assert image.name == "saved.pgm"
    back = load_ros_map(tmp_path / "saved.yaml")
    np.testing.assert_array_equal(back.cells, cells)
    assert back.resolution == g.resolution
    np.testing.assert_array_equal(back.origin, g.origin)


# ---- errors name the file and the key ------------------------------------------------------

def test_missing_files(tmp_path):
    with pytest.raises(FileNotFoundError, match="nope.yaml"):
        load_ros_map(tmp_path / "nope.yaml")
    path = write_map(tmp_path, PIXELS)
    (tmp_path / "m.pgm").unlink()
    with pytest.raises(FileNotFoundError, match=r"m\.yaml.*'image'"):
        load_ros_map(path)


@pytest.mark.parametrize("key", ["image", "resolution", "origin", "occupied_thresh", "free_thresh"])
def test_missing_key(tmp_path, key):
    path = write_map(tmp_path, PIXELS, **{key: None})
    with pytest.raises(ValueError, match=rf"m\.yaml: missing key '{key}'"):
        load_ros_map(path)


@pytest.mark.parametrize("meta, match", [
    ({"origin": [0.0, 0.0, 0.5]}, "yaw.*unsupported"),
    ({"origin": [0.0, 0.0]}, "'origin' must be"),
    ({"resolution": 0}, "'resolution' must be > 0"),
    ({"resolution": "fine"}, "'resolution' must be a finite number"),
    ({"mode": "fancy"}, "'mode' must be one of"),
    ({"negate": 2}, "'negate' must be 0 or 1"),
    ({"occupied_thresh": 1.5}, "'occupied_thresh' must be in"),
    ({"free_thresh": 0.9}, "'free_thresh' must be in"),
])
def test_bad_values(tmp_path, meta, match):
    with pytest.raises(ValueError, match=match):
        load_ros_map(write_map(tmp_path, PIXELS, **meta))


def test_bad_pgm(tmp_path):
    (tmp_path / "b.pgm").write_bytes(b"P5\n4 4\n255\n\x00\x01")
    with pytest.raises(ValueError, match="raster holds 2 samples"):
        read_pgm(tmp_path / "b.pgm")
    (tmp_path / "c.pgm").write_bytes(b"P6\n1 1\n255\n\x00\x00\x00")
    with pytest.raises(ValueError, match="not a PGM"):
        read_pgm(tmp_path / "c.pgm")


# ---- OccupancyGrid ---------------------------------------------------------------------------

def test_grid_bad_input_names_the_field():
    with pytest.raises(ValueError, match="resolution"):
        hs.OccupancyGrid(np.zeros((2, 3), np.int8), 0.0, (0, 0))
    with pytest.raises(ValueError, match="resolution"):
        hs.OccupancyGrid(np.zeros((2, 3), np.int8), -0.1, (0, 0))
    with pytest.raises(ValueError, match="origin"):
        hs.OccupancyGrid(np.zeros((2, 3), np.int8), 0.1, (0, 0, 0))
    with pytest.raises(ValueError, match="origin"):
        hs.OccupancyGrid(np.zeros((2, 3), np.int8), 0.1, (np.nan, 0))
    with pytest.raises(ValueError, match=r"cells must have shape \(rows, cols\)"):
        hs.OccupancyGrid(np.zeros(6, np.int8), 0.1, (0, 0))
    with pytest.raises(ValueError, match=r"got 7 at \(row, col\) = \(1, 2\)"):
        hs.OccupancyGrid(np.array([[0, 0, 0], [0, 0, 7]]), 0.1, (0, 0))
    with pytest.raises(TypeError, match="dtype"):
        hs.OccupancyGrid(np.zeros((2, 3)), 0.1, (0, 0))
    g = hs.OccupancyGrid(np.zeros((2, 3), np.int8), 0.1, (0, 0))
    with pytest.raises(ValueError, match=r"cells must have shape \(rows, cols\) = \(2, 3\), got \(3, 2\)"):
        g.cells = np.zeros((3, 2), np.int8)
    with pytest.raises(ValueError, match="resolution"):
        g.resolution = 0.0
    g.cells = np.array([[0, 100, -1], [0, 0, 0]])
    assert g.cells[0, 1] == 100
    with pytest.raises(ValueError, match="point must be finite"):
        g.cell_of((np.nan, 0.0))


def test_grid_from_array_and_queries():
    occ = np.zeros((4, 5), bool)
    occ[1, 2] = True
    unk = np.zeros((4, 5), bool)
    unk[3, 4] = True
    g = grid_from_array(occ, 0.5, (1.0, 2.0), unknown=unk)
    assert g.cells[1, 2] == 100 and g.cells[3, 4] == -1 and g.cells.sum() == 99
    assert g.cell_of((2.1, 2.6)) == (1, 2)
    np.testing.assert_allclose(g.cell_center(1, 2), [2.25, 2.75])
    assert g.blocked(1, 2) and g.blocked(3, 4, True) and not g.blocked(3, 4, False)
    assert g.blocked(-1, 0) and not g.blocked(0, 0)


def test_inflate_single_cell_by_known_radii():
    cells = np.zeros((9, 9), np.int8)
    cells[4, 4] = 100
    g = hs.OccupancyGrid(cells, 0.05, (0, 0))
    assert (hs.geometry.inflate(g, 0.0).cells == 100).sum() == 1
    assert (hs.geometry.inflate(g, 0.05).cells == 100).sum() == 9
    inflated = hs.geometry.inflate(g, 0.06).cells == 100
    expected = np.zeros((9, 9), bool)
    expected[2:7, 2:7] = True
    expected[[2, 2, 6, 6], [2, 6, 2, 6]] = False  # corners are sqrt(2)*0.05 away
    np.testing.assert_array_equal(inflated, expected)
    # A disc of radius 0.2: a cell is marked when the gap between squares is < 4 cells.
    dr, dc = np.mgrid[-4:5, -4:5]
    gap = np.hypot(np.maximum(abs(dr) - 1, 0), np.maximum(abs(dc) - 1, 0)) * 0.05
    np.testing.assert_array_equal(hs.geometry.inflate(g, 0.2).cells == 100, gap < 0.2)
    with pytest.raises(ValueError, match="radius"):
        hs.geometry.inflate(g, -1.0)
