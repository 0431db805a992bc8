"""The GTSOM network through Python: input handling, copies, determinism, pickling, params."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import gtsom_nav
from gtsom_nav import EdgeAging, Gtsom, GtsomParams, RemovalGuard, StimulusMode


def random_walk(steps: int, dim: int = 16, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.clip(0.5 + np.cumsum(rng.normal(0.0, 0.05, (steps, dim)), axis=0), 0.0, 1.0)


def trained(steps: int = 3000, seed: int = 0) -> tuple[Gtsom, np.ndarray]:
    xs = random_walk(steps, seed=seed)
    net = Gtsom(16)
    net.step_many(xs)
    return net, xs


def snapshot(net: Gtsom) -> tuple:
    return (
        net.steps,
        net.ids.tobytes(),
        net.weights.tobytes(),
        net.habituation.tobytes(),
        net.edges.tobytes(),
        net.edge_ages.tobytes(),
        net.memory[0].tobytes(),
        net.memory[1].tobytes(),
    )


@pytest.mark.parametrize("reading", ["paper", "default"])
def test_step_matches_hand_values(reading):
    # z = x without memory; seeds u0 = 0 and u1 = 1, then x = 0.2: e_v = 1, e_n = 0.1.
    params = GtsomParams.paper() if reading == "paper" else GtsomParams()
    params.temporal_memory = False
    net = Gtsom(1, params)
    assert net.step([0.0]).inserted == 0
    assert net.step([1.0]).inserted == 1
    s = net.step([0.2])
    assert (s.winner, s.second, s.inserted, s.removed) == (0, 1, -1, [])
    assert s.distance == pytest.approx(0.2, abs=1e-15)
    np.testing.assert_allclose(net.weights[:, 0], [0.2, 0.92], atol=1e-15)
    if reading == "paper":  # every unit stimulated with S = exp(-d) (eq. 3)
        expected = [1 - 0.002 * math.exp(-0.2), 1 - 0.002 * math.exp(-0.8)]
    else:  # the winner alone, with S = 1: h = 1 + tau (kappa (1 - 1) - gamma 1 1)
        expected = [1 - 0.002, 1.0]
    np.testing.assert_allclose(net.habituation, expected, atol=1e-15)


def test_memory_step_response():
    net = Gtsom(2)
    net.step(np.ones(2))
    xbar, y = net.memory
    np.testing.assert_allclose(xbar, [0.3, 0.3])
    np.testing.assert_allclose(y, [0.21, 0.21])
    np.testing.assert_allclose(net.last_input, [1.0, 1.0, 0.21, 0.21])
    net.reset_memory()
    assert not net.memory[0].any() and not net.memory[1].any()


@pytest.mark.parametrize(
    "convert",
    [
        lambda x: x.astype(np.float32),
        lambda x: x.astype(np.float16),
        lambda x: np.repeat(x, 2)[::2],  # non-contiguous view
        lambda x: x.tolist(),
        lambda x: x[::-1][::-1],
    ],
    ids=["float32", "float16", "strided", "list", "reversed-view"],
)
def test_step_accepts_any_real_1d_input(convert):
    xs = random_walk(300, seed=1).astype(np.float16).astype(np.float64)  # exact in float16
    reference, other = Gtsom(16), Gtsom(16)
    for x in xs:
        assert reference.step(x).winner == other.step(convert(x)).winner
    assert snapshot(reference) == snapshot(other)


def test_integer_input_is_accepted():
    net = Gtsom(3)
    assert net.step(np.array([1, 0, 2], dtype=np.int32)).winner == 0
    np.testing.assert_array_equal(net.last_input[:3], [1.0, 0.0, 2.0])


@pytest.mark.parametrize(
    ("bad", "error", "message"),
    [
        (np.zeros(15), ValueError, "expected 16 components"),
        (np.zeros(17), ValueError, "expected 16 components"),
        (np.zeros((1, 16)), ValueError, "1-D"),
        (np.full(16, np.nan), ValueError, "NaN"),
        (np.r_[np.zeros(15), np.inf], ValueError, r"x\[15\] is infinite"),
        # finite, but its squared distances would overflow (it once left NaN weights)
        (np.full(16, 1e155), ValueError, r"x\[0\] is 1e\+155, beyond the \+-1e\+100"),
        (np.array(["0.5"] * 16), TypeError, "real numeric dtype"),
        (np.zeros(16, dtype=bool), TypeError, "real numeric dtype"),
        (np.zeros(16, dtype=complex), TypeError, "real numeric dtype"),
        (np.array([object()] * 16), TypeError, "real numeric dtype"),
        ("not an array", TypeError, "real numeric dtype"),
    ],
    ids=["short", "long", "2d", "nan", "inf", "huge", "str", "bool", "complex", "object", "string"],
)
def test_bad_input_raises_and_changes_nothing(bad, error, message):
    net, _ = trained(500)
    before = snapshot(net)
    with pytest.raises(error, match=message):
        net.step(bad)
    assert snapshot(net) == before


def test_step_many_equals_stepping_one_by_one():
    xs = random_walk(4000, seed=2)
    a, b = Gtsom(16), Gtsom(16)
    winners = a.step_many(xs)
    assert winners.dtype == np.int64 and winners.shape == (4000,)
    assert winners.tolist() == [b.step(x).winner for x in xs]
    assert snapshot(a) == snapshot(b)
    # non-contiguous and float32 batches too
    c = Gtsom(16)
    np.testing.assert_array_equal(c.step_many(np.asfortranarray(xs)), winners)


def test_step_many_checks_everything_before_the_first_step():
    net, xs = trained(500)
    before = snapshot(net)
    bad = xs[:10].copy()
    bad[7, 3] = np.nan
    with pytest.raises(ValueError, match=r"X\[7, 3\] is NaN"):
        net.step_many(bad)
    bad[7, 3] = -1e120
    with pytest.raises(ValueError, match=r"X\[7, 3\] is -1e\+120, beyond the \+-1e\+100"):
        net.step_many(bad)
    with pytest.raises(ValueError, match=r"shape \(T, 16\)"):
        net.step_many(xs[:, :8])
    with pytest.raises(ValueError, match="2-D"):
        net.step_many(xs[0])
    assert snapshot(net) == before


def test_same_stream_twice_gives_identical_networks():
    a, _ = trained(5000, seed=4)
    b, _ = trained(5000, seed=4)
    assert snapshot(a) == snapshot(b)
    assert a.n_units > 2


def test_arrays_are_copies():
    net, _ = trained(1000)
    w = net.weights
    w[:] = 123.0
    assert not np.any(net.weights == 123.0)
    ids = net.ids
    ids[:] = -5
    assert (net.ids >= 0).all()
    assert net.weights.shape == (net.n_units, 32)
    assert net.habituation.shape == (net.n_units,)
    assert net.edges.shape == (net.n_edges, 2)
    assert net.edge_ages.shape == (net.n_edges,)


def test_edges_and_groups_are_consistent():
    net, _ = trained(3000)
    ids = set(net.ids.tolist())
    edges = net.edges
    assert (edges[:, 0] < edges[:, 1]).all()
    assert set(edges.ravel().tolist()) <= ids
    groups = net.groups()
    assert sorted(i for g in groups for i in g.tolist()) == sorted(ids)
    labels = net.group_labels()
    label_of = dict(zip(net.ids.tolist(), labels.tolist()))
    for a, b in edges.tolist():  # an edge never joins two groups
        assert label_of[a] == label_of[b]
    for uid in net.ids.tolist():
        assert uid in net
        np.testing.assert_array_equal(net.weight(uid), net.weights[net.ids.tolist().index(uid)])
        assert set(net.neighbours(uid).tolist()) <= ids
        np.testing.assert_array_equal(net.group_of(uid), groups[label_of[uid]])
    with pytest.raises(IndexError, match="no unit with id"):
        net.weight(10**9)
    with pytest.raises(IndexError, match="no unit with id"):
        net.group_of(10**9)


def test_pickle_and_bytes_round_trip_continue_identically():
    net, _ = trained(2000)
    copy = pickle.loads(pickle.dumps(net))
    clone = Gtsom.from_bytes(net.to_bytes())
    assert snapshot(copy) == snapshot(net) == snapshot(clone)
    more = random_walk(2000, seed=9)
    assert net.step_many(more).tolist() == copy.step_many(more).tolist()
    assert snapshot(copy) == snapshot(net)


def test_corrupt_bytes_are_refused():
    data = Gtsom(4).to_bytes()
    with pytest.raises(RuntimeError, match=r"truncated|not a GTSOM"):
        Gtsom.from_bytes(data[: len(data) // 2])
    with pytest.raises(RuntimeError, match="not a GTSOM"):
        Gtsom.from_bytes(b"garbage" * 10)


def test_params_keyword_construction_repr_and_equality():
    p = GtsomParams(activity_threshold=0.85, stimulus=StimulusMode.winner_and_neighbours)
    assert p.activity_threshold == 0.85
    assert p.alpha == 0.70 and p.beta == 0.30 and p.tau == 0.002  # the paper's values
    assert p.habituation_threshold == 0.7 and p.kappa == 0.1 and p.max_edge_age == 50
    assert p.removal_guard == RemovalGuard.min_age
    assert GtsomParams().stimulus == StimulusMode.winner_only
    paper = GtsomParams.paper()
    assert (paper.stimulus, paper.kappa, paper.max_edge_age) == (StimulusMode.all_units, 1.0, 100)
    assert "activity_threshold=0.85" in repr(p)
    assert p == GtsomParams(activity_threshold=0.85, stimulus=StimulusMode.winner_and_neighbours)
    assert p != GtsomParams()
    assert pickle.loads(pickle.dumps(p)) == p
    assert p.to_dict()["stimulus"] == StimulusMode.winner_and_neighbours
    net = Gtsom(3, p)
    assert net.params == p


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"activity_threshold": 0.0}, "activity_threshold"),
        ({"activity_threshold": 1.01}, "activity_threshold"),
        ({"habituation_threshold": 0.0}, "habituation_threshold"),
        ({"tau": -0.1}, "tau"),
        ({"kappa": -1.0}, "kappa"),
        ({"gamma": -1.0}, "gamma"),
        ({"alpha": 1.0}, "alpha"),
        ({"max_edge_age": 0}, "max_edge_age"),
        ({"max_winner_rate": 0.0}, "max_winner_rate"),
        ({"removal_min_age": 0}, "removal_min_age"),
        ({"activity_threshold": float("nan")}, "activity_threshold"),
    ],
)
def test_bad_params_are_refused(kwargs, field):
    with pytest.raises(ValueError, match=field):
        GtsomParams(**kwargs)
    p = GtsomParams()
    setattr(p, *next(iter(kwargs.items())))
    with pytest.raises(ValueError, match=field):
        Gtsom(4, p)


def test_unknown_or_mistyped_param_names_the_key():
    with pytest.raises(TypeError, match="unknown parameter 'a_t'"):
        GtsomParams(a_t=0.9)
    with pytest.raises(TypeError, match=r"GtsomParams\.alpha"):
        GtsomParams(alpha="high")


def test_bad_input_dim_is_refused():
    with pytest.raises(ValueError, match="input_dim must be >= 1"):
        Gtsom(0)


def test_repr_and_len():
    net, _ = trained(1000)
    text = repr(net)
    assert text.startswith("Gtsom(input_dim=16") and f"n_units={net.n_units}" in text
    assert len(net) == net.n_units


def test_public_names():
    for name in gtsom_nav.__all__:
        assert hasattr(gtsom_nav, name)
    # The extension's version (CMake's project version) is the package's (pyproject.toml).
    from importlib import metadata

    assert gtsom_nav.__version__ == metadata.version("gtsom-nav") == "0.2.0"


def test_params_property_is_a_copy():
    net = Gtsom(4, GtsomParams(max_units=50))
    p = net.params
    p.max_units = 7
    assert net.params.max_units == 50


@pytest.mark.parametrize("aging", [EdgeAging.every_win, EdgeAging.novel_win])
def test_a_repeated_familiar_input_takes_edges_apart_only_when_every_win_ages(aging):
    """A long run on one route shown to the network in miniature: after a uniform square, the
    unit with the most edges sees its own weight 100 times (d = 0, activity 1 >= a_T). At every
    win its edges but the one to the second best pass I_max = 50 and go; at novel wins only,
    none ages, so none goes (docs/design.md §2.4)."""
    p = GtsomParams(temporal_memory=False, edge_aging=aging)
    net = Gtsom(2, p)
    net.step_many(np.random.default_rng(3).uniform(0.0, 1.0, (3000, 2)))
    hub = max((int(i) for i in net.ids), key=lambda i: len(net.neighbours(i)))
    degree = len(net.neighbours(hub))
    assert degree >= 3
    before = {tuple(e) for e in net.edges}
    net.step_many(np.tile(net.weight(hub), (100, 1)))
    after = {tuple(e) for e in net.edges}
    if aging == EdgeAging.novel_win:
        assert after == before
    else:
        assert after < before and len(net.neighbours(hub)) == 1


def test_edge_aging_is_a_config_key_and_a_checkpoint_keeps_it():
    c = gtsom_nav.Config.preset("default").override("gtsom.edge_aging=novel_win")
    assert c.gtsom.edge_aging == EdgeAging.novel_win
    assert gtsom_nav.Config.preset("default").gtsom.edge_aging == EdgeAging.every_win
    assert GtsomParams.paper().edge_aging == EdgeAging.every_win
    net = Gtsom(2, c.gtsom)
    net.step_many(np.random.default_rng(0).uniform(0.0, 1.0, (200, 2)))
    back = Gtsom.from_bytes(net.to_bytes())
    assert back.params.edge_aging == EdgeAging.novel_win
    assert back.to_bytes() == net.to_bytes()
    with pytest.raises(
        gtsom_nav.ConfigError, match=r"gtsom\.edge_aging: expected one of every_win, novel_win"
    ):
        gtsom_nav.Config.preset("default").override("gtsom.edge_aging=novel")
