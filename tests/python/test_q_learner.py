"""The Q-learner from Python: hand-computed updates, held decisions, seeding, removal."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import gtsom_nav as gn


def greedy(mode=gn.RewardMode.sum, lr=0.5, discount=0.9) -> gn.QLearnerParams:
    return gn.QLearnerParams(learning_rate=lr, discount=discount, epsilon=0.0, reward_mode=mode)


def two_states(params: gn.QLearnerParams) -> gn.QLearner:
    q = gn.QLearner(params)
    q.add_state(0)
    q.add_state(1)
    q.set_q_values(0, [0.0, 0.0, 3.0])
    q.set_q_values(1, np.array([1.0, 5.0, 2.0]))
    return q


def test_params_defaults_are_the_papers_values():
    p = gn.QLearnerParams()
    assert (p.n_actions, p.learning_rate, p.discount, p.epsilon) == (3, 0.9, 0.95, 0.05)
    assert p.reward_mode == gn.RewardMode.sum
    with pytest.raises(ValueError, match=r"QLearnerParams\.epsilon"):
        gn.QLearnerParams(epsilon=1.5)


def test_sum_update_by_hand_and_terminal_bootstraps_zero():
    q = two_states(greedy())
    assert q.act(0) == 2
    q.observe_reward(-1.0)
    q.observe_reward(-1.0)
    assert q.n_updates == 0
    assert q.act(1) == 1
    # G = -2, bootstrap 0.9 * 5: Q = 3 + 0.5 * (-2 + 4.5 - 3) = 2.75
    assert q.q_values(0).tolist() == [0.0, 0.0, 2.75]
    q.observe_reward(100.0)
    q.end_episode(terminal=True)
    assert q.q_values(1)[1] == pytest.approx(5 + 0.5 * (100 - 5))
    assert q.current_state == gn.NO_STATE


def test_semi_markov_update_by_hand():
    q = two_states(greedy(gn.RewardMode.semi_markov))
    q.act(0)
    q.observe_reward(-1.0)
    q.observe_reward(-1.0)
    q.act(1)
    # G = -1 - 0.9 = -1.9, bootstrap 0.9^2 * 5 = 4.05: Q = 3 + 0.5 * (2.15 - 3)
    assert q.q_values(0)[2] == pytest.approx(2.575, abs=1e-12)


def test_action_is_held_while_the_state_stays_and_nothing_is_learnt():
    q = gn.QLearner(gn.QLearnerParams(epsilon=1.0), seed=3)
    q.add_state(0)
    a = q.act(0)
    for _ in range(30):
        q.observe_reward(-1.0)
        assert q.act(0) == a
    assert (q.n_updates, q.n_decisions, q.pending_steps) == (0, 1, 30)
    assert q.pending_return == -30.0


def actions_of(seed: int, n: int = 300) -> list[int]:
    q = gn.QLearner(gn.QLearnerParams(epsilon=0.3), seed=seed)
    out = []
    for s in range(n):
        q.act(gn.StateObservation(s, True, s - 1 if s else gn.NO_STATE))
        out.append(q.current_action)
        q.observe_reward(1.0 if out[-1] == 2 else -1.0)
    return out


def test_same_seed_twice_gives_identical_actions():
    assert actions_of(42) == actions_of(42)
    assert actions_of(42) != actions_of(43)


def test_ties_are_broken_at_random():
    q = gn.QLearner(greedy(), seed=5)
    q.add_state(0)
    q.set_q_values(0, [2.0, 0.0, 2.0])
    chosen = []
    for _ in range(300):
        chosen.append(q.act(0))
        q.reset_episode()
    counts = np.bincount(chosen, minlength=3)
    assert counts[0] > 100 and counts[2] > 100 and counts[1] == 0
    assert q.greedy_action(0) == 0  # the deterministic query: first maximum


@pytest.mark.parametrize(
    "ids, error", [([0, 0, 99], ValueError), ([0, 99], IndexError), ([3, 1, 3], ValueError)]
)
def test_remove_states_refuses_duplicates_and_unknown_ids_and_changes_nothing(ids, error):
    # Was accepted silently: [0, 0, 99] removed state 0 and said nothing of the rest.
    q = gn.QLearner(greedy())
    for s in range(6):
        q.add_state(s)
        q.set_q_values(s, [s, 10 + s, 20 + s])
    before = q.to_bytes()
    with pytest.raises(error, match="nothing was removed"):
        q.remove_states(ids)
    assert q.to_bytes() == before


def test_removing_states_removes_their_values_only():
    q = gn.QLearner(greedy())
    for s in range(6):
        q.add_state(s)
        q.set_q_values(s, [s, 10 + s, 20 + s])
    assert q.remove_states([0, 4]) == 2
    assert q.states().tolist() == [1, 2, 3, 5]
    for s in q.states().tolist():
        assert q.q_values(s).tolist() == [s, 10 + s, 20 + s]
    with pytest.raises(IndexError):
        q.q_values(4)
    with pytest.raises(IndexError):
        q.act(0)
    ids, values = q.q_table()
    assert ids.tolist() == [1, 2, 3, 5] and values.shape == (4, 3)


def test_inheritance_through_an_observation():
    q = gn.QLearner(greedy())
    q.add_state(2)
    q.set_q_values(2, [1.0, -2.0, 3.0])
    assert q.act(gn.StateObservation(state=7, is_new=True, inherit_from=2)) == 2
    assert q.q_values(7).tolist() == [1.0, -2.0, 3.0]
    with pytest.raises(IndexError):
        q.add_state(8, inherit_from=99)


def test_misuse_raises():
    q = gn.QLearner(greedy())
    q.add_state(0)
    with pytest.raises(RuntimeError, match="act first"):
        q.observe_reward(-1.0)
    with pytest.raises(ValueError, match="already"):
        q.add_state(0)
    with pytest.raises(ValueError, match="n_actions"):
        q.set_q_values(0, [1.0, 2.0])
    with pytest.raises(ValueError, match="finite"):
        q.set_q_values(0, [1.0, math.inf, 2.0])
    q.act(0)
    with pytest.raises(ValueError, match="finite"):
        q.observe_reward(math.nan)


def test_checkpoint_continues_identically():
    q = gn.QLearner(gn.QLearnerParams(epsilon=0.3, reward_mode=gn.RewardMode.semi_markov), seed=9)
    for k in range(50):
        s = (k * 7) % 11
        if s not in q:
            q.add_state(s)
        q.act(s)
        q.observe_reward(-1.0)
    copies = [gn.QLearner.from_bytes(q.to_bytes()), pickle.loads(pickle.dumps(q))]

    def carry_on(learner: gn.QLearner) -> list[int]:
        out = []
        for k in range(50, 150):
            out.append(learner.act((k * 7) % 11))
            learner.observe_reward(-1.0 if k % 3 else 2.0)
        return out

    expected = carry_on(q)
    for copy in copies:
        assert copy.seed == 9 and copy.params == q.params
        assert carry_on(copy) == expected
        assert copy.q_table()[1].tolist() == q.q_table()[1].tolist()
    with pytest.raises(RuntimeError, match="QLEARNER"):
        gn.QLearner.from_bytes(b"\x00" * 40)


# ---- the planning level alone: grid states learn a small corridor ---------------------------


class Corridor:
    """A 0.5 m wide, 3 m long corridor along +x. Actions as the robot's: 0 turn left, 1 turn
    right (90 degrees), 2 forward 0.5 m. -1 per action, -100 on leaving the corridor, +100 at
    the far end. Starts at the closed end facing a random one of the four headings."""

    def __init__(self, rng: np.random.Generator):
        self.rng = rng

    def reset(self) -> gn.Pose2D:
        self.pose = gn.Pose2D(0.25, 0.25, float(self.rng.integers(4)) * math.pi / 2)
        return self.pose

    def step(self, action: int) -> tuple[float, bool, bool]:
        p = self.pose
        if action == 2:
            p = gn.Pose2D(p.x + 0.5 * math.cos(p.theta), p.y + 0.5 * math.sin(p.theta), p.theta)
        else:
            turn = math.pi / 2 if action == 0 else -math.pi / 2
            p = gn.Pose2D(p.x, p.y, math.remainder(p.theta + turn, 2 * math.pi))
        self.pose = p
        if not (0.0 < p.x and 0.0 < p.y < 0.5):
            return -100.0, True, False
        if p.x > 2.75:
            return 100.0, True, True
        return -1.0, False, False


def test_grid_states_learn_the_corridor():
    rng = np.random.default_rng(0)
    world = Corridor(rng)
    space = gn.make_state_space(gn.StateSpaceParams(kind=gn.StateSpaceKind.grid))
    learner = gn.QLearner(gn.QLearnerParams(), seed=0)  # the paper's lr, gamma, epsilon
    successes = []
    for _episode in range(120):
        pose = world.reset()
        reached = False
        for _step in range(60):
            action = learner.act(space.identify(-1, pose))
            reward, done, reached = world.step(action)
            learner.observe_reward(reward)
            pose = world.pose
            if done:
                learner.end_episode(terminal=True)
                break
        else:  # time-out: bootstrap from where the robot stands
            obs = space.identify(-1, pose)
            if obs.is_new:
                learner.add_state(obs.state, obs.inherit_from)
            learner.end_episode(terminal=False, next_state=obs.state)
        successes.append(reached)
    first, last = np.mean(successes[:30]), np.mean(successes[-30:])
    assert last >= 0.8 and last > first


def test_rewards_and_values_beyond_the_limit_are_refused():
    # Regression: three observe_reward(1e308) made a Q-value inf; n_actions=10**9 was taken.
    q = gn.QLearner(gn.QLearnerParams(epsilon=0.0), 1)
    q.add_state(0)
    q.act(0)
    for _ in range(3):
        with pytest.raises(ValueError, match=r"\|reward\| <= 1e\+100 .*got 1e\+308"):
            q.observe_reward(1e308)
    q.observe_reward(-1e100)
    q.end_episode(True)
    assert all(math.isfinite(v) for v in q.q_values(0))
    with pytest.raises(ValueError, match="n_actions must be in \\[1, 1024\\]"):
        gn.QLearnerParams(n_actions=10**9)
    with pytest.raises(ValueError, match="value 1 = 1e\\+200"):
        q.set_q_values(0, [0.0, 1e200, 0.0])


def test_a_random_action_skips_an_action_known_to_end_in_a_wall():
    """random_action_margin (docs/design.md §5.2): once forward has ended in a wall here it is
    0.9 * -100 = -90, far below the turns; with a margin of 50 the random draws keep to the
    turns, without it a third go forward, and so do they with the margin when the -90 was
    never tried here (set, as an inherited value is). Kept by a checkpoint; refused out of range
    by name; a config key."""

    def forward_share(margin: float, tried: bool) -> float:
        q = gn.QLearner(gn.QLearnerParams(epsilon=1.0, random_action_margin=margin), 3)
        q.add_state(0)
        if tried:
            q.set_q_values(0, [-10.0, -12.0, 0.0])
            while q.act(0) != 2:
                q.reset_episode()
            q.observe_reward(-100.0)
            q.end_episode(terminal=True)
            assert q.q_values(0)[2] == pytest.approx(-90.0)
        else:
            q.set_q_values(0, [-10.0, -12.0, -90.0])
        q = gn.QLearner.from_bytes(q.to_bytes())
        assert q.params.random_action_margin == margin
        actions = []
        for _ in range(3000):
            actions.append(q.act(0))
            q.reset_episode()
        return float(np.mean(np.asarray(actions) == 2))

    assert forward_share(50.0, tried=True) == 0.0
    assert abs(forward_share(0.0, tried=True) - 1 / 3) < 0.03
    assert abs(forward_share(50.0, tried=False) - 1 / 3) < 0.03
    with pytest.raises(ValueError, match=r"QLearnerParams\.random_action_margin must be in \[0,"):
        gn.QLearnerParams(random_action_margin=-1.0)
    with pytest.raises(gn.ConfigError, match=r"q_learning\.random_action_margin"):
        gn.Config().set("q_learning.random_action_margin", float("nan"))
    cfg = gn.Config().override("q_learning.random_action_margin=50")
    assert gn.Config.from_toml(cfg.to_toml()) == cfg
    # off in the struct and the paper's reading; 50 in the default preset (docs/design.md §5.2)
    assert gn.QLearnerParams().random_action_margin == 0.0
    assert gn.Config.preset("paper").q_learning.random_action_margin == 0.0
    assert gn.Config().q_learning.random_action_margin == 50.0
