"""GridMapper from Python: the map as numpy, the ROS round trip, localization against
odometry, determinism, and clear errors for bad input. Scans come from a small exact
simulator of the cross maze (corridors 1 m wide, arms 4 m from the centre)."""

from __future__ import annotations

import math
import pickle
import struct

import numpy as np
import pytest

import gtsom_nav
from gtsom_nav import GridMapper, GridMapperParams, LocalizationMode, Odometry, Pose2D
from gtsom_nav.io.ros_map import read_ros_map_yaml

# ---- a cross maze simulator (exact walls, the World's odometry noise model) ----------------


@pytest.mark.parametrize("mode", ["scan_to_map", "icp_slam", "odometry"])
def test_huge_odometry_and_far_starts_are_refused_not_a_crash(mode):
    # Regression: after one step, odometry (1e6, 0, 0) segfaulted the interpreter, 1e10 aborted
    # on MRPT's assert, and reset_episode((1e7, 0, 0)) segfaulted.
    m = GridMapper(GridMapperParams(mode=mode))
    m.reset_episode((0.0, 0.0, 0.0))
    m.update(np.ones(16), (0.1, 0.0, 0.0))
    grid = m.occupancy_grid()
    for odometry in [(1e6, 0.0, 0.0), (1e10, 0.0, 0.0), (0.0, 450.0, 0.0)]:
        with pytest.raises(
            ValueError, match=r"odometry puts the robot at .*(max_map_size|largest)"
        ):
            m.update(np.ones(16), odometry)
    with pytest.raises(ValueError, match="max_map_size = 400 m"):
        m.update(np.ones(16), (400.0, 0.0, 0.0))
    for start in [(1e7, 0.0, 0.0), (0.0, -1e5, 0.0)]:
        with pytest.raises(ValueError, match="start pose puts the robot"):
            m.reset_episode(start)
    assert m.steps == 1
    assert np.array_equal(m.occupancy_grid().probability, grid.probability)
    m.update(np.ones(16), (0.1, 0.0, 0.0))  # still works
    assert m.steps == 2


def test_max_map_size_is_a_validated_parameter():
    assert GridMapperParams().max_map_size == 400.0
    with pytest.raises(ValueError, match=r"max_map_size must be finite and >= 2 initial_half"):
        GridMapper(GridMapperParams(max_map_size=4.0))
    with pytest.raises(ValueError, match=r"max_map_size is more than 40000 cells"):
        GridMapper(GridMapperParams(max_map_size=3000.0))
    m = GridMapper(GridMapperParams(mode="odometry", max_map_size=20.0))
    m.reset_episode((0.0, 0.0, 0.0))
    m.update(np.ones(16), (3.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="max_map_size = 20 m"):
        m.update(np.ones(16), (8.0, 0.0, 0.0))


W, A = 0.5, 4.0
CROSS_WALLS = np.array(
    [
        [W, W, A, W], [W, -W, A, -W], [A, -W, A, W],
        [-W, W, -A, W], [-W, -W, -A, -W], [-A, -W, -A, W],
        [W, W, W, A], [-W, W, -W, A], [-W, A, W, A],
        [W, -W, W, -A], [-W, -W, -W, -A], [-W, -A, W, -A],
    ]
)  # fmt: skip
STARTS = [(3.5, 0.0, math.pi), (0.0, 3.5, -math.pi / 2), (-3.5, 0.0, 0.0), (0.0, -3.5, math.pi / 2)]
N_RAYS, RANGE_MAX = 16, 4.0


def ray_distance(x: float, y: float, a: float) -> float:
    d = np.array([math.cos(a), math.sin(a)])
    p0, e = CROSS_WALLS[:, :2], CROSS_WALLS[:, 2:] - CROSS_WALLS[:, :2]
    den = d[0] * e[:, 1] - d[1] * e[:, 0]
    ok = np.abs(den) > 1e-12
    q = p0 - np.array([x, y])
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (q[:, 0] * e[:, 1] - q[:, 1] * e[:, 0]) / den
        u = (q[:, 0] * d[1] - q[:, 1] * d[0]) / den
    hit = ok & (t > 1e-12) & (u >= 0) & (u <= 1)
    return float(t[hit].min()) if hit.any() else math.inf


class CrossSim:
    """Turn 90 degrees or drive 0.5 m; odometry with variance-form alphas (0.0004 = 2%)."""

    def __init__(self, seed: int, alpha: float = 0.0004, range_sigma: float = 0.01):
        self.rng = np.random.default_rng(seed)
        self.alpha, self.sigma = alpha, range_sigma
        self.pose = np.array(STARTS[0])

    def scan(self) -> np.ndarray:
        x, y, th = self.pose
        r = np.array(
            [ray_distance(x, y, th - math.pi + i * 2 * math.pi / N_RAYS) for i in range(N_RAYS)]
        )
        echo = r < RANGE_MAX
        r[echo] = np.clip(
            r[echo] + self.sigma * self.rng.standard_normal(echo.sum()), 0, RANGE_MAX - 1e-6
        )
        r[~echo] = RANGE_MAX
        return r

    def step(self):
        x, y, th = self.pose
        ahead = min(
            ray_distance(x - math.sin(th) * o, y + math.cos(th) * o, th) for o in (-0.15, 0, 0.15)
        )
        if ahead - 0.15 >= 0.52 and self.rng.random() < 0.7:
            rot, trans = 0.0, 0.5
        else:
            rot, trans = (math.pi / 2 if self.rng.random() < 0.5 else -math.pi / 2), 0.0
        self.pose = np.array(
            [
                x + trans * math.cos(th),
                y + trans * math.sin(th),
                math.remainder(th + rot, 2 * math.pi),
            ]
        )
        a = self.alpha
        r1 = math.sqrt(a * trans**2) * self.rng.standard_normal()
        t = trans + math.sqrt(a * trans**2 + a / 4 * rot**2) * self.rng.standard_normal()
        r2 = rot + math.sqrt(a * rot**2 + a * trans**2) * self.rng.standard_normal()
        return (
            self.scan(),
            Odometry(t * math.cos(r1), t * math.sin(r1), r1 + r2),
            Pose2D(*self.pose),
        )


def drive(mapper: GridMapper, seed: int, steps: int, episode_len: int = 100, **sim_kw) -> float:
    """Random walk with an episode reset every episode_len steps; returns the run's ATE."""
    sim = CrossSim(seed, **sim_kw)
    sq = 0.0
    for k in range(steps):
        if k % episode_len == 0:
            sim.pose = np.array(STARTS[(k // episode_len) % 4])
            mapper.reset_episode(tuple(sim.pose), sim.scan())
        ranges, odo, truth = sim.step()
        u = mapper.update(ranges, odo, truth)
        sq += u.position_error**2
    return math.sqrt(sq / steps)


# ---- parameters -----------------------------------------------------------------------------


def test_params_defaults_modes_and_names():
    p = GridMapperParams()
    assert p.mode == LocalizationMode.scan_to_map
    assert p.resolution == 0.05
    assert GridMapperParams(mode="icp_slam").mode == LocalizationMode.icp_slam
    assert GridMapperParams(mode=LocalizationMode.mcl).mode == LocalizationMode.mcl
    p.icp_min_goodness = 0.6
    assert p.icp_min_goodness == 0.6
    assert GridMapperParams(odom_alpha1=0.001).odom_alpha1 == 0.001
    assert "GridMapperParams(" in repr(p)


@pytest.mark.parametrize("resolution", [0.0, -0.05, float("nan")])
def test_bad_resolution_raises_naming_the_field(resolution):
    with pytest.raises(ValueError, match="resolution"):
        GridMapperParams(resolution=resolution)


def test_unknown_mode_string_raises():
    p = GridMapperParams()
    with pytest.raises(ValueError, match=r"'slam'.*icp_slam"):
        p.mode = "slam"
    with pytest.raises((TypeError, ValueError), match="slam"):
        GridMapperParams(mode="slam")
    with pytest.raises(TypeError, match="unknown parameter 'resolutoin'"):
        GridMapperParams(resolutoin=0.1)


def test_bad_params_set_after_construction_raise_when_the_mapper_is_built():
    p = GridMapperParams()
    p.icp_min_goodness = 2.0
    with pytest.raises(ValueError, match="icp_min_goodness"):
        GridMapper(p)
    with pytest.raises(ValueError, match="mcl_particles"):
        GridMapperParams(mcl_particles=0)


# ---- bad input never crashes ------------------------------------------------------------------


def test_bad_scans_and_poses_raise_clear_errors():
    m = GridMapper(GridMapperParams(mode="odometry"))
    with pytest.raises(RuntimeError, match="reset_episode"):
        m.update(np.ones(16), (0.0, 0.0, 0.0))
    m.reset_episode((0.0, 0.0, 0.0))
    m.update(np.ones(16), (0.1, 0.0, 0.0))
    with pytest.raises(ValueError, match="16"):
        m.update(np.ones(15), (0.0, 0.0, 0.0))  # another ray count than the first scan's
    bad = np.ones(16)
    bad[2] = np.nan
    with pytest.raises(ValueError, match=r"ranges\[2\]"):
        m.update(bad, (0.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="range_max"):
        m.update(np.full(16, 9.0), (0.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="1-D"):
        m.update(np.ones((4, 4)), (0.0, 0.0, 0.0))
    with pytest.raises(TypeError, match="dtype"):
        m.update(np.array(["a"] * 16), (0.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="odometry"):
        m.update(np.ones(16), (0.0, 0.0))
    with pytest.raises(ValueError, match="true_pose"):
        m.update(np.ones(16), (0.0, 0.0, 0.0), (0.0, float("nan"), 0.0))
    with pytest.raises(ValueError, match="start"):
        m.reset_episode((0.0, 0.0))
    assert m.steps == 1


def test_ground_truth_mode_needs_the_true_pose():
    m = GridMapper(GridMapperParams(mode="ground_truth"))
    m.reset_episode(Pose2D())
    with pytest.raises(ValueError, match="true pose"):
        m.update(np.ones(16), Odometry())


def test_bad_walls_raise():
    m = GridMapper()
    with pytest.raises(ValueError, match=r"\(N, 4\)"):
        m.map_accuracy(np.zeros((3, 3)))


# ---- the map --------------------------------------------------------------------------------


def test_map_at_true_poses_lies_on_the_walls():
    m = GridMapper(GridMapperParams(mode="ground_truth"))
    drive(m, seed=3, steps=600)
    grid = m.map
    assert grid.dtype == np.float32
    assert grid.ndim == 2
    ox, oy = m.origin
    res = m.resolution
    rows, cols = np.nonzero(grid > 0.5)
    assert len(rows) > 300
    # Every occupied cell centre is within one cell of a wall.
    cx, cy = ox + (cols + 0.5) * res, oy + (rows + 0.5) * res
    p, e = CROSS_WALLS[:, :2], CROSS_WALLS[:, 2:] - CROSS_WALLS[:, :2]
    pts = np.stack([cx, cy], axis=1)[:, None, :]
    t = np.clip(((pts - p) * e).sum(-1) / (e * e).sum(-1), 0, 1)
    d = np.linalg.norm(pts - (p + t[..., None] * e), axis=-1).min(axis=1)
    assert (d <= res + 1e-9).all()
    acc = m.map_accuracy(CROSS_WALLS)
    assert acc.occupied_correct == acc.occupied_cells == len(rows)
    assert acc.accuracy >= 0.98


def test_map_is_a_copy_and_stays_valid():
    m = GridMapper(GridMapperParams(mode="ground_truth"))
    drive(m, seed=3, steps=20)
    a = m.map
    a[:] = 1.0
    assert not np.array_equal(m.map, a)
    g = m.occupancy_grid()
    del m
    assert g.probability.shape == (g.height, g.width)


def test_scan_to_map_beats_odometry_on_a_seeded_noisy_run():
    odo = GridMapper(GridMapperParams(mode="odometry"))
    s2m = GridMapper(GridMapperParams(mode="scan_to_map"))
    ate_odo = drive(odo, seed=5, steps=500)
    ate_s2m = drive(s2m, seed=5, steps=500)
    assert ate_s2m <= 0.10
    assert 3 * ate_s2m <= ate_odo
    assert s2m.map_accuracy(CROSS_WALLS).accuracy >= 0.95
    stats = s2m.episode_records
    assert len(stats) == 5
    assert all(s.steps == 100 for s in stats)


def test_two_seeded_runs_give_identical_maps():
    maps, poses = [], []
    for _ in range(2):
        m = GridMapper(GridMapperParams(), seed=4)
        drive(m, seed=9, steps=200)
        maps.append(m.map)
        poses.append(tuple(m.pose))
    np.testing.assert_array_equal(maps[0], maps[1])
    assert poses[0] == poses[1]


def test_reset_keeps_the_map_and_sets_the_pose():
    m = GridMapper()
    drive(m, seed=2, steps=120, episode_len=1000)
    before = m.map
    m.reset_episode(Pose2D(0.0, -3.5, math.pi / 2))
    assert tuple(m.pose) == (0.0, -3.5, math.pi / 2)
    np.testing.assert_array_equal(m.map, before)
    assert np.all(m.covariance == 0.0)
    assert math.isnan(m.ate)


# ---- ROS map round trip, and MCL on the saved map ----------------------------------------------


def test_ros_map_round_trip(tmp_path):
    m = GridMapper(GridMapperParams(mode="ground_truth"))
    drive(m, seed=3, steps=300)
    m.save_ros_map(tmp_path / "cross.yaml", starts=STARTS[:2], goal=(-3.5, 0.0))
    assert (tmp_path / "cross.pgm").is_file()
    meta = read_ros_map_yaml(tmp_path / "cross.yaml")
    np.testing.assert_allclose(meta["starts"], STARTS[:2], rtol=0, atol=1e-15)
    assert meta["goal"] == [-3.5, 0.0]
    assert meta["image"] == "cross.pgm"
    assert meta["mode"] == "trinary"
    back = gtsom_nav.read_ros_map(tmp_path / "cross.yaml")
    assert back.resolution == pytest.approx(m.resolution)
    assert back.origin == pytest.approx(m.origin)
    grid = m.map
    expected = np.where(grid > 0.5, 1.0, np.where(grid < 0.5, 0.0, 0.5))
    np.testing.assert_array_equal(back.probability, expected.astype(np.float32))


def test_mcl_localizes_on_a_saved_map(tmp_path):
    builder = GridMapper(GridMapperParams(mode="ground_truth"))
    drive(builder, seed=3, steps=500)
    builder.save_ros_map(str(tmp_path / "map.yaml"))
    prior = gtsom_nav.read_ros_map(tmp_path / "map.yaml")
    mcl = GridMapper(GridMapperParams(mode="mcl"), seed=1, prior_map=prior)
    odo = GridMapper(GridMapperParams(mode="odometry"))
    ate_mcl = drive(mcl, seed=8, steps=200)
    ate_odo = drive(odo, seed=8, steps=200)
    assert ate_mcl <= 0.10
    assert ate_mcl < ate_odo
    with pytest.raises(ValueError, match="prior_map"):
        GridMapper(GridMapperParams(mode="mcl"))


def test_occupancy_grid_validates():
    with pytest.raises(ValueError, match=r"outside \[0, 1\]"):
        gtsom_nav.OccupancyGrid(np.full((2, 2), 2.0), 0.05)
    with pytest.raises(ValueError, match="resolution"):
        gtsom_nav.OccupancyGrid(np.full((2, 2), 0.5), 0.0)
    g = gtsom_nav.OccupancyGrid(np.full((2, 3), 0.5), 0.1, (1.0, 2.0))
    assert (g.width, g.height, g.origin) == (3, 2, (1.0, 2.0))


# ---- with the Box2D World ---------------------------------------------------------------------


def drive_world(mapper: GridMapper, world, steps: int, seed: int) -> float:
    """A collision-avoiding random walk in the World; episodes end as the World ends them."""
    rng = np.random.default_rng(seed)
    sq, need_reset = 0.0, True
    for _ in range(steps):
        if need_reset:
            r = world.reset()
            mapper.reset_episode(r.true_pose, r.scan)
            last = r.scan
        room = np.asarray(last.ranges)[8] > 0.5 + 0.15 + 0.1  # ray 8 looks straight ahead
        action = 2 if room and rng.random() < 0.7 else int(rng.integers(0, 2))
        st = world.step(action)
        need_reset = world.episode_over
        last = st.scan
        sq += mapper.update(st.scan, st.odometry, st.true_pose).position_error ** 2
    return math.sqrt(sq / steps)


def test_world_round_trip_through_maze_from_ros_map(tmp_path):
    maze = gtsom_nav.Maze.builtin("cross")
    mapper = GridMapper(GridMapperParams(mode="ground_truth"))
    drive_world(mapper, gtsom_nav.World(maze, seed=3), 1500, seed=4)
    goal = maze.goal
    mapper.save_ros_map(tmp_path / "cross.yaml", starts=maze.starts, goal=(goal.x, goal.y))
    back = gtsom_nav.maze_from_ros_map(tmp_path / "cross.yaml")  # starts, goal from the YAML
    assert len(back.starts) == len(maze.starts)
    # Every wall read back lies within a cell and a half of a true wall ...
    truth = maze.walls_array()
    p, e = truth[:, :2], truth[:, 2:] - truth[:, :2]
    w = back.walls_array()
    t = np.linspace(0.0, 1.0, 11)[None, :, None]
    pts = (w[:, None, :2] + t * (w[:, None, 2:] - w[:, None, :2])).reshape(-1, 2)[:, None, :]
    u = np.clip(((pts - p) * e).sum(-1) / (e * e).sum(-1), 0, 1)
    d = np.linalg.norm(pts - (p + u[..., None] * e), axis=-1).min(axis=1)
    assert d.max() <= 1.5 * mapper.resolution + 1e-9
    # ... and the mapper's occupied cells lie on the walls read back.
    acc = mapper.map_accuracy(w)
    assert acc.occupied_correct == acc.occupied_cells > 300


def test_scan_to_map_beats_odometry_in_the_world():
    maze = gtsom_nav.Maze.builtin("cross")
    s2m = GridMapper(GridMapperParams(mode="scan_to_map"), seed=1)
    odo = GridMapper(GridMapperParams(mode="odometry"), seed=1)
    ate_s2m = drive_world(s2m, gtsom_nav.World(maze, seed=1002), 1000, seed=5)
    ate_odo = drive_world(odo, gtsom_nav.World(maze, seed=1002), 1000, seed=5)
    assert ate_s2m <= 0.10
    assert 3 * ate_s2m <= ate_odo
    assert s2m.map_accuracy(maze.walls_array()).accuracy >= 0.95


# ---- checkpoints: to_bytes / from_bytes / pickle ---------------------------------------------

MODES = ["scan_to_map", "icp_slam", "odometry", "ground_truth", "mcl"]


def record_world(steps: int, world_seed: int, action_seed: int, forced_resets=()):
    """Inputs of a mapper from a seeded, collision-avoiding random walk in the World:
    ("reset", step) at episode starts (as the World ends episodes, and at the steps in
    forced_resets, mid-episode) and ("update", step) after every step."""
    world = gtsom_nav.World(gtsom_nav.Maze.builtin("cross"), seed=world_seed)
    rng = np.random.default_rng(action_seed)
    events, need_reset, last = [], True, None
    for k in range(steps):
        if need_reset or k in forced_resets:
            last = world.reset()
            events.append(("reset", last))
        room = np.asarray(last.scan.ranges)[8] > 0.5 + 0.15 + 0.1  # ray 8 looks straight ahead
        action = 2 if room and rng.random() < 0.7 else int(rng.integers(0, 2))
        st = world.step(action)
        events.append(("update", st))
        need_reset, last = world.episode_over, st
    return events


def feed(mapper: GridMapper, events) -> list:
    """Feeds the events; returns every update's (pose, covariance, corrected, error) as bytes
    and arrays, for exact comparison."""
    out = []
    for kind, st in events:
        if kind == "reset":
            mapper.reset_episode(st.true_pose, st.scan)
        else:
            u = mapper.update(st.scan, st.odometry, st.true_pose)
            out.append((exact_pose(u.pose), np.asarray(u.covariance).tobytes(), u.corrected,
                        struct.pack("<d", u.position_error)))  # fmt: skip
    return out


def exact_pose(p) -> bytes:
    return struct.pack("<3d", p.x, p.y, p.theta)


def exact_state(mapper: GridMapper) -> tuple:
    """Everything the mapper shows, bit for bit (NaN == NaN): pose, covariance, steps,
    episode statistics, the whole grid."""
    stats = tuple(
        (e.steps, e.evaluated_steps, struct.pack("<2d", e.ate, e.final_position_error))
        for e in mapper.episode_records
    )
    grid = mapper.occupancy_grid()
    return (
        exact_pose(mapper.pose),
        np.asarray(mapper.covariance).tobytes(),
        mapper.steps,
        stats,
        (grid.width, grid.height, grid.resolution, grid.origin),
        grid.probability.tobytes(),
    )


@pytest.fixture(scope="module")
def prior_map():
    builder = GridMapper(GridMapperParams(mode="ground_truth"))
    feed(builder, record_world(800, 77, 78))
    return builder.occupancy_grid()


def new_mapper(mode: str, prior_map) -> GridMapper:
    return GridMapper(
        GridMapperParams(mode=mode), seed=11, prior_map=prior_map if mode == "mcl" else None
    )


@pytest.mark.parametrize("mode", MODES)
def test_resumed_mapper_continues_bit_for_bit(mode, prior_map):
    steps = 300 if mode == "mcl" else 600
    events = record_world(steps, 31, 32, forced_resets=(steps // 4, 3 * steps // 4))
    updates = [i for i, (kind, _) in enumerate(events) if kind == "update"]
    cut = updates[steps // 2 + 7]  # mid-episode, after a forced reset, before another
    assert any(kind == "reset" for kind, _ in events[:cut])
    assert any(kind == "reset" for kind, _ in events[cut:])

    ref = new_mapper(mode, prior_map)
    ref_updates = feed(ref, events)

    after_reset = updates[steps // 4]  # the forced reset's first step
    assert events[after_reset - 1][0] == "reset"

    orig = new_mapper(mode, prior_map)
    at_start = orig.to_bytes()
    early = feed(orig, events[:after_reset])
    at_reset = orig.to_bytes()
    first = early + feed(orig, events[after_reset:cut])
    at_cut = orig.to_bytes()
    pickled = pickle.dumps(orig)
    assert feed(orig, events[cut:]) == ref_updates[len(first) :]  # saving changed nothing

    from_start = GridMapper.from_bytes(at_start)
    from_cut = GridMapper.from_bytes(at_cut)
    unpickled = pickle.loads(pickled)
    assert from_cut.to_bytes() == at_cut and unpickled.to_bytes() == at_cut
    assert from_cut.steps == len(first)
    assert from_cut.params.mode == GridMapperParams(mode=mode).mode
    assert feed(from_start, events) == ref_updates
    from_reset = GridMapper.from_bytes(at_reset)
    assert from_reset.to_bytes() == at_reset
    assert feed(from_reset, events[after_reset:]) == ref_updates[len(early) :]
    assert feed(from_cut, events[cut:]) == ref_updates[len(first) :]
    assert feed(unpickled, events[cut:]) == ref_updates[len(first) :]
    for m in (orig, from_start, from_reset, from_cut, unpickled):
        assert exact_state(m) == exact_state(ref)
        assert m.to_bytes() == ref.to_bytes()  # the whole internal state
    assert ref.to_bytes() != at_cut


def test_equal_mappers_write_equal_bytes():
    events = record_world(60, 5, 6)
    a, b = GridMapper(seed=3), GridMapper(seed=3)
    assert a.to_bytes() == b.to_bytes()
    feed(a, events)
    assert a.to_bytes() != b.to_bytes()
    feed(b, events)
    assert a.to_bytes() == b.to_bytes()
    assert GridMapper(seed=4).to_bytes() != GridMapper(seed=3).to_bytes()
    assert pickle.loads(pickle.dumps(a)).to_bytes() == a.to_bytes()
    assert repr(GridMapper.from_bytes(a.to_bytes())) == repr(a)


def small_checkpoint() -> bytes:
    m = GridMapper(seed=3)
    feed(m, record_world(60, 5, 6))
    return m.to_bytes()


VERSION_AT = 4 + len("GRID_MAPPER")  # u32 tag length, tag, u32 version, u64 size, payload, u64 sum
PAYLOAD_AT = VERSION_AT + 4 + 8


@pytest.mark.parametrize("length_from_end", [None, 1, 8, 100])
def test_truncated_checkpoints_raise(length_from_end):
    data = small_checkpoint()
    cut = data[:3] if length_from_end is None else data[:-length_from_end]
    with pytest.raises(RuntimeError, match=r"GridMapper\.load: checkpoint truncated"):
        GridMapper.from_bytes(cut)


def test_foreign_checkpoints_raise():
    with pytest.raises(RuntimeError, match="not a GRID_MAPPER checkpoint"):
        GridMapper.from_bytes(gtsom_nav.Gtsom(3).to_bytes())
    with pytest.raises(RuntimeError, match="not a GRID_MAPPER checkpoint"):
        GridMapper.from_bytes(b"\x00" * 64)


def test_future_version_raises():
    data = bytearray(small_checkpoint())
    data[VERSION_AT : VERSION_AT + 4] = struct.pack("<I", 5)
    with pytest.raises(RuntimeError, match=r"format version 5; this build reads version 4 only"):
        GridMapper.from_bytes(bytes(data))


@pytest.mark.parametrize("where", [PAYLOAD_AT, PAYLOAD_AT + 300, -9, -1])
def test_corrupt_checkpoints_raise(where):
    data = bytearray(small_checkpoint())
    data[where] ^= 0x04
    with pytest.raises(RuntimeError, match="checkpoint corrupt: checksum mismatch"):
        GridMapper.from_bytes(bytes(data))
