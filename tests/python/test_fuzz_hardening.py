"""Property-based tests (hypothesis, the profiles of conftest.py) of the readers and writers the
second hardening round bounded: scans into the mapper, simplemaps, bags, the recorder's
episode lists and the flags of ``run --resume``. Every input is either read right or refused
with a ValueError (or a one-line CLI error): none crashes, hangs or changes a file."""

from __future__ import annotations

import math
import os
import shutil
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gtsom_nav as gn
from conftest import GROUND_TRUTH, small_config
from gtsom_nav import _core
from gtsom_nav.experiments.record import parse_episodes, recorded

FUNCTION_FIXTURES = [HealthCheck.function_scoped_fixture]

# ---- scans into the mapper --------------------------------------------------------------------

ranges_values = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, width=64),
    st.floats(0.0, 5000.0),
)


@given(
    rays=st.integers(2, 48),
    data=st.data(),
    range_max=st.one_of(st.floats(0.01, 1e6), st.sampled_from([4.0, 199.0, 200.0, 1e4])),
    angle_min=st.floats(-4.0, 4.0),
    span=st.floats(0.01, 2 * math.pi),
    at=st.tuples(st.floats(-1e3, 1e3), st.floats(-1e3, 1e3)),
)
def test_any_first_scan_is_mapped_within_max_map_size_or_refused(
    rays, data, range_max, angle_min, span, at
):
    ranges = np.array(data.draw(st.lists(ranges_values, min_size=rays, max_size=rays)))
    params = gn.GridMapperParams()
    mapper = gn.GridMapper(params, seed=0)
    try:
        scan = gn.RangeScan(ranges, angle_min, span / (rays - 1), range_max)
        mapper.reset_episode(gn.Pose2D(at[0], at[1], 0.3), scan)
        mapper.update(scan, gn.Odometry(0.1, 0.0, 0.05))
    except ValueError as e:
        assert str(e)
        return
    grid = mapper.occupancy_grid()
    assert max(grid.width, grid.height) * grid.resolution <= params.max_map_size


# ---- simplemaps -------------------------------------------------------------------------------

coordinate = st.one_of(st.floats(-50.0, 50.0), st.floats(-2e5, 2e5), st.sampled_from([1e4, 1e7]))


@settings(suppress_health_check=FUNCTION_FIXTURES)
@given(
    poses=st.lists(st.tuples(coordinate, coordinate, st.floats(-4.0, 4.0)), min_size=1, max_size=5),
    range_max=st.floats(0.5, 80.0),
    resolution=st.sampled_from([0.05, 0.1, 0.5]),
)
def test_any_simplemap_converts_within_the_map_bounds_or_is_refused(
    tmp_path, poses, range_max, resolution
):
    path = tmp_path / "fuzz.simplemap"
    scans = [gn.RangeScan(np.full(8, range_max * 0.5), -1.0, 2.0 / 7, range_max) for _ in poses]
    _core.write_simplemap(str(path), scans, np.asarray(poses, dtype=float))
    try:
        grid = _core.simplemap_to_occupancy_grid(str(path), resolution)
    except ValueError as e:
        assert str(path) in str(e) and "pose " in str(e)
        return
    assert grid.width * grid.height <= _core.MAX_GRID_CELLS
    assert abs(grid.origin_x) <= 1e5 and abs(grid.origin_x + grid.width * grid.resolution) <= 1e5


# ---- bags -------------------------------------------------------------------------------------


@settings(suppress_health_check=FUNCTION_FIXTURES, max_examples=25)
@given(
    n=st.integers(1, 30),
    rays=st.integers(2, 40),
    seed=st.integers(0, 2**32 - 1),
    nan_share=st.floats(0.0, 1.0),
    storage=st.sampled_from(["mcap", "sqlite3"]),
    start_ns=st.integers(-(2**62), 2**62),
)
def test_any_log_written_as_a_bag_reads_back_whole_and_streamed_alike(
    tmp_path_factory, n, rays, seed, nan_share, storage, start_ns
):
    pytest.importorskip("rosbags")
    from gtsom_nav.io.ros_bag import read_bag, stream_bag, write_ros2_bag
    from gtsom_nav.io.ros_msgs import MAX_STAMP_NS
    from gtsom_nav.io.scan_log import ScanLog

    rng = np.random.default_rng(seed)
    ranges = rng.uniform(0.1, 9.0, size=(n, rays))
    ranges[rng.random((n, rays)) < nan_share] = np.nan
    odometry = np.cumsum(rng.normal(0, 0.1, size=(n, 3)), axis=0)
    start = max(start_ns, 1)  # ROS time is unsigned
    log = ScanLog.from_arrays(
        "fuzz",
        start + np.arange(n, dtype=np.int64) * 50_000_000,
        ranges,
        angle_min=-1.5,
        angle_increment=3.0 / max(rays - 1, 1),
        range_min=0.05,
        range_max=10.0,
        odometry=odometry,
    )
    folder = tmp_path_factory.mktemp("bag") / "bag"
    if int(log.stamps_ns[-1]) > MAX_STAMP_NS:  # past 2038: a ROS 2 stamp's int32 seconds
        with pytest.raises(ValueError, match=r"scan \d+ .*stamp \d+ ns .*2038"):
            write_ros2_bag(log, folder, storage=storage)
        assert not os.path.lexists(folder)  # refused before anything was written
        return
    write_ros2_bag(log, folder, storage=storage)
    back = read_bag(folder)
    assert np.array_equal(back.ranges, log.ranges, equal_nan=True)
    assert np.array_equal(back.odometry, log.odometry)
    assert np.array_equal(back.stamps_ns, log.stamps_ns)
    streamed = stream_bag(folder)
    blocks = list(streamed.ranges_blocks(7))
    assert np.array_equal(np.vstack(blocks), log.ranges, equal_nan=True)
    assert np.array_equal(streamed.odometry, log.odometry)


# ---- the recorder's episode lists -------------------------------------------------------------


@given(st.lists(st.integers(1, 300), min_size=1, max_size=40).map(sorted))
def test_episode_lists_read_back_from_their_description(episodes):
    unique = sorted(set(episodes))
    assert parse_episodes(recorded(unique).replace(" ", ""), 300) == unique


@given(
    st.text(
        alphabet=st.sampled_from(list("0123456789-, \u0663\u0969\uff13")),
        min_size=0,
        max_size=12,
    ),
    st.integers(1, 50),
)
def test_any_episode_spec_reads_as_its_ascii_parts_or_is_refused(spec, total):
    expected: set[int] | None = set()
    for part in spec.split(","):
        text = part.strip()
        lo, dash, hi = text.partition("-")
        lo, hi = lo.strip(), hi.strip() if dash else lo.strip()
        if not (lo.isascii() and lo.isdigit() and hi.isascii() and hi.isdigit()):
            expected = None
            break
        a, b = int(lo), int(hi)
        if a < 1 or b < a or b > total:
            expected = None
            break
        expected.update(range(a, b + 1))
    if expected is None:
        with pytest.raises(ValueError, match="--record"):
            parse_episodes(spec, total)
    else:
        assert parse_episodes(spec, total) == sorted(expected)


# ---- the flags of run --resume ----------------------------------------------------------------


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    from gtsom_nav.experiments.run import run_experiment

    out = tmp_path_factory.mktemp("resume") / "run"
    run_experiment(small_config(3, GROUND_TRUTH), out, figures=False)
    return out


REFUSED = {
    "--config": ["--config", "c.toml"],
    "--preset": ["--preset", "default"],
    "--maze": ["--maze", "cross"],
    "--seed": ["--seed", "0"],
    "--set": ["--set", "gtsom.a_T=0.8"],
    "--out": ["--out", "x"],
    "--record": ["--record", "1"],
}


@settings(suppress_health_check=FUNCTION_FIXTURES, max_examples=20)
@given(
    refused=st.lists(st.sampled_from(sorted(REFUSED)), unique=True, max_size=3),
    episodes=st.one_of(st.none(), st.integers(1, 5)),
)
def test_resume_runs_with_episodes_alone_and_refuses_every_other_flag(
    finished_run, tmp_path_factory, capsys, refused, episodes
):
    from gtsom_nav.cli import main

    run = tmp_path_factory.mktemp("copy") / "run"
    shutil.copytree(finished_run, run)
    before = {p.name: p.read_bytes() for p in run.iterdir() if p.is_file()}
    flags = [f for name in refused for f in REFUSED[name]]
    if episodes is not None:
        flags += ["--episodes", str(episodes)]
    status = main(["run", "--resume", str(run), "--quiet", *flags])
    err = capsys.readouterr().err
    after = {p.name: p.read_bytes() for p in run.iterdir() if p.is_file()}
    if refused or (episodes is not None and episodes < 3):
        assert status == 2 and err.startswith("gtsom-nav run: error:")
        assert after == before
    else:
        assert status == 0
        rows = (run / "episodes.csv").read_text().splitlines()
        assert len(rows) - 1 == (episodes or 3)
        if episodes in (None, 3):
            assert after["checkpoint.bin"] == before["checkpoint.bin"]


def test_the_resume_flag_table_names_each_refused_option(finished_run, capsys):
    from gtsom_nav.cli import main

    for name, flags in REFUSED.items():
        assert main(["run", "--resume", str(finished_run), "--quiet", *flags]) == 2
        assert name in capsys.readouterr().err
    assert Path(finished_run, "episodes.csv").read_text().count("\n") == 4
