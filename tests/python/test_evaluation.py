"""Greedy evaluation episodes, kept apart from learning (gtsom_nav.evaluate, evaluation.csv)."""

from __future__ import annotations

import pytest

import gtsom_nav
from conftest import small_config
from gtsom_nav import Config, ConfigError
from gtsom_nav.analysis.runs import summarize_evaluation
from gtsom_nav.experiments.run import agent_params, run_experiment
from gtsom_nav.io.mazes import load_maze
from gtsom_nav.io.run_folder import EVALUATION_COLUMNS, read_evaluation

#: The runs of these tests: seed 4, episodes of at most 80 steps.
SHORT = ("run.seed=4", "world.max_steps=80")


def one_state_agent(maze: str) -> tuple[gtsom_nav.Agent, int]:
    """An agent whose whole maze is one state (one grid cell, one heading bin): a hand-set
    Q-table of that state is a constant action. Returns the agent and the state."""
    config = Config.preset("grid")
    for key, value in [
        ("state_space.cell_size", 100.0),
        ("state_space.heading_bins", 1),
        ("state_space.origin_x", -50.0),
        ("state_space.origin_y", -50.0),
        ("mapper.mode", "ground_truth"),
        ("world.max_steps", 30),
    ]:
        config.set(key, value)
    agent = gtsom_nav.Agent(load_maze(maze), agent_params(config.validate()))
    agent.run_episode()  # creates the one state
    (state,) = agent.learner.states()
    return agent, state


def test_evaluation_does_not_perturb_learning(tmp_path):
    run_experiment(small_config(7, *SHORT, "run.eval_every=2"), tmp_path / "eval", figures=False)
    run_experiment(small_config(7, *SHORT, "run.eval_every=0"), tmp_path / "plain", figures=False)
    assert (tmp_path / "eval" / "episodes.csv").read_bytes() == (
        tmp_path / "plain" / "episodes.csv"
    ).read_bytes()
    assert not (tmp_path / "plain" / "evaluation.csv").exists()
    # The whole agent, generators included, not only its episode records, is the same (the
    # run folders' checkpoints differ in their config tag: compare agents directly).
    maze = load_maze("cross")
    a = gtsom_nav.Agent(maze, agent_params(small_config(7, *SHORT, "run.eval_every=3")))
    b = gtsom_nav.Agent(maze, agent_params(small_config(7, *SHORT, "run.eval_every=3")))
    for _ in range(3):
        a.run_episode()
        b.run_episode()
        gtsom_nav.evaluate(b)
    assert a.to_bytes() == b.to_bytes()


def test_evaluation_csv_covers_every_start_and_summary_has_greedy_success(tmp_path):
    result = run_experiment(
        small_config(7, *SHORT, "run.eval_every=3", "run.eval_episodes_per_start=2"),
        tmp_path / "run",
        figures=False,
    )
    path = tmp_path / "run" / "evaluation.csv"
    assert path.read_text().splitlines()[0] == ",".join(EVALUATION_COLUMNS)
    rows = read_evaluation(path)
    # Every 3 episodes and after the last (7): after 3, 6, 7; 3 starts x 2 each.
    assert sorted({r["after_episode"] for r in rows}) == [3, 6, 7]
    for after in (3, 6, 7):
        mine = [r for r in rows if r["after_episode"] == after]
        assert [r["eval_episode"] for r in mine] == list(range(6))
        assert [r["start_index"] for r in mine] == [0, 1, 2, 0, 1, 2]
        assert [r["noise_seed"] for r in mine] == [
            gtsom_nav.evaluation_seed(4, after, i) for i in range(6)
        ]
    assert {r["outcome"] for r in rows} <= {"goal", "collision", "timeout"}
    s = result.summary
    final = [r for r in rows if r["after_episode"] == 7]
    assert s["greedy_success_final"] == sum(r["outcome"] == "goal" for r in final) / 6
    assert s["evaluations"] == 3
    assert s == {**s, **summarize_evaluation(rows)}


def test_evaluate_is_deterministic_and_leaves_the_agent_alone():
    maze = load_maze("cross")
    params = agent_params(small_config(7, *SHORT, "run.eval_every=3"))
    agent = gtsom_nav.Agent(maze, params)
    agent.run(2)
    before = agent.to_bytes()
    ep = gtsom_nav.EvaluationParams(episodes_per_start=2, index=2)
    first = [e.to_dict() for e in gtsom_nav.evaluate(agent, ep)]
    again = [e.to_dict() for e in gtsom_nav.evaluate(agent, ep)]
    other = gtsom_nav.Agent(maze, params)
    other.run(2)
    assert first == again == [e.to_dict() for e in gtsom_nav.evaluate(other, ep)]
    assert agent.to_bytes() == before
    assert len(first) == 6
    agent.begin_episode()
    with pytest.raises(RuntimeError, match="between episodes"):
        gtsom_nav.evaluate(agent)


def test_hand_set_q_table_reaches_the_goal_or_times_out_as_predicted():
    agent, state = one_state_agent("corridor")  # start at the west end facing the east goal
    agent.set_q_values(state, [0.0, 0.0, 1.0])  # always forward
    (episode,) = gtsom_nav.evaluate(agent)
    assert episode.outcome == gtsom_nav.Outcome.goal
    assert episode.total_reward == 100.0 - (episode.steps - 1)
    agent.set_q_values(state, [2.0, 2.0, 1.0])  # left and right tied: turns in place for ever
    (episode,) = gtsom_nav.evaluate(agent)
    assert episode.outcome == gtsom_nav.Outcome.timeout
    assert (episode.steps, episode.total_reward) == (30, -30.0)
    assert list(agent.learner.q_values(state)) == [2.0, 2.0, 1.0]


def test_hand_set_forward_policy_on_the_cross_collides_from_the_side_arms():
    agent, state = one_state_agent("cross")
    agent.set_q_values(state, [0.0, 0.0, 1.0])
    outcomes = [e.outcome for e in gtsom_nav.evaluate(agent)]
    # Starts: east and west facing the centre (through it into the far wall), south facing north.
    Outcome = gtsom_nav.Outcome
    assert outcomes == [Outcome.collision, Outcome.collision, Outcome.goal]


def test_interrupted_and_resumed_run_has_the_same_evaluation_csv(tmp_path):
    config = small_config(8, *SHORT, "run.eval_every=2")
    run_experiment(config, tmp_path / "whole", figures=False)

    class Stop(Exception):
        pass

    def stop_after_five(done, total, row):
        if done == 5:
            raise Stop

    cut = tmp_path / "cut"
    with pytest.raises(Stop):
        run_experiment(config, cut, figures=False, progress=stop_after_five, checkpoint_every=3)
    # The checkpoint is at episode 3; evaluation.csv was written with it (after 2). Pretend a
    # kill came between a later evaluation.csv and its checkpoint: a row after the checkpoint.
    text = (cut / "evaluation.csv").read_text()
    assert {r["after_episode"] for r in read_evaluation(cut / "evaluation.csv")} == {2}
    (cut / "evaluation.csv").write_text(text + "4,0,0,-5.0,5,collision,0,0.0,0\n")
    run_experiment(Config(), cut, resume=True, figures=False)
    for name in ("episodes.csv", "evaluation.csv"):
        assert (cut / name).read_bytes() == (tmp_path / "whole" / name).read_bytes(), name


@pytest.mark.parametrize(
    ("assignment", "key", "message"),
    [
        ("run.eval_every=-1", "run.eval_every", ">= 0"),
        ("run.eval_every=2.5", "run.eval_every", "expected an integer"),
        ("run.eval_every=ten", "run.eval_every", "expected an integer"),
        ("run.eval_episodes_per_start=0", "run.eval_episodes_per_start", ">= 1"),
        ("run.eval_episodes_per_start=1.5", "run.eval_episodes_per_start", "expected an integer"),
    ],
)
def test_bad_evaluation_keys_are_refused_naming_the_key(assignment, key, message):
    with pytest.raises(ConfigError, match=message) as info:
        Config().override(assignment).validate()
    assert key in str(info.value)


def test_bad_evaluation_params_are_refused():
    with pytest.raises(ValueError, match="episodes_per_start"):
        gtsom_nav.EvaluationParams(episodes_per_start=0)
    with pytest.raises(ValueError, match="index"):
        gtsom_nav.EvaluationParams(index=-1)
    world = gtsom_nav.World(load_maze("cross"))
    with pytest.raises(IndexError, match="start_index"):
        world.reset_at(3)
