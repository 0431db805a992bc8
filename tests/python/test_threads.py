"""Native objects shared between Python threads.

While a call runs on another thread with the GIL released, every other call on the same object
raises RuntimeError naming the class and the busy call; it never races with the C++ loop. Each
test puts one object into a long GIL-free call on a worker thread, waits until it is seen busy
(polling a cheap call, bounded; no fixed sleep), calls every public method and property on it
from the main thread, then checks that the object still works and that its result is bit for
bit that of a single-threaded run. QLearner and the state spaces have no GIL-free call of their
own: they are held busy by ``_test_hooks.hold_busy``, a test-only module (built by ``make
install``, never shipped) that marks them in _core's busy registry as such a call would.
"""

from __future__ import annotations

import copy
import pickle
import re
import threading
import time
from typing import Any, Callable

import numpy as np
import pytest

import gtsom_nav as gn
from conftest import GROUND_TRUTH, small_config
from gtsom_nav import _core, _test_hooks
from gtsom_nav.experiments.run import agent_params

#: How long to wait for a worker to become busy: a bound against hanging, not a measurement.
BOUND_S = 60.0

Call = Callable[[], Any]


class Busy:
    """Runs ``work`` on a thread; on entry, returns once ``probe()`` raises the busy error."""

    def __init__(self, work: Call, probe: Call, message: str) -> None:
        self.message = message
        self.probe = probe
        self.result: Any = None
        self.error: BaseException | None = None
        self.thread = threading.Thread(target=self._run, args=(work,), daemon=True)

    def _run(self, work: Call) -> None:
        try:
            self.result = work()
        except BaseException as e:  # handed to the main thread in __exit__
            self.error = e

    def __enter__(self) -> Busy:
        self.thread.start()
        deadline = time.monotonic() + BOUND_S
        while True:
            try:
                self.probe()
            except RuntimeError as e:
                assert str(e) == self.message
                return self
            assert self.thread.is_alive(), "the work ended before it was seen busy"
            assert time.monotonic() < deadline, "the work was never seen busy"
            time.sleep(0.001)

    def check(self, calls: dict[str, Call]) -> None:
        """Every call raises the busy error (and the work is still running after them)."""
        for name, call in calls.items():
            with pytest.raises(RuntimeError) as info:
                call()
            assert str(info.value) == self.message, name
        # All of them raised, and the busy time is one interval: they all fell inside it.
        assert self.thread.is_alive(), "the work ended during the checks: make it longer"

    def __exit__(self, *exc: object) -> None:
        self.thread.join()
        if self.error is not None:
            raise self.error


def busy_message(cls: str, call: str) -> str:
    return f"{cls}: busy in {call} on another thread"


def public_api(cls: type) -> set[str]:
    """The instance methods and properties of a bound class that touch an object: its public
    names and the protocol dunders, without static members."""
    dunders = {"__repr__", "__len__", "__contains__", "__getstate__"}
    names = set()
    for base in cls.__mro__:
        if base.__module__ != _core.__name__:  # object, pybind11_object
            continue
        for name, attr in base.__dict__.items():
            if name.startswith("_") and name not in dunders:
                continue
            if isinstance(attr, staticmethod) or type(attr).__name__ == "pybind11_static_property":
                continue
            names.add(name)
    return names


def covers(calls: dict[str, Call], cls: type) -> None:
    """The calls exercise every public method and property of cls (a new one must be added)."""
    exercised = {re.sub(r"\W.*", "", name) for name in calls}
    assert public_api(cls) <= exercised, sorted(public_api(cls) - exercised)


def pickling(obj: Any) -> dict[str, Call]:
    return {
        "to_bytes": obj.to_bytes,
        "__getstate__": obj.__getstate__,
        "pickle": lambda: pickle.dumps(obj),
        "copy": lambda: copy.copy(obj),
        "deepcopy": lambda: copy.deepcopy(obj),
        "__repr__": lambda: repr(obj),
    }


# ---- Gtsom ----------------------------------------------------------------------------------


def gtsom_pair() -> tuple[gn.Gtsom, np.ndarray]:
    # Many units (a high threshold, 64 dimensions): step_many takes seconds.
    net = gn.Gtsom(64, gn.GtsomParams(activity_threshold=0.99))
    xs = np.random.default_rng(5).random((60_000, 64))
    return net, xs


def test_gtsom_busy_in_step_many_raises_then_matches_a_single_thread():
    g, xs = gtsom_pair()
    x = xs[0]
    calls: dict[str, Call] = {
        "step": lambda: g.step(x),
        "step_many": lambda: g.step_many(xs[:2]),
        "reset_memory": g.reset_memory,
        "input_dim": lambda: g.input_dim,
        "weight_dim": lambda: g.weight_dim,
        "n_units": lambda: g.n_units,
        "n_edges": lambda: g.n_edges,
        "steps": lambda: g.steps,
        "params": lambda: g.params,
        "max_distance_seen": lambda: g.max_distance_seen,
        "ids": lambda: g.ids,
        "weights": lambda: g.weights,
        "habituation": lambda: g.habituation,
        "edges": lambda: g.edges,
        "edge_ages": lambda: g.edge_ages,
        "memory": lambda: g.memory,
        "last_input": lambda: g.last_input,
        "weight": lambda: g.weight(0),
        "neighbours": lambda: g.neighbours(0),
        "__contains__": lambda: 0 in g,
        "__len__": lambda: len(g),
        "groups": g.groups,
        "group_of": lambda: g.group_of(0),
        "group_labels": g.group_labels,
        **pickling(g),
    }
    covers(calls, gn.Gtsom)
    message = busy_message("Gtsom", "step_many()")
    with Busy(lambda: g.step_many(xs), lambda: g.n_units, message) as busy:
        busy.check(calls)
    alone, _ = gtsom_pair()
    expected = alone.step_many(xs)
    np.testing.assert_array_equal(busy.result, expected)
    assert g.to_bytes() == alone.to_bytes()
    assert g.step(x).winner == alone.step(x).winner  # it works after
    assert g.to_bytes() == alone.to_bytes()


def test_two_threads_stepping_one_gtsom_one_raises_the_other_finishes():
    g, xs = gtsom_pair()
    message = busy_message("Gtsom", "step_many()")
    with Busy(lambda: g.step_many(xs), lambda: g.n_units, message) as busy:
        second = Busy(lambda: g.step_many(xs), lambda: None, message)
        second.thread.start()
        second.thread.join()
        assert isinstance(second.error, RuntimeError) and str(second.error) == message
        assert busy.thread.is_alive()
    alone, _ = gtsom_pair()
    np.testing.assert_array_equal(busy.result, alone.step_many(xs))
    assert g.to_bytes() == alone.to_bytes()


# ---- GridMapper -----------------------------------------------------------------------------


def prior_map() -> gn.OccupancyGrid:
    builder = gn.GridMapper(gn.GridMapperParams(mode="ground_truth"))
    w = gn.World(gn.Maze.builtin("cross"), seed=1)
    s = w.reset()
    builder.reset_episode(s.true_pose, s.scan)
    for a in (0, 0, 0, 0):  # turns in place: no collision
        st = w.step(a)
        builder.update(st.scan, st.odometry, st.true_pose)
    return builder.occupancy_grid()


def mapper_pair(prior: gn.OccupancyGrid) -> tuple[gn.GridMapper, gn.WorldStep]:
    # Monte Carlo localization with many particles and rays: one update takes seconds.
    mapper = gn.GridMapper(
        gn.GridMapperParams(mode="mcl", mcl_particles=400_000), seed=3, prior_map=prior
    )
    w = gn.World(gn.Maze.builtin("cross"), gn.WorldParams(n_rays=256), seed=2)
    s = w.reset()
    mapper.reset_episode(s.true_pose, s.scan)
    return mapper, w.step(2)


def test_grid_mapper_busy_in_update_raises_then_matches_a_single_thread(tmp_path):
    prior = prior_map()
    m, st = mapper_pair(prior)
    calls: dict[str, Call] = {
        "reset_episode": lambda: m.reset_episode((0.0, 0.0, 0.0)),
        "update": lambda: m.update(st.scan, st.odometry, st.true_pose),
        "pose": lambda: m.pose,
        "covariance": lambda: m.covariance,
        "episode_records": lambda: m.episode_records,
        "ate": lambda: m.ate,
        "occupancy_grid": m.occupancy_grid,
        "count_cells": lambda: m.count_cells(0.0, 0.0, 1.0),
        "map": lambda: m.map,
        "origin": lambda: m.origin,
        "resolution": lambda: m.resolution,
        "map_accuracy": lambda: m.map_accuracy(np.array([[0.0, 0.0, 1.0, 0.0]])),
        "save_ros_map": lambda: m.save_ros_map(tmp_path / "m.yaml"),
        "params": lambda: m.params,
        "steps": lambda: m.steps,
        **pickling(m),
    }
    covers(calls, gn.GridMapper)
    message = busy_message("GridMapper", "update()")
    work = lambda: m.update(st.scan, st.odometry, st.true_pose)  # noqa: E731
    with Busy(work, lambda: m.steps, message) as busy:
        busy.check(calls)
    assert not (tmp_path / "m.yaml").exists()
    alone, _ = mapper_pair(prior)
    expected = alone.update(st.scan, st.odometry, st.true_pose)
    assert busy.result.pose == expected.pose
    assert m.to_bytes() == alone.to_bytes()
    assert m.count_cells(0.0, 0.0, 1.0).total == alone.count_cells(0.0, 0.0, 1.0).total


# ---- QLearner and the state spaces (no GIL-free call of their own) ---------------------------


def held_busy(obj: Any, message: str) -> tuple[Busy, threading.Event]:
    release = threading.Event()
    busy = Busy(lambda: _test_hooks.hold_busy(obj, release.wait), lambda: len(obj), message)
    return busy, release


def learner() -> gn.QLearner:
    q = gn.QLearner(seed=4)
    q.add_state(0)
    q.add_state(1)
    q.act(0)
    q.observe_reward(-1.0)
    return q


def test_q_learner_held_busy_raises_then_is_unchanged():
    q = learner()
    obs = gn.StateObservation(state=1)
    calls: dict[str, Call] = {
        "add_state": lambda: q.add_state(7),
        "remove_state": lambda: q.remove_state(1),
        "remove_states": lambda: q.remove_states([1]),
        "has_state": lambda: q.has_state(0),
        "__contains__": lambda: 0 in q,
        "__len__": lambda: len(q),
        "n_states": lambda: q.n_states,
        "states": q.states,
        "act(observation)": lambda: q.act(obs),
        "act(state)": lambda: q.act(1),
        "observe_reward": lambda: q.observe_reward(1.0),
        "end_episode": lambda: q.end_episode(True),
        "learn_outcome": lambda: q.learn_outcome(0, 2, -100.0),
        "reset_episode": q.reset_episode,
        "q_values": lambda: q.q_values(0),
        "set_q_values": lambda: q.set_q_values(0, [1.0, 2.0, 3.0]),
        "traces": lambda: q.traces(0),
        "n_active_traces": lambda: q.n_active_traces,
        "update_counts": lambda: q.update_counts(0),
        "model": lambda: q.model(0, 0),
        "n_modelled": lambda: q.n_modelled,
        "n_planning_updates": lambda: q.n_planning_updates,
        "value": lambda: q.value(0),
        "greedy_action": lambda: q.greedy_action(0),
        "sample_greedy_action": lambda: q.sample_greedy_action(0),
        "q_table": q.q_table,
        "params": lambda: q.params,
        "seed": lambda: q.seed,
        "current_state": lambda: q.current_state,
        "current_action": lambda: q.current_action,
        "pending_steps": lambda: q.pending_steps,
        "pending_return": lambda: q.pending_return,
        "n_updates": lambda: q.n_updates,
        "n_decisions": lambda: q.n_decisions,
        "n_explorations": lambda: q.n_explorations,
        **pickling(q),
    }
    covers(calls, gn.QLearner)
    busy, release = held_busy(q, busy_message("QLearner", "hold_busy()"))
    with busy:
        busy.check(calls)
        release.set()
    alone = learner()
    assert q.to_bytes() == alone.to_bytes()
    assert q.act(1) == alone.act(1)  # it works after
    assert q.to_bytes() == alone.to_bytes()


def state_space(kind: type) -> Any:
    s = kind(gn.StateSpaceParams())
    s.identify(3, gn.Pose2D(0.0, 0.0, 0.0))
    s.identify(4, gn.Pose2D(1.0, 0.0, 0.0))
    return s


@pytest.mark.parametrize("kind", [gn.GtsomStateSpace, gn.GridStateSpace])
def test_state_space_held_busy_raises_then_is_unchanged(kind):
    s = state_space(kind)
    pose = gn.Pose2D(2.0, 0.0, 0.0)
    calls: dict[str, Call] = {
        "identify(query)": lambda: s.identify(gn.StateQuery(5, pose)),
        "identify(winner, pose)": lambda: s.identify(5, pose),
        "remove_unit": lambda: s.remove_unit(3),
        "forget_idle": s.forget_idle,
        "n_states": lambda: s.n_states,
        "n_created": lambda: s.n_created,
        "has_state": lambda: s.has_state(0),
        "__contains__": lambda: 0 in s,
        "__len__": lambda: len(s),
        "state_info": lambda: s.state_info(0),
        "states": s.states,
        "state_table": s.state_table,
        "params": lambda: s.params,
        **pickling(s),
    }
    if kind is gn.GtsomStateSpace:
        calls["n_units"] = lambda: s.n_units
        calls["states_of_unit"] = lambda: s.states_of_unit(3)
    else:
        calls["cell_of"] = lambda: s.cell_of(pose)
    covers(calls, kind)
    busy, release = held_busy(s, busy_message(kind.__name__, "hold_busy()"))
    with busy:
        busy.check(calls)
        release.set()
    alone = state_space(kind)
    assert s.to_bytes() == alone.to_bytes()
    assert s.identify(5, pose) == alone.identify(5, pose)  # it works after
    assert s.to_bytes() == alone.to_bytes()


# ---- World ----------------------------------------------------------------------------------


def world_pair() -> tuple[gn.World, np.ndarray]:
    w = gn.World(gn.Maze.builtin("cross"), seed=6)
    actions = np.random.default_rng(6).integers(0, 3, 400_000)
    return w, actions


def world_calls(w: gn.World) -> dict[str, Call]:
    return {
        "reset": w.reset,
        "reset_at": lambda: w.reset_at(0),
        "reseed": lambda: w.reseed(1),
        "step": lambda: w.step(2),
        "rollout": lambda: w.rollout(np.array([2])),
        "pose": lambda: w.pose,
        "true_pose": lambda: w.true_pose,
        "last_step": lambda: w.last_step,
        "episode_over": lambda: w.episode_over,
        "episodes": lambda: w.episodes,
        "start_index": lambda: w.start_index,
        "goal_radius": lambda: w.goal_radius,
        "maze": lambda: w.maze,
        "params": lambda: w.params,
        "cast_rays": lambda: w.cast_rays((0.0, 0.0, 0.0)),
        "__repr__": lambda: repr(w),
    }


def test_world_busy_in_rollout_raises_then_matches_a_single_thread():
    w, actions = world_pair()
    calls = world_calls(w)
    covers(calls, gn.World)
    message = busy_message("World", "rollout()")
    with Busy(lambda: w.rollout(actions, True), lambda: w.episodes, message) as busy:
        busy.check(calls)
    alone, _ = world_pair()
    expected = alone.rollout(actions, True)
    for key, column in expected.items():
        np.testing.assert_array_equal(busy.result[key], column, err_msg=key)
    assert w.episodes == alone.episodes
    assert w.step(0).ranges.tolist() == alone.step(0).ranges.tolist()  # it works after


# ---- Agent ----------------------------------------------------------------------------------

EPISODES = 400


def agent() -> gn.Agent:
    return gn.Agent(gn.Maze.builtin("cross"), agent_params(small_config(None, GROUND_TRUTH)))


def agent_calls(a: gn.Agent) -> dict[str, Call]:
    def set_recording() -> None:
        a.recording = False

    def set_learning() -> None:
        a.learning = True

    return {
        "begin_episode()": a.begin_episode,
        "begin_episode(start_index)": lambda: a.begin_episode(0),
        "begin_episode(scan, start_pose)": lambda: a.begin_episode(
            gn.RangeScan([1.0] * 16), gn.Pose2D(0.0, 0.0, 0.0)
        ),
        "step": a.step,
        "choose_action": a.choose_action,
        "observe": lambda: a.observe(
            gn.RangeScan([1.0] * 16), gn.Odometry(), -1.0, gn.Outcome.running, 1
        ),
        "in_episode": lambda: a.in_episode,
        "run_episode": a.run_episode,
        "run": lambda: a.run(1),
        "history": lambda: a.history,
        "total_steps": lambda: a.total_steps,
        "recording": lambda: a.recording,
        "recording=": set_recording,
        "clear_trace": a.clear_trace,
        "learning": lambda: a.learning,
        "learning=": set_learning,
        "reseed_world": lambda: a.reseed_world(1),
        "set_maze": lambda: a.set_maze(a.maze),
        "set_q_values": lambda: a.set_q_values(0, [0.0, 0.0, 0.0]),
        "trace": a.trace,
        "params": lambda: a.params,
        "maze": lambda: a.maze,
        "gtsom": lambda: a.gtsom,
        "learner": lambda: a.learner,
        "state_space": lambda: a.state_space,
        "world": lambda: a.world,
        "mapper": lambda: a.mapper,
        "evaluate": lambda: gn.evaluate(a),
        "to_bytes": a.to_bytes,
        "__repr__": lambda: repr(a),
    }


def test_agent_busy_in_run_raises_on_it_and_its_live_views_then_matches_a_single_thread():
    a = agent()
    world, mapper = a.world, a.mapper  # live views into the agent, taken before
    calls = agent_calls(a)
    covers(calls, gn.Agent)
    with Busy(lambda: a.run(EPISODES), lambda: a.total_steps, busy_message("Agent", "run()")) as b:
        b.check(calls)
        # The views reach the agent's own world and mapper: busy with it.
        b.message = busy_message("World", "Agent.run()")
        b.check({"world." + k: c for k, c in world_calls(world).items()})
        b.message = busy_message("GridMapper", "Agent.run()")
        b.check({"mapper.pose": lambda: mapper.pose, "mapper.map": lambda: mapper.map})
    alone = agent()
    expected = alone.run(EPISODES)
    assert [r.to_dict() for r in b.result] == [r.to_dict() for r in expected]
    assert a.to_bytes() == alone.to_bytes()
    assert a.run_episode().to_dict() == alone.run_episode().to_dict()  # it works after


def test_agent_busy_in_evaluate_raises():
    a = agent()
    a.run(3)
    params = gn.EvaluationParams(episodes_per_start=400)
    message = busy_message("Agent", "evaluate()")
    with Busy(lambda: gn.evaluate(a, params), lambda: a.total_steps, message) as busy:
        busy.check({"step": a.step, "run": lambda: a.run(1), "evaluate": lambda: gn.evaluate(a)})
    alone = agent()
    alone.run(3)
    expected = gn.evaluate(alone, params)
    assert [e.to_dict() for e in busy.result] == [e.to_dict() for e in expected]


def test_agent_raises_while_its_live_world_is_busy_in_a_rollout():
    a = agent()
    world = a.world
    actions = np.random.default_rng(1).integers(0, 3, 400_000)
    message = busy_message("World", "rollout()")
    with Busy(lambda: world.rollout(actions, True), lambda: world.episodes, message) as busy:
        busy.check({"run": lambda: a.run(1), "step": a.step, "to_bytes": a.to_bytes})
