"""Real scans in the core types: RangeScan's per-ray validity (a no return is
neither a wall nor free space) and the sensor's pose on the robot, honoured by every
GridMapper mode. Scans come from an exact ray caster in the cross maze."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtsom_nav import GridMapper, GridMapperParams, Odometry, Pose2D, RangeScan

W, A = 0.5, 4.0
WALLS = np.array(
    [
        [W, W, A, W], [W, -W, A, -W], [A, -W, A, W],
        [-W, W, -A, W], [-W, -W, -A, -W], [-A, -W, -A, W],
        [W, W, W, A], [-W, W, -W, A], [-W, A, W, A],
        [W, -W, W, -A], [-W, -W, -W, -A], [-W, -A, W, -A],
    ]
)  # fmt: skip
N, RANGE = 64, 4.0
INC = 2 * math.pi / N
# Sensor poses (x, y, heading) along the corridors of the cross.
SENSOR_POSES = [(x, 0.0, th) for x in np.arange(-3.4, 3.5, 0.4) for th in (0.0, 2.0)] + [
    (0.0, y, th) for y in np.arange(-3.4, 3.5, 0.4) for th in (1.0, -2.5)
]


def ray(x: float, y: float, a: float) -> float:
    d = np.array([math.cos(a), math.sin(a)])
    p0, e = WALLS[:, :2], WALLS[:, 2:] - WALLS[:, :2]
    den = d[0] * e[:, 1] - d[1] * e[:, 0]
    q = p0 - np.array([x, y])
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (q[:, 0] * e[:, 1] - q[:, 1] * e[:, 0]) / den
        u = (q[:, 0] * d[1] - q[:, 1] * d[0]) / den
    hit = (np.abs(den) > 1e-12) & (t > 1e-12) & (u >= 0) & (u <= 1)
    return float(min(t[hit].min(), RANGE)) if hit.any() else RANGE


def ranges_from(sx: float, sy: float, sth: float) -> np.ndarray:
    return np.array([ray(sx, sy, sth - math.pi + i * INC) for i in range(N)])


def compose(p, q):
    c, s = math.cos(p[2]), math.sin(p[2])
    return (p[0] + c * q[0] - s * q[1], p[1] + s * q[0] + c * q[1], p[2] + q[2])


def inverse(q):
    c, s = math.cos(q[2]), math.sin(q[2])
    return (-c * q[0] - s * q[1], s * q[0] - c * q[1], -q[2])


def increment(p, q) -> Odometry:
    c, s = math.cos(p[2]), math.sin(p[2])
    dx, dy = q[0] - p[0], q[1] - p[1]
    return Odometry(c * dx + s * dy, -s * dx + c * dy, math.remainder(q[2] - p[2], 2 * math.pi))


def test_range_scan_fields_default_and_round_trip():
    s = RangeScan(np.ones(4), -1.0, 0.5, 4.0)
    assert s.valid.dtype == np.bool_ and s.valid.all() and len(s.valid) == 4
    assert tuple(s.sensor_pose) == (0.0, 0.0, 0.0)
    s = RangeScan(
        np.ones(4), -1.0, 0.5, 4.0, valid=[True, False, True, True], sensor_pose=(0.7, 0.1, 0.2)
    )
    assert s.valid.tolist() == [True, False, True, True]
    assert tuple(s.sensor_pose) == (0.7, 0.1, 0.2)
    s.valid = None
    assert s.valid.all()
    s.sensor_pose = Pose2D(1.0, 2.0, 3.0)
    assert tuple(s.sensor_pose) == (1.0, 2.0, 3.0)


def test_valid_of_the_wrong_length_is_refused_naming_it():
    with pytest.raises(ValueError, match="valid: 3 flags for 4 rays"):
        RangeScan(np.ones(4), valid=[True, False, True])
    with pytest.raises(ValueError, match=r"valid\[1\] = 2"):
        RangeScan(np.ones(3), valid=[1, 2, 0])
    s = RangeScan(np.ones(4), -math.pi, 0.5, 4.0, valid=[1, 1, 0, 1])
    s.ranges = np.ones(5)  # now 4 flags for 5 rays: the mapper refuses it
    m = GridMapper(GridMapperParams(mode="odometry"))
    with pytest.raises(ValueError, match=r"RangeScan\.valid has 4 flags for 5 rays"):
        m.reset_episode((0.0, 0.0, 0.0), s)


@pytest.mark.parametrize("mode", ["scan_to_map", "icp_slam", "odometry", "ground_truth"])
def test_a_scan_of_no_returns_inserts_nothing_in_any_mode(mode):
    m = GridMapper(GridMapperParams(mode=mode))
    scan = RangeScan(np.full(N, 1.0), -math.pi, INC, RANGE, valid=np.zeros(N, dtype=bool))
    m.reset_episode((0.0, 0.0, 0.0), scan)
    m.update(scan, (0.1, 0.0, 0.0), true_pose=(0.1, 0.0, 0.0))
    assert (m.occupancy_grid().probability == 0.5).all()


def bogus_invalid(ranges: np.ndarray, bogus: float) -> RangeScan:
    """Every 4th ray a no return whose range reads `bogus`."""
    valid = np.ones(N, dtype=bool)
    valid[::4] = False
    r = ranges.copy()
    r[~valid] = bogus
    return RangeScan(r, -math.pi, INC, RANGE, valid=valid)


def test_map_at_true_poses_has_no_occupied_cell_along_an_invalid_ray():
    m = GridMapper(GridMapperParams(mode="ground_truth"))
    m.reset_episode(SENSOR_POSES[0])
    for pose in SENSOR_POSES:
        m.update(bogus_invalid(ranges_from(*pose), 0.3), (0.0, 0.0, 0.0), true_pose=pose)
    grid = m.occupancy_grid()
    p, res = grid.probability, grid.resolution
    for x, y, th in SENSOR_POSES:
        for i in range(0, N, 4):
            a = th - math.pi + i * INC
            for t in np.linspace(0.0, 0.3, 13):  # along the invalid ray, up to its bogus range
                col = int((x + t * math.cos(a) - grid.origin_x) // res)
                row = int((y + t * math.sin(a) - grid.origin_y) // res)
                assert p[row, col] <= 0.5, (x, y, th, i, t)
    acc = m.map_accuracy(WALLS)
    assert acc.occupied_correct == acc.occupied_cells > 200


@pytest.mark.parametrize("mode", ["scan_to_map", "icp_slam", "odometry"])
def test_an_invalid_rays_range_is_ignored_bit_for_bit(mode):
    runs = []
    for bogus in (0.3, 3.0):
        m = GridMapper(GridMapperParams(mode=mode))
        m.reset_episode(SENSOR_POSES[0], bogus_invalid(ranges_from(*SENSOR_POSES[0]), bogus))
        poses = []
        for prev, pose in zip(SENSOR_POSES[:18], SENSOR_POSES[1:18]):
            odo = increment(prev, pose)
            u = m.update(bogus_invalid(ranges_from(*pose), bogus), odo)
            poses.append(tuple(u.pose))
        runs.append((poses, m.occupancy_grid().probability))
    assert runs[0][0] == runs[1][0]
    assert np.array_equal(runs[0][1], runs[1][1])


SENSOR_ON_ROBOT = (0.3, 0.1, 0.5)  # x forward, y left, theta


def robot_pose_of(sensor_pose):
    return compose(sensor_pose, inverse(SENSOR_ON_ROBOT))


@pytest.mark.parametrize("honoured", [True, False])
def test_a_scan_with_a_sensor_offset_lands_on_the_walls(honoured):
    m = GridMapper(GridMapperParams(mode="ground_truth"))
    m.reset_episode(robot_pose_of(SENSOR_POSES[0]))
    for sp in SENSOR_POSES:
        scan = RangeScan(
            ranges_from(*sp),
            -math.pi,
            INC,
            RANGE,
            sensor_pose=SENSOR_ON_ROBOT if honoured else None,
        )
        m.update(scan, (0.0, 0.0, 0.0), true_pose=robot_pose_of(sp))
    acc = m.map_accuracy(WALLS)
    if honoured:
        assert acc.occupied_correct == acc.occupied_cells > 200
        assert acc.accuracy >= 0.97
    else:  # the same scans without the offset: the check above is sensitive to it
        assert acc.occupied_correct < 0.5 * acc.occupied_cells


@pytest.mark.parametrize("mode", ["scan_to_map", "icp_slam"])
def test_scan_matching_with_a_sensor_offset_stays_on_the_true_path(mode):
    m = GridMapper(GridMapperParams(mode=mode))
    rng = np.random.default_rng(7)
    path = [robot_pose_of(sp) for sp in SENSOR_POSES[:18]]
    scan = lambda sp: RangeScan(ranges_from(*sp), -math.pi, INC, RANGE, sensor_pose=SENSOR_ON_ROBOT)  # noqa: E731
    m.reset_episode(path[0], scan(SENSOR_POSES[0]))
    errors = []
    for k in range(1, 18):
        odo = increment(path[k - 1], path[k])
        noisy = Odometry(
            odo.dx * (1 + 0.05 * rng.standard_normal()),
            odo.dy,
            odo.dtheta + 0.01 * rng.standard_normal(),
        )
        u = m.update(scan(SENSOR_POSES[k]), noisy, true_pose=path[k])
        errors.append(u.position_error)
    # Along the corridor the noise drifts a little (measured 0.09 m at most); with the same
    # scans taken as if the sensor sat at the centre, the error reached 1.4 m.
    assert max(errors) < 0.15
    assert m.map_accuracy(WALLS).accuracy >= 0.9
