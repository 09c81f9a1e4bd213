"""Maps with nav2 map_io's exact rules, pixel by pixel.

The reference below is written from nav2_map_server's loadMapFromFile rules (not from our C++):
shade = mean of R, G, B (plus alpha in trinary mode when the image has alpha) over maxval;
occ = 1 - shade (shade with negate); trinary: occ > occupied -> 100, occ < free -> 0, else -1;
scale: not fully opaque -> -1, the same ends, between -> rint((occ - free)/(occupied - free)*100);
raw: round(shade * 255) when in 0..100, else -1. Our one documented departure: a fully
transparent pixel is -1 in every mode.
"""
import math
import struct
import zlib

import numpy as np
import pytest
from PIL import Image

import hyperspring as hs
from hyperspring.maps import MAX_MAP_PIXELS, grid_from_ros, load_ros_map, map_pixel_values


def nav2_value(px, maxval, mode, negate, occ_t, free_t):
    px = [int(v) for v in px]
    alpha = px[-1] if len(px) in (2, 4) else None
    rgb = [px[0]] * 3 if len(px) <= 2 else px[:3]
    if alpha == 0:
        return -1  # departure (nav2 trinary: depends on the colour; black -> occupied)
    channels = rgb + ([alpha] if alpha is not None and mode == "trinary" else [])
    shade = sum(channels) / len(channels) / maxval
    if mode == "raw":
        v = math.floor(shade * 255 + 0.5)
        return v if 0 <= v <= 100 else -1
    if mode == "scale" and alpha is not None and alpha != maxval:
        return -1
    occ = shade if negate else 1.0 - shade
    if occ_t < occ:
        return 100
    if occ < free_t:
        return 0
    if mode == "trinary":
        return -1
    return int(np.rint((occ - free_t) / (occ_t - free_t) * 100.0))


MODES = [(m, n) for m in ("trinary", "scale", "raw") for n in (False, True)]


@pytest.mark.parametrize("mode,negate", MODES)
def test_every_grey_value_matches_the_rules(mode, negate):
    grey = np.arange(256, dtype=np.uint8).reshape(16, 16)
    got = map_pixel_values(grey, 255, mode, negate, 0.65, 0.196)
    want = [[nav2_value([v], 255, mode, negate, 0.65, 0.196) for v in row] for row in grey]
    np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("mode,negate", MODES)
@pytest.mark.parametrize("channels", [2, 3, 4])
def test_random_colour_and_alpha_pixels_match_the_rules(mode, negate, channels):
    rng = np.random.default_rng(channels)
    img = rng.integers(0, 256, size=(40, 50, channels), dtype=np.uint8)
    img[0, :, -1] = 255  # some fully opaque and fully transparent pixels for sure
    img[1, :, -1] = 0
    got = map_pixel_values(img, 255, mode, negate, 0.7, 0.3)
    want = [[nav2_value(img[r, c], 255, mode, negate, 0.7, 0.3) for c in range(img.shape[1])]
            for r in range(img.shape[0])]
    np.testing.assert_array_equal(got, want)


def test_named_pixels():
    # (pixel, mode, expected, why) spelled out
    table = [
        ((0, 255, 0), "trinary", 100, "pure green: mean 85 -> occupied (weighted luminance said unknown)"),
        ((0, 0, 255), "trinary", 100, "pure blue"),
        ((255, 255, 255, 0), "scale", -1, "transparent white in scale mode: unknown (was free)"),
        ((255, 255, 255, 254), "scale", -1, "scale: any transparency is unknown"),
        ((0, 0, 0, 0), "trinary", -1, "transparent black: unknown (was occupied)"),
        ((254, 254, 254, 255), "scale", 0, "opaque near-white: free"),
    ]
    for px, mode, want, why in table:
        got = map_pixel_values(np.array([[px]], dtype=np.uint8), 255, mode, False, 0.65, 0.25)
        assert got[0, 0] == want, why


def write_png(tmp_path, pixels, pil_mode, **meta):
    Image.fromarray(np.asarray(pixels, dtype=np.uint8), pil_mode).save(tmp_path / "m.png")
    keys = {"image": "m.png", "resolution": 0.1, "origin": [0.0, 0.0, 0.0], "negate": 0,
            "occupied_thresh": 0.65, "free_thresh": 0.25, **meta}
    (tmp_path / "m.yaml").write_text("".join(f"{k}: {v}\n" for k, v in keys.items()))
    return tmp_path / "m.yaml"


def test_rgba_png_through_pillow(tmp_path):
    px = [[[0, 0, 0, 0], [0, 0, 0, 255], [254, 254, 254, 255], [0, 255, 0, 255]]]
    g = load_ros_map(write_png(tmp_path, px, "RGBA"))
    # opaque green in an RGBA image: trinary averages alpha in, (0 + 255 + 0 + 255) / 4 -> occ 0.5, unknown
    np.testing.assert_array_equal(g.cells, [[-1, 100, 0, -1]])
    g = load_ros_map(write_png(tmp_path, [[[254, 254, 254, 0], [254, 254, 254, 200], [254, 254, 254, 255]]],
                               "RGBA", mode="scale"))
    np.testing.assert_array_equal(g.cells, [[-1, -1, 0]])


def test_grey_alpha_and_palette_png(tmp_path):
    g = load_ros_map(write_png(tmp_path, [[[0, 0], [0, 255], [254, 255]]], "LA"))
    np.testing.assert_array_equal(g.cells, [[-1, 100, 0]])
    img = Image.fromarray(np.array([[0, 1]], dtype=np.uint8), "P")
    img.putpalette([0, 255, 0, 254, 254, 254])
    img.save(tmp_path / "m.png")
    np.testing.assert_array_equal(load_ros_map(tmp_path / "m.yaml").cells, [[100, 0]])


@pytest.mark.parametrize("width,height", [(30000, 30000), (11000, 10000)])  # Pillow's bomb error / our limit
def test_huge_png_is_refused_before_decoding(tmp_path, width, height):
    # A 30000 x 30000 PNG (9e8 pixels: Pillow alone raises DecompressionBombError), written as a
    # bare header (IHDR + IEND) so the test allocates nothing: the size is refused before decoding.
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)  # 8-bit grey
    (tmp_path / "m.png").write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IEND", b""))
    (tmp_path / "m.yaml").write_text("image: m.png\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.25\n")
    with pytest.raises(ValueError, match=rf"m.png: map image is too large.*limit is {MAX_MAP_PIXELS} pixels"):
        load_ros_map(tmp_path / "m.yaml")


def test_huge_pgm_header_is_refused(tmp_path):
    (tmp_path / "m.pgm").write_bytes(b"P5 30000 30000 255\n")
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.25\n")
    with pytest.raises(ValueError, match="too large: 30000x30000 pixels"):
        load_ros_map(tmp_path / "m.yaml")


def test_p2_raster_line_starting_with_hash_is_an_error(tmp_path):
    (tmp_path / "m.pgm").write_text("P2\n2 2\n255\n#0 0\n254 254\n254 254\n")
    with pytest.raises(ValueError, match="comments are allowed only in the header"):
        hs.maps.read_pgm(str(tmp_path / "m.pgm"))


# ---- ROS occupancy arrays ------------------------------------------------------------------

def test_ros_grid_flat_and_2d():
    flat = [0, 100, -1, 50, 0, 100]  # row 0 (lowest y) first, as nav_msgs/OccupancyGrid sends it
    g = grid_from_ros(flat, 0.05, (1.0, 2.0, 0.0), width=3, height=2)
    np.testing.assert_array_equal(g.cells, [[0, 100, -1], [-1, 0, 100]])
    np.testing.assert_allclose(g.origin, [1.0, 2.0])
    g2 = grid_from_ros(np.array(flat, dtype=np.int8).reshape(2, 3), 0.05, (1.0, 2.0))
    np.testing.assert_array_equal(g2.cells, g.cells)
    g3 = grid_from_ros([[70, 20, 50]], 0.1, occupied_threshold=65, free_threshold=25)
    np.testing.assert_array_equal(g3.cells, [[100, 0, -1]])


@pytest.mark.parametrize("kwargs,match", [
    (dict(data=[0, 0, 0], width=2, height=2), "holds 3 values, expected width x height = 2x2 = 4"),
    (dict(data=[0, 0, 101, 0], width=2, height=2), r"data\[2\] is 101"),
    (dict(data=[[0, -5]]), r"data\[1\] is -5"),
    (dict(data=[0.5, 1.0], width=2, height=1), "must hold integers"),
    (dict(data=[0, 0]), "flat data needs width and height"),
    (dict(data=[[0, 0]], width=3), r"shape \(height, width\) = \(1, 2\)"),
    (dict(data=[0], width=1, height=1, origin=(0, 0, 0.5)), "rotated grids are unsupported"),
    (dict(data=[0], width=1, height=1, resolution=0.0), "resolution"),
])
def test_ros_grid_errors_name_the_problem(kwargs, match):
    kwargs.setdefault("resolution", 0.05)
    with pytest.raises(ValueError, match=match):
        grid_from_ros(**kwargs)


SCENARIO = """format: hyperspring-scenario/1
name: inline
workspace: {lower: [-1.0, -1.0], upper: [5.0, 3.0], walls: false}
obstacles:
  maps:
    - grid: {width: 4, height: 2, resolution: 0.5, origin: [2.0, 0.0, 0.0], data: GRID}
      offset: [0.0, 0.5]
object: {length: 1.0, width: 0.2}
robots: {radius: 0.1}
start: [0.0, 1.0, 0deg]
goal: [1.0, 1.0, 0deg]
"""


def test_inline_grid_in_a_scenario_file(tmp_path):
    from hyperspring.scenario import parse_scenario

    sc = parse_scenario(SCENARIO.replace("GRID", "[0, 100, 100, 0, -1, 0, 0, 100]"))
    g = sc.obstacles.maps[0]["grid"]
    np.testing.assert_array_equal(g.cells, [[0, 100, 100, 0], [-1, 0, 0, 100]])
    np.testing.assert_allclose(g.origin, [2.0, 0.5])  # offset applied
    rows = parse_scenario(SCENARIO.replace("GRID", "[[0, 100, 100, 0], [-1, 0, 0, 100]]"))
    np.testing.assert_array_equal(rows.obstacles.maps[0]["grid"].cells, g.cells)


@pytest.mark.parametrize("grid,match", [
    ("[0, 100]", r"obstacles.maps\[0\].grid.data: holds 2 values, expected width x height = 4x2 = 8"),
    ("[0, 100, 100, 0, -1, 0, 0, 101]", r"obstacles.maps\[0\].grid.data\[7\]"),
    ("[[0, 100, 100, 0], [-1, 0, 0]]", r"grid.data\[1\]: holds 3 values, expected width = 4"),
    ("[0, 100, 100, 0, -1, 0, 0, 0.5]", r"grid.data\[7\]"),
])
def test_inline_grid_errors_name_the_key(grid, match):
    from hyperspring.scenario import ScenarioError, parse_scenario

    with pytest.raises(ScenarioError, match=match):
        parse_scenario(SCENARIO.replace("GRID", grid))
