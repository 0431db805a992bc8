"""gtsom-nav sweep: the options, run-folder names, sweep.csv, the backends, restarts and the
statistics. Runs are short (a few episodes, ground-truth localization where the mapper is
not what is tested)."""

from __future__ import annotations

import csv
import json
import re
import warnings
from collections.abc import Iterator, Sequence
from pathlib import Path

import numpy as np
import pytest

from conftest import GROUND_TRUTH, small_config
from gtsom_nav.analysis.stats import (
    bootstrap_band,
    censored,
    interquartile_mean,
    median_with_ci,
    stratified_bootstrap_ci,
)
from gtsom_nav.cli import main
from gtsom_nav.config import ConfigError
from gtsom_nav.experiments.backends import Backend, LocalBackend, RunOutcome, RunTask
from gtsom_nav.experiments.plan import SweepError, parse_grid, parse_seeds, plan_sweep, run_status
from gtsom_nav.experiments.run import run_experiment
from gtsom_nav.experiments.sweep import SWEEP_CSV, run_sweep
from gtsom_nav.io.run_folder import EPISODE_COLUMNS, EPISODES_FILE

ROOM = "#######\n#S...G#\n#######\n"


def files_and_mtimes(folder: Path) -> dict[str, int]:
    return {
        str(p.relative_to(folder)): p.stat().st_mtime_ns for p in folder.rglob("*") if p.is_file()
    }


class NoWork(Backend):
    """A backend that fails the test if it is given any run."""

    name = "no-work"

    @property
    def workers(self) -> int:
        return 1

    def run(self, tasks: Sequence[RunTask]) -> Iterator[RunOutcome]:
        raise AssertionError(f"the sweep asked for work: {[t.name for t in tasks]}")


class Interrupt(Exception):
    """Stands for a Ctrl-C in the middle of a run."""


# ---- options --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "seeds"),
    [
        ("0-19", list(range(20))),
        ("0,3,7", [0, 3, 7]),
        ("0-4,10", [0, 1, 2, 3, 4, 10]),
        (" 5 ", [5]),
        ("7-7", [7]),
        ("10,2-3", [10, 2, 3]),  # the order given
    ],
)
def test_seeds_take_ranges_and_lists(text, seeds):
    assert parse_seeds(text) == seeds


@pytest.mark.parametrize(
    ("text", "why"),
    [
        ("", "empty"),
        ("a", "neither a seed nor a range"),
        ("-1", "neither a seed nor a range"),
        ("1,,2", "neither a seed nor a range"),
        ("1-2-3", "neither a seed nor a range"),
        ("0.5", "neither a seed nor a range"),
        ("5-2", "runs backwards"),
        ("0-3,2", "seed 2 is given twice"),
    ],
)
def test_bad_seeds_are_refused_naming_the_option(text, why):
    with pytest.raises(SweepError, match=rf"^--seeds: .*{why}"):
        parse_seeds(text)


def test_grid_option_is_a_key_and_its_values():
    assert parse_grid("gtsom.a_T=0.8,0.85") == ("gtsom.a_T", ["0.8", "0.85"])
    assert parse_grid(" mapper.mode = ground_truth , scan_to_map ") == (
        "mapper.mode",
        ["ground_truth", "scan_to_map"],
    )
    for bad in ("gtsom.a_T", "=1,2", "gtsom.a_T=", "gtsom.a_T=1,,2", "gtsom.a_T=1,1"):
        with pytest.raises(SweepError, match=r"^--grid"):
            parse_grid(bad)


# ---- the plan and the run folders' names ------------------------------------------------------


def test_run_folders_are_named_from_settings_and_seed(tmp_path):
    grid = [("gtsom.a_T", ["0.8", "0.85"]), ("mapper.mode", ["ground_truth"])]
    runs = plan_sweep(
        small_config(4, GROUND_TRUTH),
        tmp_path,
        mazes=["cross", "corridor"],
        seeds=[0, 12],
        grid=grid,
    )
    assert len(runs) == 2 * 2 * 2
    assert runs[0].name == "cross__gtsom.activity_threshold=0.8__mapper.mode=ground_truth__seed=000"
    assert runs[-1].name == (
        "corridor__gtsom.activity_threshold=0.85__mapper.mode=ground_truth__seed=012"
    )
    assert all(r.out_dir == tmp_path.resolve() / "runs" / r.name for r in runs)
    assert len({r.name for r in runs}) == len(runs)
    # Each run's config says what its name says.
    for r in runs:
        assert r.config.run.seed == r.seed and r.config.run.maze == r.maze
        assert f"{r.config.get('gtsom.a_T')!r}" in r.name

    # Stable: the alias or the field's name, another spelling of a value, another order of
    # the --grid options give the same folders.
    again = plan_sweep(
        small_config(4, GROUND_TRUTH),
        tmp_path,
        mazes=["cross", "corridor"],
        seeds=[0, 12],
        grid=[("mapper.mode", ["ground_truth"]), ("gtsom.activity_threshold", ["0.80", "8.5e-1"])],
    )
    assert sorted(r.name for r in again) == sorted(r.name for r in runs)


def test_run_folder_names_are_filesystem_safe(tmp_path):
    maze_file = tmp_path / "my maze (v2).txt"
    maze_file.write_text(ROOM)
    other = tmp_path / "other" / "my maze (v2).txt"
    other.parent.mkdir()
    other.write_text(ROOM)
    runs = plan_sweep(
        small_config(4, GROUND_TRUTH), tmp_path, mazes=[str(maze_file), str(other)], seeds=[3]
    )
    names = [r.name for r in runs]
    assert all(re.fullmatch(r"[A-Za-z0-9._+=-]+", n) for n in names), names
    assert names[0].startswith("my_maze__v2_-") and names[0].endswith("__seed=003")
    assert names[0] != names[1]  # same file name, different files


def test_bad_grid_keys_values_and_mazes_are_refused_naming_them(tmp_path):
    with pytest.raises(ConfigError, match=r"gtsom\.no_such_key: unknown key") as e:
        plan_sweep(small_config(4, GROUND_TRUTH), tmp_path, grid=[("gtsom.no_such_key", ["1"])])
    assert e.value.key == "gtsom.no_such_key"
    with pytest.raises(ConfigError, match=r"gtsom\.a_T: expected a number, got 'high'"):
        plan_sweep(small_config(4, GROUND_TRUTH), tmp_path, grid=[("gtsom.a_T", ["0.8", "high"])])
    with pytest.raises(ConfigError, match=r"mapper\.mode: expected one of"):
        plan_sweep(small_config(4, GROUND_TRUTH), tmp_path, grid=[("mapper.mode", ["telepathy"])])
    with pytest.raises(SweepError, match=r"--grid run\.seed: the sweep sets it; use --seeds"):
        plan_sweep(small_config(4, GROUND_TRUTH), tmp_path, grid=[("run.seed", ["1", "2"])])
    with pytest.raises(SweepError, match=r"--grid gtsom\.activity_threshold: .*given twice"):
        plan_sweep(
            small_config(4, GROUND_TRUTH),
            tmp_path,
            grid=[("gtsom.a_T", ["0.8"]), ("gtsom.activity_threshold", ["0.9"])],
        )
    with pytest.raises(SweepError, match=r"--grid: two combinations give the same run"):
        plan_sweep(small_config(4, GROUND_TRUTH), tmp_path, grid=[("gtsom.a_T", ["0.8", "0.80"])])
    with pytest.raises(ValueError, match=r"maze 'atlantis'"):
        plan_sweep(small_config(4, GROUND_TRUTH), tmp_path, mazes=["cross", "atlantis"])
    with pytest.raises(SweepError, match=r"--maze: 'cross' is given twice"):
        plan_sweep(small_config(4, GROUND_TRUTH), tmp_path, mazes=["cross", "cross"])


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (["--seeds", "3-1"], r"--seeds: range '3-1' runs backwards"),
        (["--seeds", "x"], r"--seeds: 'x'"),
        (["--grid", "gtsom.no_such_key=1,2"], r"gtsom\.no_such_key: unknown key"),
        (["--grid", "gtsom.a_T=0.8,high"], r"gtsom\.a_T: expected a number"),
        (["--grid", "gtsom.a_T"], r"--grid: expected KEY=V1,V2"),
        (["--set", "q_learning.nope=1"], r"q_learning\.nope: unknown key"),
        (["--maze", "atlantis"], r"maze 'atlantis'"),
        (["--address", "auto"], r"--address: for the ray backend only"),
        (["--preset", "paper", "--config", "x.toml"], r"--config or --preset"),
    ],
)
def test_command_refuses_bad_options_before_anything_runs(tmp_path, capsys, options, message):
    out = tmp_path / "sweep"
    assert main(["sweep", "--maze", "corridor", "--out", str(out), "--quiet", *options]) == 2
    err = capsys.readouterr().err
    assert err.startswith("gtsom-nav sweep: error: ")
    assert re.search(message, err), err
    assert not out.exists()  # nothing ran, nothing was written


def test_command_line_parse_errors_name_the_option(capsys):
    for options, message in [
        (["--workers", "0"], "--workers: must be >= 1"),
        (["--backend", "slurm"], "--backend: invalid choice"),
        (["--checkpoint-every", "0"], "--checkpoint-every: must be >= 1"),
    ]:
        with pytest.raises(SystemExit) as exc:
            main(["sweep", *options])
        assert exc.value.code == 2
        assert message in capsys.readouterr().err


def test_a_folder_holding_another_config_is_refused_before_anything_runs(tmp_path):
    (run,) = plan_sweep(small_config(4, GROUND_TRUTH), tmp_path, mazes=["corridor"], seeds=[0])
    run.out_dir.mkdir(parents=True)
    small_config(4, GROUND_TRUTH).apply(["run.maze=corridor", "run.seed=0", "gtsom.a_T=0.5"]).save(
        run.out_dir / "config.toml"
    )
    with pytest.raises(
        SweepError,
        match=r"holds a run of another config \(gtsom\."
        r"activity_threshold = 0\.5 \(this sweep: 0\.\d+\)\)",
    ):
        run_status(run)
    with pytest.raises(SweepError, match="another config"):
        run_sweep(
            small_config(4, GROUND_TRUTH), tmp_path, mazes=["corridor"], seeds=[0], backend=NoWork()
        )


# ---- statistics -------------------------------------------------------------------------------


def test_interquartile_mean_by_hand():
    assert interquartile_mean([1, 2, 3, 4, 5, 6, 7, 8]) == 4.5  # mean of 3, 4, 5, 6
    assert interquartile_mean([8, 1, 7, 2, 6, 3, 5, 4]) == 4.5  # order does not matter
    assert interquartile_mean([0, 0, 1, 1]) == 0.5  # cut 1 each end: mean of 0, 1
    assert interquartile_mean([0, 10, 100]) == pytest.approx(110 / 3)  # n=3: nothing cut
    assert interquartile_mean([0, 0, 0, 0, 100]) == 0.0  # cut 1: the outlier goes
    assert interquartile_mean([2.0]) == 2.0
    np.testing.assert_allclose(interquartile_mean([[1, 2, 3, 4], [4, 4, 4, 40]]), [2.5, 4.0])
    with pytest.raises(ValueError):
        interquartile_mean([])


def test_stratified_bootstrap_by_hand():
    # Constant strata: every resample is the data itself.
    assert stratified_bootstrap_ci([[0.3, 0.3]]) == (0.3, 0.3)
    # Stratified: each resample keeps three values of each stratum, so the pooled sample is
    # always [1, 1, 1, 0, 0, 0], whose IQM is 0.5 (sorted 0 0 0 1 1 1, cut one at each end).
    assert stratified_bootstrap_ci([[1, 1, 1], [0, 0, 0]]) == (0.5, 0.5)
    # Pooled into one stratum the same values resample anywhere in [0, 1].
    low, high = stratified_bootstrap_ci([[1, 1, 1, 0, 0, 0]])
    assert low < 0.5 < high
    # Two values, the mean: a resample's mean is 0, 0.5 or 1 with chances 1/4, 1/2, 1/4, so
    # the 2.5% and 97.5% percentiles are 0 and 1.
    assert stratified_bootstrap_ci([[0, 1]], np.mean) == (0.0, 1.0)
    # Seeded: the same call gives the same interval.
    data = [[0.1, 0.5, 0.9, 0.4, 0.7]]
    assert stratified_bootstrap_ci(data, seed=3) == stratified_bootstrap_ci(data, seed=3)
    with pytest.raises(ValueError):
        stratified_bootstrap_ci([[1.0], []])


def test_censored_median_with_ci_by_hand():
    # never (None) counts as the budget + 1: the median of 3, 7, 151 is 7
    values = censored([3, None, 7], 151)
    assert values == [3.0, 151.0, 7.0]
    assert median_with_ci([values])[0] == 7.0
    # constant strata: the interval is the value; the median pools the strata (1 2 | 4 4 4: 4)
    assert median_with_ci([[5, 5]]) == (5.0, 5.0, 5.0)
    m, low, high = median_with_ci([[1, 2], [4, 4, 4]])
    assert m == 4.0 and low <= m <= high
    with pytest.raises(ValueError):
        median_with_ci([[]])


def test_bootstrap_band_by_hand():
    same = np.array([[1.0, 2.0, 3.0]] * 4)
    mean, low, high = bootstrap_band(same)
    np.testing.assert_array_equal(mean, [1, 2, 3])
    np.testing.assert_array_equal(low, [1, 2, 3])
    np.testing.assert_array_equal(high, [1, 2, 3])
    # Two seeds, 0 and 1 everywhere: a resample's mean is 0, 0.5 or 1 at every episode.
    mean, low, high = bootstrap_band([[0.0, 0.0], [1.0, 1.0]])
    np.testing.assert_array_equal(mean, [0.5, 0.5])
    np.testing.assert_array_equal(low, [0.0, 0.0])
    np.testing.assert_array_equal(high, [1.0, 1.0])


# ---- running ------------------------------------------------------------------------------------


def read_csv(path: Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def test_sweep_csv_holds_every_episode_of_every_run(tmp_path):
    result = run_sweep(
        small_config(3, GROUND_TRUTH),
        tmp_path,
        mazes=["corridor", "cross"],
        seeds="0-1",
        grid=[("q_learning.epsilon", ["0.05", "0.2"])],
        workers=2,
        figures=False,
    )
    assert len(result.runs) == 2 * 2 * 2 and len(result.started) == 8
    rows = read_csv(tmp_path / SWEEP_CSV)
    assert list(rows[0]) == [
        "run",
        "variant",
        "maze",
        "seed",
        "q_learning.epsilon",
        *EPISODE_COLUMNS,
    ]
    assert len(rows) == 8 * 3  # runs x episodes
    for run in result.runs:
        mine = [r for r in rows if r["run"] == run.name]
        assert [r["episode"] for r in mine] == ["1", "2", "3"]
        assert {(r["maze"], r["seed"], r["q_learning.epsilon"]) for r in mine} == {
            (run.maze, str(run.seed), dict(run.settings)["q_learning.epsilon"])
        }
        episodes = read_csv(run.out_dir / EPISODES_FILE)
        assert [{c: r[c] for c in EPISODE_COLUMNS} for r in mine] == episodes
    assert {r["q_learning.epsilon"] for r in rows} == {"0.05", "0.2"}
    # The summary: one row per variant, then one per epsilon over both mazes.
    summary = json.loads((tmp_path / "sweep_summary.json").read_text())["variants"]
    assert [s["maze"] for s in summary] == ["corridor", "corridor", "cross", "cross", "all", "all"]
    assert all(s["runs"] == 2 for s in summary[:4]) and all(s["runs"] == 4 for s in summary[4:])
    assert len(read_csv(tmp_path / "sweep_summary.csv")) == 6


@pytest.mark.slow
def test_summary_and_figures_from_the_episodes(tmp_path):
    result = run_sweep(
        small_config(6, GROUND_TRUTH), tmp_path, mazes=["corridor"], seeds="0-3", workers=2
    )
    (row,) = result.summary
    successes, firsts = [], []
    for run in result.runs:
        outcomes = [r["outcome"] for r in read_csv(run.out_dir / EPISODES_FILE)]
        successes.append(outcomes.count("goal") / len(outcomes))  # 6 < 50: every episode
        firsts.append(outcomes.index("goal") + 1 if "goal" in outcomes else None)
    assert row["success_last_50_iqm"] == pytest.approx(interquartile_mean(successes))
    assert row["success_last_50_ci_low"] <= row["success_last_50_iqm"]
    assert row["success_last_50_iqm"] <= row["success_last_50_ci_high"]
    reached = [f for f in firsts if f is not None]
    assert row["runs_reaching_goal"] == len(reached)
    assert row["first_goal_median"] == (float(np.median(reached)) if reached else None)
    # Every run counts in first_goal_median_all: a run without a goal as episodes + 1 = 7.
    assert row["first_goal_median_all"] == float(np.median([f or 7 for f in firsts]))
    assert row["first_goal_all_ci_low"] <= row["first_goal_median_all"]
    assert row["first_goal_median_all"] <= row["first_goal_all_ci_high"]
    # Area under the reward curve: each run's mean episode reward, IQM over runs.
    aucs = [
        float(np.mean([float(r["total_reward"]) for r in read_csv(run.out_dir / EPISODES_FILE)]))
        for run in result.runs
    ]
    assert row["reward_auc_iqm"] == pytest.approx(interquartile_mean(aucs))
    assert row["reward_auc_mean"] == pytest.approx(np.mean(aucs))
    assert row["reward_auc_ci_low"] <= row["reward_auc_iqm"] <= row["reward_auc_ci_high"]
    for name in ("learning_curves.png", "first_goal.png", "final_performance.png"):
        assert (tmp_path / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in result.figures] == [
        "learning_curves.png",
        "first_goal.png",
        "final_performance.png",
    ]


def test_local_pool_equals_the_runs_one_after_another(tmp_path):
    config = small_config(5, GROUND_TRUTH)
    result = run_sweep(
        config,
        tmp_path / "pool",
        mazes=["cross"],
        seeds="0-3",
        backend=LocalBackend(workers=2),
        figures=False,
    )
    for run in result.runs:
        alone = run_experiment(
            config.copy().set("run.seed", run.seed),
            tmp_path / run.name,
            maze="cross",
            figures=False,
        )
        assert (alone.out_dir / EPISODES_FILE).read_bytes() == (
            run.out_dir / EPISODES_FILE
        ).read_bytes()
    # Different seeds really are different runs (the comparison above means something).
    csvs = {(r.out_dir / EPISODES_FILE).read_bytes() for r in result.runs}
    assert len(csvs) == len(result.runs)


def test_restart_skips_complete_runs(tmp_path):
    options = dict(mazes=["corridor"], seeds="0-2", figures=False)
    first = run_sweep(small_config(3, GROUND_TRUTH), tmp_path, workers=2, **options)
    assert len(first.started) == 3
    before = files_and_mtimes(tmp_path / "runs")
    table = (tmp_path / SWEEP_CSV).read_bytes()
    again = run_sweep(small_config(3, GROUND_TRUTH), tmp_path, backend=NoWork(), **options)
    assert again.skipped == [r.name for r in first.runs]
    assert again.started == [] and again.resumed == []
    assert files_and_mtimes(tmp_path / "runs") == before
    assert (tmp_path / SWEEP_CSV).read_bytes() == table


def test_restart_resumes_a_half_done_run_to_the_same_result(tmp_path):
    config = small_config(6, GROUND_TRUTH)
    runs = plan_sweep(config, tmp_path / "sweep", mazes=["cross"], seeds=[0, 1])
    half = runs[1]

    def stop_after_three(done, total, row):
        if done == 3:
            raise Interrupt

    with pytest.raises(Interrupt):  # as a Ctrl-C after the third episode's checkpoint
        run_experiment(
            half.config, half.out_dir, maze="cross", progress=stop_after_three, figures=False
        )
    assert len(read_csv(half.out_dir / EPISODES_FILE)) == 3
    assert run_status(half) == "partial"

    result = run_sweep(
        config, tmp_path / "sweep", mazes=["cross"], seeds=[0, 1], workers=2, figures=False
    )
    assert result.resumed == [half.name] and result.started == [runs[0].name]
    assert run_status(half) == "complete"
    never_stopped = run_experiment(half.config, tmp_path / "alone", maze="cross", figures=False)
    assert (half.out_dir / EPISODES_FILE).read_bytes() == (
        never_stopped.out_dir / EPISODES_FILE
    ).read_bytes()


def test_a_failed_run_is_reported_and_the_others_kept(tmp_path):
    # A maze file that disappears after the plan was checked: its run fails in the worker.
    room = tmp_path / "room.txt"
    room.write_text(ROOM)
    runs = plan_sweep(
        small_config(2, GROUND_TRUTH), tmp_path / "sweep", mazes=["corridor", str(room)], seeds=[0]
    )
    room.unlink()
    tasks = [RunTask(r.name, r.config, str(r.out_dir)) for r in runs]
    outcomes = {o.name: o for o in LocalBackend(workers=2).run(tasks)}
    assert outcomes[runs[0].name].ok and outcomes[runs[0].name].summary["episodes"] == 2
    assert not outcomes[runs[1].name].ok
    assert "room.txt" in outcomes[runs[1].name].error


@pytest.mark.slow
def test_the_command_writes_ordinary_run_folders(tmp_path, capsys):
    out = tmp_path / "sweep"
    assert (
        main(
            [
                "sweep",
                "--maze",
                "corridor",
                "--seeds",
                "0,1",
                "--episodes",
                "2",
                "--grid",
                "q_learning.epsilon=0.1,0.3",
                "--set",
                "mapper.mode=ground_truth",
                "--workers",
                "2",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    captured = capsys.readouterr()
    assert "sweep: 4 runs" in captured.err and "[4/4]" in captured.err
    assert "success(last 50) IQM" in captured.out
    run_dir = out / "runs" / "corridor__q_learning.epsilon=0.1__seed=001"
    assert len(read_csv(run_dir / EPISODES_FILE)) == 2
    # An ordinary run folder: render its next episode, resume it (complete: nothing to do).
    gif = tmp_path / "episode.gif"
    assert main(["render", "--run", str(run_dir), "--out", str(gif)]) == 0
    assert gif.read_bytes()[:4] == b"GIF8"
    assert main(["run", "--resume", str(run_dir), "--quiet"]) == 0
    assert len(read_csv(run_dir / EPISODES_FILE)) == 2


# ---- Ray --------------------------------------------------------------------------------


@pytest.fixture(scope="session")
def ray_instance():
    """One local Ray instance for every test that needs it (starting one takes seconds)."""
    ray = pytest.importorskip("ray")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # Ray's own start-up deprecation notices
        ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield ray
    ray.shutdown()


def test_ray_backend_gives_the_same_sweep_csv_as_local(tmp_path, ray_instance):
    from gtsom_nav.experiments.backends import RayBackend

    options = dict(
        mazes=["corridor", "cross"],
        seeds="0-2",
        figures=False,
        grid=[("q_learning.epsilon", ["0.1", "0.3"])],
    )
    local = run_sweep(
        small_config(4, GROUND_TRUTH), tmp_path / "local", backend="local", workers=2, **options
    )
    with RayBackend() as backend:
        assert backend.workers == 2
        remote = run_sweep(
            small_config(4, GROUND_TRUTH), tmp_path / "ray", backend=backend, **options
        )
    assert ray_instance.is_initialized()  # the shared instance stays up
    assert (tmp_path / "local" / SWEEP_CSV).read_bytes() == (
        tmp_path / "ray" / SWEEP_CSV
    ).read_bytes()
    assert [r.name for r in remote.runs] == [r.name for r in local.runs]
    assert len(remote.started) == 12


def test_summary_has_reward_auc_and_greedy_success_from_evaluation_csv(tmp_path):
    from gtsom_nav.io.run_folder import EVALUATION_FILE, read_evaluation

    config = small_config(6, GROUND_TRUTH).apply(["run.eval_every=2"])
    result = run_sweep(config, tmp_path, mazes=["corridor"], seeds="0-3", workers=1, figures=False)
    (row,) = result.summary
    aucs, finals, lasts = [], [], []
    for run in result.runs:
        rewards = [float(r["total_reward"]) for r in read_csv(run.out_dir / EPISODES_FILE)]
        aucs.append(np.mean(rewards))
        rows = read_evaluation(run.out_dir / EVALUATION_FILE)
        rates = [
            np.mean([r["outcome"] == "goal" for r in rows if r["after_episode"] == k])
            for k in (2, 4, 6)
        ]
        finals.append(rates[-1])
        lasts.append(np.mean(rates))
    assert row["reward_auc_iqm"] == pytest.approx(interquartile_mean(aucs))
    assert row["reward_auc_ci_low"] <= row["reward_auc_iqm"] <= row["reward_auc_ci_high"]
    assert row["greedy_success_final_iqm"] == pytest.approx(interquartile_mean(finals))
    assert row["greedy_success_last_3_mean"] == pytest.approx(np.mean(lasts))
    # The greedy route: the median of the runs' own ratios (summary.json), over those with one.
    routes = [
        json.loads((run.out_dir / "summary.json").read_text())["greedy_route_ratio_final"]
        for run in result.runs
    ]
    given = [r for r in routes if r is not None]
    assert given and all(r >= 1.0 for r in given)  # no route beats the fewest actions
    assert row["greedy_route_ratio_median"] == pytest.approx(np.median(given))
    assert row["runs_with_greedy_route"] == len(given)
    # The learnt route likewise: the median of the runs' route_ratio_last_50.
    learnt = [
        json.loads((run.out_dir / "summary.json").read_text())["route_ratio_last_50"]
        for run in result.runs
    ]
    known = [r for r in learnt if r is not None]
    assert known and all(r >= 1.0 for r in known)
    assert row["route_ratio_median"] == pytest.approx(np.median(known))
    assert row["runs_with_route"] == len(known)
    # Without evaluation.csv there are no greedy columns.
    plain = run_sweep(
        small_config(2, GROUND_TRUTH).apply(["run.eval_every=0"]),
        tmp_path / "plain",
        mazes=["corridor"],
        seeds="0",
        workers=1,
        figures=False,
    )
    assert "greedy_success_final_iqm" not in plain.summary[0]
    assert "greedy_route_ratio_median" not in plain.summary[0]
    # The learnt route needs no evaluations: the run's own, where it gives one.
    own = json.loads((plain.runs[0].out_dir / "summary.json").read_text())
    assert plain.summary[0].get("route_ratio_median") == own["route_ratio_last_50"]
    assert "reward_auc_iqm" in plain.summary[0]
