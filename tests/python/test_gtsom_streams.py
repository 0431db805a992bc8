"""The GTSOM's class defaults behave as a growing network (the bars of docs/design.md
§2.2), each stream at its judged length on one or two seeds (the network is fast; the
benchmark tools/bench/bench_gtsom_dynamics.py runs every bar over 10 seeds and prints each):
it grows to the data, settles, forgets what it stops seeing, finds the clusters' structure,
and stays bounded on a stream that never dwells. The plain GWR of tools/reference/gwr.py is
the yardstick, and the paper's literal reading the contrast (it never forgets; its stall
under a capped rate is in test_demo_dynamics.py)."""

from __future__ import annotations

import numpy as np
import pytest

import gtsom_nav as gn
from conftest import load_script
from gtsom_nav.analysis.gtsom import quantization_error, units_near
from gtsom_nav.analysis.streams import scenario


def reference_gwr():
    """tools/reference/gwr.py (a reference, not part of the package)."""
    return load_script("tools/reference/gwr.py")


def fed(params: gn.GtsomParams, *arrays: np.ndarray) -> gn.Gtsom:
    net = gn.Gtsom(16, params)
    for x in arrays:
        net.step_many(x)
    return net


@pytest.mark.parametrize("seed", [0, 1])
def test_dwell_grows_to_the_prototypes_as_well_as_gwr(seed):
    s = scenario("dwell", seed=seed)
    phase = s.phases[0]
    net = fed(gn.GtsomParams(), phase.X)
    qe = quantization_error(net, phase.fresh)
    assert net.n_units >= 5
    assert qe <= 0.05
    # Every prototype has a unit of its own within the noise.
    assert all(units_near(net, p[None, :], radius=0.1) >= 1 for p in s.points)
    # The yardstick, on the same inputs: a plain GWR gets about the same error.
    gwr = reference_gwr().Gwr(16, seed=seed)
    for x in phase.X[:10_000]:
        gwr.step(x)
    assert qe <= gwr.quantization_error(phase.fresh) + 0.01
    assert net.n_units <= 4 * gwr.n_units


def _count_change_over_the_last_100k(params: gn.GtsomParams, seed: int) -> tuple[int, int]:
    s = scenario("settle", seed=seed)
    net = fed(params, s.phases[0].X)
    rest = s.phases[1].X
    net.step_many(rest[:100_000])
    before = net.n_units
    net.step_many(rest[100_000:])
    assert quantization_error(net, s.phases[1].fresh) <= 0.05
    return before, net.n_units


@pytest.mark.parametrize("seed", [0, 9])
def test_settles_on_a_stationary_stream(seed):
    """The settle bar: the count changes by at most 5% over the last 100k of 230k steps."""
    before, after = _count_change_over_the_last_100k(gn.GtsomParams(), seed)
    assert abs(after - before) <= 0.05 * before


def test_without_keep_last_edge_and_novelty_steps_it_drifts():
    """Seed 9 under the reading before them (docs/design.md §2.3): 18 -> 21 units."""
    params = gn.GtsomParams(keep_last_edge=False, novelty_steps=1)
    before, after = _count_change_over_the_last_100k(params, 9)
    assert abs(after - before) > 0.05 * before


@pytest.mark.parametrize("seed", [0, 1])
def test_forgets_a_prototype_it_stops_seeing(seed):
    s = scenario("forget_drop", seed=seed)
    net = fed(gn.GtsomParams(), s.phases[0].X)
    assert units_near(net, s.points[4:], radius=0.15) >= 1  # it had learnt p4
    net.step_many(s.phases[1].X)
    assert units_near(net, s.points[4:], radius=0.15) == 0
    assert quantization_error(net, s.phases[1].fresh) <= 0.05  # and kept the other four


def test_the_paper_reading_never_forgets():
    s = scenario("forget_drop", seed=0, scale=0.5)
    net = fed(gn.GtsomParams.paper(), *(p.X for p in s.phases))
    assert units_near(net, s.points[4:], radius=0.15) >= 1


@pytest.mark.parametrize("seed", [0, 1])
def test_a_new_set_of_prototypes_replaces_the_old(seed):
    s = scenario("forget_swap", seed=seed)
    a, b = s.points[:4], s.points[4:]
    net = fed(gn.GtsomParams(), s.phases[0].X)
    assert units_near(net, a, radius=0.15) >= 4
    net.step_many(s.phases[1].X)
    assert units_near(net, a, radius=0.15) == 0
    assert units_near(net, b, radius=0.15) == net.n_units
    assert quantization_error(net, s.phases[1].fresh) <= 0.05


@pytest.mark.parametrize("seed", [0, 1])
def test_groups_are_the_clusters(seed):
    blobs = scenario("blobs", seed=seed)
    net = fed(gn.GtsomParams(), blobs.phases[0].X)
    groups = net.groups()
    assert len(groups) == 5
    # Each group around one blob centre, each centre with one group.
    centre_of = {}
    for g, members in enumerate(groups):
        w = np.array([net.weight(int(u))[:16] for u in members])
        nearest = np.sqrt(((w[:, None, :] - blobs.points[None]) ** 2).sum(2)).argmin(1)
        assert len(set(nearest.tolist())) == 1
        centre_of[g] = int(nearest[0])
    assert sorted(centre_of.values()) == [0, 1, 2, 3, 4]
    moons = scenario("moons", seed=seed)
    assert len(fed(gn.GtsomParams(), moons.phases[0].X).groups()) == 2


def test_stays_bounded_when_the_input_never_dwells():
    s = scenario("switch", seed=0)
    net = fed(gn.GtsomParams(), s.phases[0].X)
    assert 5 <= net.n_units <= 50
    assert quantization_error(net, s.phases[0].fresh) <= 0.1


def test_a_huge_finite_input_leaves_the_network_finite_and_growing():
    phase = scenario("dwell", seed=2, steps=5000).phases[0]
    net = fed(gn.GtsomParams(), phase.X)
    with pytest.raises(ValueError, match=r"beyond the \+-1e\+100"):
        net.step(np.full(16, 1e155))
    net.step(np.full(16, 1e100))  # the bound itself is accepted...
    assert np.isfinite(net.weights).all()  # ...and leaves every weight finite
    units = net.n_units
    net.step_many(scenario("dwell", seed=3, steps=20_000).phases[0].X)
    assert np.isfinite(net.weights).all()
    assert net.n_units >= 5 and net.n_units != units
