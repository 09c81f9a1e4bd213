"""A constructible LaserScan with ROS field names: REP 117 values, to_points,
validation errors that name the field."""
import math

import numpy as np
import pytest

import hyperspring as hs


def scan(**kw):
    args = dict(angle_min=-math.pi / 2, angle_max=math.pi / 2, angle_increment=math.pi / 2, range_min=0.1,
                range_max=5.0, ranges=[1.0, 2.0, 3.0])
    args.update(kw)
    return hs.sim.LaserScan(**args)


def test_fields_and_points():
    s = scan(intensities=[10, 20, 30], time=2.5, robot=1)
    assert (s.angle_min, s.angle_increment, s.range_max, s.time, s.robot) == (-math.pi / 2, math.pi / 2, 5.0, 2.5, 1)
    np.testing.assert_array_equal(s.intensities, [10, 20, 30])
    # beams at -90, 0, +90 deg in the sensor frame; sensor at (1, 2) facing +y
    pts = s.to_points((1.0, 2.0, math.pi / 2))
    np.testing.assert_allclose(pts, [[2.0, 2.0], [1.0, 4.0], [-2.0, 2.0]], atol=1e-12)
    assert s.valid_returns() == 3
    assert len(scan().intensities) == 0


def test_rep117_values_are_not_points():
    s = scan(angle_increment=math.pi / 4, ranges=[math.inf, -math.inf, math.nan, 0.05, 1.0])
    # +inf no return, -inf too close, NaN invalid, 0.05 < range_min: only the last is a point
    pts = s.to_points((0.0, 0.0, 0.0))
    np.testing.assert_allclose(pts, [[0.0, 1.0]], atol=1e-12)
    assert s.valid_returns() == 1
    assert len(scan(ranges=[9.0, 9.0, 9.0]).to_points((0, 0, 0))) == 0  # beyond range_max


def test_clockwise_scan_with_negative_increment():
    s = scan(angle_min=0.0, angle_max=-math.pi / 2, angle_increment=-math.pi / 2, ranges=[1.0, 1.0])
    np.testing.assert_allclose(s.to_points((0, 0, 0)), [[1.0, 0.0], [0.0, -1.0]], atol=1e-12)


@pytest.mark.parametrize("kw,match", [
    (dict(angle_increment=0.0), "scan.angle_increment must be non-zero"),
    (dict(angle_min=math.nan), "scan.angle_min must be finite"),
    (dict(range_min=-1.0), "scan.range_min must be >= 0"),
    (dict(range_max=0.05), "scan.range_max must be > range_min"),
    (dict(ranges=[1.0, 2.0]), "ranges holds 2 beams, but .* = 3"),
    (dict(ranges=[]), "scan.ranges must hold at least one beam"),
    (dict(ranges=[[1.0, 2.0, 3.0]]), r"ranges must have shape \(N,\)"),
    (dict(intensities=[1.0]), "scan.intensities must be empty or hold one value per beam"),
    (dict(robot=2), "scan.robot must be 0 or 1"),
])
def test_bad_scans_name_the_field(kw, match):
    with pytest.raises(ValueError, match=match):
        scan(**kw)


def test_simulator_scans_are_valid_scans():
    from hyperspring.scenario import load_scenario
    from pathlib import Path

    sc = load_scenario(Path(__file__).resolve().parent.parent / "scenarios" / "doorway.yaml").with_overrides(quick=True)
    sim = hs.Simulator(sc.scene())
    sim.step()
    s = sim.scan(0)
    copy = hs.sim.LaserScan(angle_min=s.angle_min, angle_max=s.angle_max, angle_increment=s.angle_increment,
                        range_min=s.range_min, range_max=s.range_max, ranges=s.ranges)
    np.testing.assert_array_equal(copy.to_points(s.pose_believed), s.points_believed())
