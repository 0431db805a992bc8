"""What ``import gtsom_nav`` and a run load: no pyplot, no numpy or Gymnasium at import (the
env is registered when Gymnasium is imported), figures drawn without pyplot. Behaviour only:
the timings are tools/bench/bench_cold_start.py's."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from gtsom_nav.cli import QUICK_EXIT_COMMANDS, build_parser
from gtsom_nav.io.run_folder import read_episodes


def modules_after(code: str) -> dict:
    """Run ``code`` in a fresh interpreter; it prints a JSON value, returned."""
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout
    return json.loads(out.strip().splitlines()[-1])


def test_import_gtsom_nav_loads_no_pyplot_numpy_or_gymnasium():
    loaded = modules_after(
        "import json, sys, gtsom_nav\n"
        "heavy = ('matplotlib', 'matplotlib.pyplot', 'numpy', 'gymnasium', 'yaml', 'PIL')\n"
        "print(json.dumps([m for m in heavy if m in sys.modules]))\n"
    )
    assert loaded == []


def test_the_env_is_registered_when_gymnasium_is_imported_after_gtsom_nav():
    result = modules_after(
        "import json, sys, gtsom_nav\n"
        "before = 'gymnasium' in sys.modules\n"
        "import gymnasium\n"
        "env = gymnasium.make('gtsom_nav/Maze-v0')\n"
        "obs, _ = env.reset(seed=0)\n"
        "hooks = [type(f).__name__ for f in sys.meta_path if 'Register' in type(f).__name__]\n"
        "print(json.dumps([before, 'gtsom_nav/Maze-v0' in gymnasium.registry, len(obs), hooks]))\n"
    )
    assert result == [False, True, 16, []]  # registered; the import hook has left


def test_the_env_is_registered_when_gymnasium_was_imported_first():
    result = modules_after(
        "import json, gymnasium.spaces, gtsom_nav\n"
        "print(json.dumps('gtsom_nav/Maze-v0' in gymnasium.registry))\n"
    )
    assert result is True


def test_a_run_draws_its_figures_without_pyplot(tmp_path):
    out = tmp_path / "run"
    result = modules_after(
        "import json, sys\n"
        "from gtsom_nav import Config\n"
        "from gtsom_nav.experiments.run import FIGURE_FILES, run_experiment\n"
        "config = Config.preset('default').set('run.episodes', 6).set('run.eval_every', 3)\n"
        f"run_experiment(config, {str(out)!r})\n"
        "print(json.dumps(['matplotlib.pyplot' in sys.modules, 'matplotlib' in sys.modules]))\n"
    )
    assert result == [False, True]
    for name in ("reward.png", "groups.png", "map.png"):
        data = (out / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000, name


def test_the_command_line_and_a_run_without_figures_load_no_numpy(tmp_path):
    # numpy loads on the figure thread, overlapped with the episodes: nothing before them
    # (the parser, the constants, the run's loop and summaries) may import it.
    out = tmp_path / "run"
    loaded = modules_after(
        "import json, sys\n"
        "from gtsom_nav.cli import build_parser\n"
        "build_parser()\n"
        "from gtsom_nav import Config\n"
        "from gtsom_nav.experiments.run import run_experiment\n"
        "config = Config.preset('default').set('run.episodes', 4).set('run.eval_every', 2)\n"
        f"run_experiment(config, {str(out)!r}, figures=False)\n"
        "print(json.dumps([m for m in ('numpy', 'matplotlib') if m in sys.modules]))\n"
    )
    assert loaded == []
    assert (out / "summary.json").is_file()


def test_the_console_script_ends_at_once_with_every_line_and_file_written(tmp_path):
    # The quick exit (os._exit after the command) must lose nothing: stdout is a pipe here,
    # so block-buffered, and the run's last line and files must all be there.
    script = str(Path(sys.executable).parent / "gtsom-nav")
    out = tmp_path / "run"
    done = subprocess.run(
        [script, "run", "--episodes", "3", "--seed", "2", "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1].startswith("figures: ")
    assert f"{out}: 3 episodes" in done.stdout
    assert len(read_episodes(out / "episodes.csv")) == 3
    assert json.loads((out / "summary.json").read_text())["episodes"] == 3
    for name in ("reward.png", "groups.png", "map.png", "checkpoint.bin"):
        assert (out / name).stat().st_size > 0, name
    # A refusal exits at once too, its line on stderr flushed.
    bad = subprocess.run([script, "run", "--set", "gtsom.nope=1"], capture_output=True, text=True)
    assert bad.returncode == 2 and "gtsom-nav run: error:" in bad.stderr


def test_the_quick_exit_commands_are_commands_and_start_no_pools_or_sessions():
    names = set(build_parser()._subparsers._group_actions[0].choices)
    assert QUICK_EXIT_COMMANDS <= names
    assert not QUICK_EXIT_COMMANDS & {"sweep", "baseline", "ros", "sim"}
