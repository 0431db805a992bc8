"""State identification from Python: GtsomStateSpace, GridStateSpace, their params."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import gtsom_nav as gn


def q(unit: int, x: float, y: float, theta: float = 0.0) -> gn.StateQuery:
    return gn.StateQuery(winner=unit, pose=gn.Pose2D(x, y, theta))


# ---- params ----------------------------------------------------------------------------


def test_params_defaults_are_the_papers_reading_and_keywords_are_checked():
    p = gn.StateSpaceParams()
    assert p.kind == gn.StateSpaceKind.gtsom
    assert p.radius == pytest.approx(0.40)
    assert p.anchor == gn.AnchorMode.position
    assert p.inherit_values is False
    p = gn.StateSpaceParams(radius=0.5, anchor=gn.AnchorMode.position_heading)
    assert (p.radius, p.anchor) == (0.5, gn.AnchorMode.position_heading)
    assert "radius=0.5" in repr(p)
    assert pickle.loads(pickle.dumps(p)) == p
    with pytest.raises(TypeError, match="unknown parameter 'radious'"):
        gn.StateSpaceParams(radious=0.5)
    with pytest.raises(ValueError, match=r"StateSpaceParams\.radius"):
        gn.StateSpaceParams(radius=-1.0)
    with pytest.raises(ValueError, match="heading_bins"):
        gn.GridStateSpace(gn.StateSpaceParams(heading_bins=0))


# ---- GTSOM states --------------------------------------------------------------------------


def test_same_unit_within_radius_is_the_same_state_and_beyond_is_new():
    space = gn.GtsomStateSpace()  # R = 0.40 m
    first = space.identify(q(3, 1.0, 2.0))
    assert first == gn.StateObservation(state=0, is_new=True, inherit_from=gn.NO_STATE)
    same = space.identify(q(3, 1.0 + 0.39, 2.0))
    assert (same.state, same.is_new) == (first.state, False)
    new = space.identify(3, gn.Pose2D(1.0, 2.0 + 0.41))  # the (winner, pose) form
    assert new.is_new and new.state != first.state
    assert space.state_info(new.state).anchor == gn.Pose2D(1.0, 2.41, 0.0)
    assert len(space) == 2 and space.n_units == 1


def test_different_units_never_share_a_state():
    space = gn.GtsomStateSpace()
    a = space.identify(q(1, 0.0, 0.0))
    b = space.identify(q(2, 0.0, 0.0))
    assert b.is_new and b.state != a.state
    assert space.state_info(b.state).unit == 2


def test_heading_anchor_separates_opposite_headings():
    space = gn.GtsomStateSpace(gn.StateSpaceParams(anchor=gn.AnchorMode.position_heading))
    east = space.identify(q(0, 0.0, 0.0, 0.0))
    west = space.identify(q(0, 0.0, 0.0, math.pi))
    assert west.is_new and west.state != east.state
    assert space.identify(q(0, 0.1, 0.0, -math.pi + 0.1)).state == west.state
    # The paper's (x, y) anchor would have called both the same state.
    plain = gn.GtsomStateSpace()
    assert plain.identify(q(0, 0, 0, 0)).state == plain.identify(q(0, 0, 0, math.pi)).state


def test_removing_a_unit_drops_its_states_and_reports_them():
    space = gn.GtsomStateSpace()
    a0 = space.identify(q(5, 0.0, 0.0)).state
    a1 = space.identify(q(5, 3.0, 0.0)).state
    b0 = space.identify(q(6, 0.0, 0.0)).state
    assert space.remove_unit(5) == [a0, a1]
    assert a0 not in space and a1 not in space and b0 in space
    with pytest.raises(IndexError):
        space.state_info(a0)
    # Ids are never reused.
    assert space.identify(q(5, 0.0, 0.0)).state == 3
    assert space.n_created == 4


@pytest.mark.parametrize("unit", [99, 5, -1])
def test_remove_unit_of_a_unit_owning_no_state_is_refused_and_changes_nothing(unit):
    # Was accepted silently (an empty list): a wrong unit id went unnoticed. Unit 5's states
    # are removed first, so it owns none either.
    space = gn.GtsomStateSpace()
    space.identify(q(5, 0.0, 0.0))
    space.remove_unit(5)
    space.identify(q(6, 0.0, 0.0))
    before = space.to_bytes()
    with pytest.raises(IndexError, match=f"unit {unit} owns no state"):
        space.remove_unit(unit)
    assert space.to_bytes() == before


def test_new_state_names_the_nearest_state_to_inherit_from():
    space = gn.GtsomStateSpace(gn.StateSpaceParams(inherit_values=True, inherit_radius=0.4))
    space.identify(q(1, 0.35, 0.0))
    near = space.identify(q(2, -0.2, 0.0)).state
    fresh = space.identify(q(3, 0.0, 0.0))
    assert fresh.is_new and fresh.inherit_from == near
    assert space.identify(q(3, 9.0, 9.0)).inherit_from == gn.NO_STATE


def test_same_group_scope_inherits_only_within_the_winners_group():
    params = gn.StateSpaceParams(
        inherit_values=True, inherit_radius=0.6, inherit_scope=gn.InheritScope.same_group
    )
    space = gn.GtsomStateSpace(params)
    other_group = space.identify(3, gn.Pose2D(0.1, 0.0, 0.0), [3]).state  # nearest, unit 3
    same_group = space.identify(2, gn.Pose2D(-0.45, 0.0, 0.0), [2, 1]).state
    # The group may come unsorted from Python: it is sorted on the way in.
    fresh = space.identify(gn.StateQuery(1, gn.Pose2D(0.0, 0.0, 0.0), [2, 1]))
    assert fresh.is_new and fresh.inherit_from == same_group != other_group
    with pytest.raises(ValueError, match="winner_group"):
        space.identify(4, gn.Pose2D(5.0, 5.0, 0.0))  # no group given: refused, nothing added
    assert len(space) == 3
    assert gn.StateQuery(1, gn.Pose2D(), [5, 1]).winner_group == [1, 5]


def test_bad_queries_raise_and_change_nothing():
    space = gn.GtsomStateSpace()
    with pytest.raises(ValueError, match="winner"):
        space.identify(q(-1, 0.0, 0.0))
    with pytest.raises(ValueError, match="finite"):
        space.identify(q(0, math.nan, 0.0))
    assert space.n_states == 0 and space.n_created == 0


def test_state_table_and_checkpoint_round_trip():
    params = gn.StateSpaceParams(anchor=gn.AnchorMode.position_heading, inherit_values=True)
    space = gn.GtsomStateSpace(params)
    rng = np.random.default_rng(0)
    for _ in range(60):
        x, y, t = rng.uniform(-2, 2, size=3)
        space.identify(q(int(rng.integers(4)), x, y, t))
    space.remove_unit(1)
    table = space.state_table()
    assert set(table) == {"id", "unit", "x", "y", "theta"}
    assert list(table["id"]) == [s.id for s in space.states()]
    assert 1 not in set(table["unit"])
    copies = [gn.StateSpace.from_bytes(space.to_bytes()), pickle.loads(pickle.dumps(space))]
    queries = [q(int(rng.integers(5)), *rng.uniform(-2, 2, size=3)) for _ in range(30)]
    expected = [space.identify(query) for query in queries]
    assert any(o.is_new for o in expected) and not all(o.is_new for o in expected)
    for copy in copies:
        assert isinstance(copy, gn.GtsomStateSpace)
        assert copy.params == params
        assert [copy.identify(query) for query in queries] == expected
    with pytest.raises(RuntimeError, match="STATE_SPACE"):
        gn.StateSpace.from_bytes(b"garbage bytes here")


# ---- grid states ---------------------------------------------------------------------------


def test_grid_cells_and_heading_bins():
    grid = gn.make_state_space(gn.StateSpaceParams(kind=gn.StateSpaceKind.grid))
    assert isinstance(grid, gn.GridStateSpace)
    a = grid.identify(q(-1, 0.05, 0.05, 0.0))
    assert a.is_new and a.inherit_from == gn.NO_STATE
    assert grid.identify(q(9, 0.35, 0.35, 0.7)) == gn.StateObservation(a.state, False, -1)
    assert grid.identify(q(-1, 0.45, 0.05, 0.0)).state != a.state
    assert grid.identify(q(-1, 0.05, 0.05, math.pi / 2)).state != a.state
    assert grid.cell_of(gn.Pose2D(-0.01, 0.81, -math.pi / 2)) == (-1, 2, 3)
    assert grid.remove_unit(9) == []
    copy = pickle.loads(pickle.dumps(grid))
    assert isinstance(copy, gn.GridStateSpace) and copy.n_states == grid.n_states


# ---- with the real network ----------------------------------------------------------------


def test_states_follow_the_network_through_unit_removals():
    """The Agent's plumbing: Gtsom winner + pose -> state; removed units take their states and
    Q-values along. Afterwards no state belongs to a unit the network no longer has."""
    gtsom = gn.Gtsom(
        4,
        gn.GtsomParams(max_edge_age=3, removal_guard=gn.RemovalGuard.none, activity_threshold=0.95),
    )
    space = gn.GtsomStateSpace()
    learner = gn.QLearner(gn.QLearnerParams(epsilon=0.2), seed=1)
    rng = np.random.default_rng(7)
    removed_units = 0
    for _ in range(1500):
        step = gtsom.step(rng.uniform(0, 1, size=4))
        for unit in step.removed:
            removed_units += 1
            if len(space.states_of_unit(unit)):  # a unit that never won owns none
                learner.remove_states(space.remove_unit(unit))
        obs = space.identify(step.winner, gn.Pose2D(*rng.uniform(-2, 2, size=2)))
        learner.act(obs)
        learner.observe_reward(-1.0)
    assert removed_units > 0  # the test means something only if removals happened
    live_units = set(gtsom.ids.tolist())
    assert {s.unit for s in space.states()} <= live_units
    assert learner.states().tolist() == [s.id for s in space.states()]
