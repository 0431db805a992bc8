"""The GTSOM's test streams (gtsom_nav.analysis.streams), the measures and the recorder of
gtsom_nav.analysis.gtsom, and ``gtsom-nav demo`` on them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtsom_nav import Gtsom, GtsomParams
from gtsom_nav.analysis import streams
from gtsom_nav.analysis.gtsom import (
    Recording,
    input_weights,
    quantization_error,
    record,
    units_near,
    units_per_cluster,
)
from gtsom_nav.cli import main
from gtsom_nav.experiments.demo import run_scenario


def arrays_of(s: streams.Scenario) -> list[np.ndarray]:
    out = [s.points, s.point_labels]
    for p in s.phases:
        out += [p.X, p.labels, p.fresh]
    return out


# --- the streams ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    "make",
    [
        lambda seed: streams.prototypes(5, seed=seed),
        lambda seed: streams.dwell(streams.prototypes(5, seed=1), 500, seed=seed),
        lambda seed: streams.dwell(streams.prototypes(5, seed=1), 500, dwell_steps=1, seed=seed),
        lambda seed: streams.fresh_samples(streams.prototypes(5, seed=1), seed=seed),
        lambda seed: streams.blobs(5, 500, seed=seed),
        lambda seed: streams.half_moons(500, seed=seed),
    ],
    ids=["prototypes", "dwell", "switch", "fresh", "blobs", "moons"],
)
def test_a_stream_is_the_same_bit_for_bit_for_a_seed_and_differs_for_another(make):
    def flat(value):
        return [np.asarray(v) for v in (value if isinstance(value, tuple) else (value,))]

    a, b, c = flat(make(3)), flat(make(3)), flat(make(4))
    for x, y in zip(a, b):
        assert x.dtype == y.dtype and x.tobytes() == y.tobytes()
    assert a[0].tobytes() != c[0].tobytes()


@pytest.mark.parametrize("name", streams.SCENARIOS)
def test_every_scenario_is_deterministic_and_has_the_documented_shape(name):
    one = streams.scenario(name, seed=5, scale=0.01)
    two = streams.scenario(name, seed=5, scale=0.01)
    for x, y in zip(arrays_of(one), arrays_of(two)):
        assert x.tobytes() == y.tobytes()
    assert [len(p.X) for p in one.phases] == streams.phase_lengths(name, scale=0.01)
    assert len(one.clusters) == int(one.point_labels.max()) + 1
    for p in one.phases:
        assert p.X.shape == (len(p.X), streams.DIM) and p.X.dtype == np.float64
        assert p.labels.shape == (len(p.X),)
        assert 0.0 <= p.X.min() and p.X.max() <= 1.0
        assert 0.0 <= p.fresh.min() and p.fresh.max() <= 1.0
        assert set(p.labels.tolist()) <= set(range(len(one.clusters)))


def test_dwell_stays_on_one_prototype_for_dwell_steps_with_small_noise():
    protos = streams.prototypes(5, seed=0)
    x, k = streams.dwell(protos, 1000, dwell_steps=50, sigma=0.01, seed=1)
    assert x.shape == (1000, 16) and k.shape == (1000,)
    runs = k.reshape(20, 50)
    assert (runs == runs[:, :1]).all()  # constant within each dwell
    assert np.abs(x - protos[k]).max() < 0.06  # 6 sigma, and clipping only shrinks it
    _, k1 = streams.dwell(protos, 1000, dwell_steps=1, seed=1)
    assert (np.diff(k1) != 0).mean() > 0.7  # a new draw every step (1 in 5 repeats)


def test_scenarios_compose_the_judged_streams():
    assert streams.phase_lengths("settle") == [30_000, 200_000]
    assert streams.phase_lengths("forget_swap", steps=1500) == [500, 1000]
    assert sum(streams.phase_lengths("forget_drop", steps=1000)) == 1000
    dwell_ = streams.scenario("dwell", seed=2, steps=600)
    settle = streams.scenario("settle", seed=2, steps=600 * 230 // 30)
    # settle is the dwell stream, continued
    assert settle.phases[0].X.tobytes() == dwell_.phases[0].X.tobytes()
    drop = streams.scenario("forget_drop", seed=2, steps=2300)
    assert set(drop.phases[1].labels.tolist()) == {0, 1, 2, 3}
    swap = streams.scenario("forget_swap", seed=2, steps=1500)
    assert set(swap.phases[0].labels.tolist()) == {0, 1, 2, 3}
    assert set(swap.phases[1].labels.tolist()) == {4, 5, 6, 7}
    blobs = streams.scenario("blobs", seed=2, steps=2000)
    # the reference points are the centres the blobs were drawn around
    x, k = blobs.phases[0].X, blobs.phases[0].labels
    for b in range(5):
        assert np.linalg.norm(x[k == b].mean(axis=0) - blobs.points[b]) < 0.01
    assert streams.scenarios_of("all") == streams.SCENARIOS
    assert streams.scenarios_of("forget") == ("forget_drop", "forget_swap")
    with pytest.raises(ValueError, match="unknown stream"):
        streams.scenarios_of("nope")


# --- the measures, by hand -----------------------------------------------------------------


class Net:
    """A stand-in for a Gtsom: units at given input-space weights (z = [x, y], y zeros)."""

    def __init__(self, units: list[list[float]], dim: int = 1):
        w = np.asarray(units, dtype=float).reshape(len(units), dim)
        self.input_dim = dim
        self.weights = np.hstack([w, np.full_like(w, 9.0)])  # y far away: must be ignored
        self.n_units = len(w)


def test_quantization_error_by_hand():
    net = Net([[0.0, 0.0], [1.0, 0.0]], dim=2)
    samples = np.array([[0.0, 0.5], [1.0, 0.2], [0.6, 0.0]])  # 0.5 to u0, 0.2 to u1, 0.4 to u1
    assert input_weights(net).tolist() == [[0.0, 0.0], [1.0, 0.0]]
    assert quantization_error(net, samples) == pytest.approx((0.5 + 0.2 + 0.4) / 3, abs=1e-15)
    assert math.isnan(quantization_error(net, samples[:0]))
    assert math.isnan(quantization_error(Net([], dim=2), samples))


def test_quantization_error_of_an_empty_network_is_nan():
    net = Gtsom(2)
    assert net.n_units == 0
    assert math.isnan(quantization_error(net, np.zeros((3, 2))))


def test_units_per_cluster_and_units_near_by_hand():
    # points 0 and 1 (clusters a, b) at x = 0 and x = 1; units at 0.05, 0.1 (a), 0.95 (b),
    # 0.5 (none: 0.5 from both), 1.3 (none: 0.3 from b).
    net = Net([[0.05], [0.1], [0.95], [0.5], [1.3]])
    points = np.array([[0.0], [1.0]])
    assert units_per_cluster(net, points, radius=0.15) == ([2, 1], 2)
    assert units_per_cluster(net, points, radius=0.35) == ([2, 2], 1)
    # several reference points per cluster, and a cluster with no unit
    points3 = np.array([[0.0], [0.5], [1.0], [3.0]])
    assert units_per_cluster(net, points3, [0, 0, 1, 2], radius=0.15) == ([3, 1, 0], 1)
    assert units_near(net, points, radius=0.15) == 3
    assert units_near(net, points[1:], radius=0.15) == 1
    assert units_near(net, points[:1], radius=0.5) == 2  # strictly inside: 0.5 away is not
    assert units_per_cluster(Net([]), points) == ([0, 0], 0)


def test_record_runs_in_chunks_and_records_every_chunk():
    s = streams.scenario("dwell", seed=0, steps=2500)
    phase = s.phases[0]
    net = Gtsom(16, GtsomParams())
    rec = record(net, phase.X, fresh=phase.fresh, points=s.points, clusters=s.clusters, chunk=1000)
    assert rec.step == [1000, 2000, 2500] and net.steps == 2500
    assert rec.n_units[-1] == net.n_units
    assert rec.qe[-1] == quantization_error(net, phase.fresh)
    assert rec.n_groups[-1] == len(net.groups())
    counts, none = units_per_cluster(net, s.points)
    assert rec.per_cluster[-1] == [*counts, none]
    assert rec.columns()[:4] == ["step", "n_units", "qe", "n_groups"]
    assert rec.columns()[4:] == [f"units_{c}" for c in [*s.clusters, "none"]]
    assert rec.rows()[-1]["qe"] == repr(rec.qe[-1])
    # the next phase on the same network continues the count
    more = record(net, phase.X[:300], fresh=phase.fresh, points=s.points, clusters=s.clusters)
    assert more.step == [2800]
    assert len(rec.extend(more)) == 4
    with pytest.raises(ValueError, match="clusters differ"):
        rec.extend(Recording(["x"]))


def test_the_default_network_learns_the_dwell_stream():
    # GtsomParams() (winner-only stimulus, kappa 0.1, min_age guard, removal at 0.999)
    rec = run_scenario(streams.scenario("dwell", seed=0), GtsomParams())
    assert rec.step[-1] == 30_000
    assert rec.n_units[-1] >= 5 and rec.qe[-1] <= 0.05
    assert all(n >= 1 for n in rec.per_cluster[-1][:5])  # a unit on every prototype


def test_the_paper_reading_stalls_where_the_default_grows():
    # The literal reading (all units stimulated) with the winner's rate capped: far inputs
    # cannot habituate the winner below h_T, so it does not grow. Measured on this build: on
    # the switching stream it stays at 2 units (seeds 0-7) where GtsomParams() grows to
    # 30-35; on the 50-step dwell stream both grow (the winner has time to come close).
    paper = GtsomParams.paper()
    paper.max_winner_rate = 0.1
    s = streams.scenario("switch", seed=0, steps=30_000)
    stalled = run_scenario(s, paper)
    assert max(stalled.n_units) <= 3
    assert stalled.qe[-1] > 0.3
    grown = run_scenario(s, GtsomParams())
    assert grown.n_units[-1] >= 5 and grown.qe[-1] <= 0.05


# --- gtsom-nav demo ------------------------------------------------------------------------


def test_demo_writes_the_figures_and_csv_files_and_repeats_them(tmp_path, capsys):
    out1, out2 = tmp_path / "one", tmp_path / "two"
    args = ["demo", "--stream", "dwell", "--steps", "3000", "--seed", "4"]
    assert main([*args, "--out", str(out1)]) == 0
    printed = capsys.readouterr().out
    names = sorted(p.name for p in out1.iterdir())
    assert names == ["dwell.csv", "dwell.png", "gtsom-nav.json", "overview.png"]  # + the marker
    for png in ("dwell.png", "overview.png"):
        assert (out1 / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    lines = (out1 / "dwell.csv").read_text().splitlines()
    units = ",".join(f"units_{c}" for c in ("p0", "p1", "p2", "p3", "p4", "none"))
    assert lines[0] == f"step,n_units,qe,n_groups,{units}"
    assert lines[-1].startswith("3000,")
    assert "dwell" in printed and "units per cluster" in printed and str(out1) in printed
    assert main([*args, "--out", str(out2)]) == 0
    assert (out2 / "dwell.csv").read_bytes() == (out1 / "dwell.csv").read_bytes()


def test_demo_forget_writes_both_parts(tmp_path, capsys):
    assert main(["demo", "--stream", "forget", "--steps", "1000", "--out", str(tmp_path)]) == 0
    names = {p.name for p in tmp_path.iterdir()}
    assert {"forget_drop.csv", "forget_swap.csv", "forget_drop.png", "forget_swap.png"} <= names
    printed = capsys.readouterr().out
    assert "p4 dropped" in printed and "set B" in printed


@pytest.mark.parametrize(
    ("argv", "named"),
    [
        (["--stream", "nope"], "--stream"),
        (["--seed", "-1"], "--seed"),
        (["--network", "gwr"], "--network"),
        (["--scale", "0"], "--scale"),
        (["--steps", "0"], "--steps"),
        (["--scale", "2", "--steps", "10"], "--steps"),
    ],
)
def test_demo_refuses_bad_arguments_naming_them(argv, named, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["demo", *argv])
    assert exc.value.code == 2
    assert named in capsys.readouterr().err


def test_demo_refuses_an_out_path_that_is_a_file(tmp_path, capsys):
    file = tmp_path / "a_file"
    file.write_text("x")
    for out in (file, file / "below"):
        with pytest.raises(SystemExit) as exc:
            main(["demo", "--stream", "dwell", "--out", str(out)])
        assert exc.value.code == 2
        err = capsys.readouterr().err
        assert "--out" in err and "is a file" in err
    assert file.read_text() == "x"


def test_demo_corridor_writes_nothing_and_refuses_out(tmp_path, capsys):
    assert main(["demo", "--stream", "corridor", "--steps", "2000", "--network", "paper"]) == 0
    assert "GTSOM demo: 2000 steps" in capsys.readouterr().out
    assert main(["demo", "--stream", "corridor", "--out", str(tmp_path / "x")]) == 2
    assert "--out" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()
