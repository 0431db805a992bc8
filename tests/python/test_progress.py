"""Progress lines: redrawn in place on a terminal, plain lines (a tenth of the job each, no
carriage return) anywhere else; and the wording of a run's last line."""

from __future__ import annotations

import io

from gtsom_nav.cli.commands import ProgressBar, run_line
from gtsom_nav.io.progress import Progress, plural


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_a_log_gets_a_plain_line_per_tenth_and_no_carriage_return():
    log = io.StringIO()
    bar = Progress("run", 1000, stream=log)
    for done in range(1, 1001):
        bar.update(done, "note")
    lines = log.getvalue().splitlines()
    assert "\r" not in log.getvalue() and "\x1b" not in log.getvalue()
    assert lines == [f"run {100 * k}/1000  note" for k in range(1, 11)]


def test_a_terminal_gets_one_line_redrawn_and_ended():
    out = Terminal()
    bar = Progress("run", 3, stream=out, width=3, min_interval=0.0)
    for done in (1, 2, 3):
        bar.update(done)
    assert out.getvalue() == "\rrun [#..] 1/3\x1b[K\rrun [##.] 2/3\x1b[K\rrun [###] 3/3\x1b[K\n"


def test_a_job_stopped_early_leaves_a_fresh_line():
    out = Terminal()
    bar = Progress("run", 10, stream=out, min_interval=0.0)
    bar.update(3)
    bar.close()
    assert out.getvalue().endswith("3/10\x1b[K\n")


def test_the_run_progress_bar_writes_plain_lines_into_a_log():
    log = io.StringIO()
    bar = ProgressBar(log)
    for done in range(1, 13):
        bar(done, 12, {"total_reward": -100.0 if done < 6 else 80.0, "outcome": "goal"})
    text = log.getvalue()
    assert "\r" not in text and text.count("\n") == 10
    assert text.splitlines()[-1].startswith("episode 12/12") and "success(last 12) 100%" in text


def summary(**kw):
    s = {
        "episodes": 12,
        "maze": "cross",
        "seed": 0,
        "first_goal_episode": None,
        "success_rate_last_50": 0.0,
        "final_units": 1,
        "final_groups": 1,
        "final_states": 2,
        "wall_time_s": 0.5,
        "steps_per_second": 100.0,
    }
    s.update(kw)
    return s


def test_the_run_line_says_never_reached_counts_in_the_singular_and_names_short_windows():
    line = run_line("runs/x", summary())
    assert "the goal never reached" in line and "at episode never" not in line
    assert "1 unit, 1 group, 2 states" in line and "1 groups" not in line
    assert "success over the last 12 episodes: 0%" in line
    line = run_line("runs/x", summary(episodes=150, first_goal_episode=7, final_groups=5))
    assert "first goal at episode 7" in line and "5 groups" in line
    assert "success over the last 50 episodes" in line


def test_plural():
    assert (plural(1, "group"), plural(0, "group"), plural(2, "ray")) == (
        "1 group",
        "0 groups",
        "2 rays",
    )
