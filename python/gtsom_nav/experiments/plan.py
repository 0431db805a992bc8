"""The plan of a sweep: every combination of mazes x grid values x seeds, one run folder each.

A *variant* is one maze with one combination of grid values; its runs differ by seed only.
A run folder is named from its settings and seed (:func:`run_name`), so the same sweep started
again finds its runs: a complete one (summary.json and every configured episode in
episodes.csv) is skipped, a half-done one resumes from its checkpoint, and a folder holding a
different config is refused before anything runs (:func:`run_status`).
"""

from __future__ import annotations

import hashlib
import itertools
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from gtsom_nav.config import Config, canonical_key
from gtsom_nav.config.fields import value_text
from gtsom_nav.io.files import read_csv_rows
from gtsom_nav.io.mazes import builtin_names, load_maze
from gtsom_nav.io.run_folder import CONFIG_FILE, EPISODES_FILE, SUMMARY_FILE

__all__ = [
    "DEFAULT_SEEDS",
    "RUNS_DIR",
    "PlannedRun",
    "SweepError",
    "maze_label",
    "parse_grid",
    "parse_seeds",
    "plan_sweep",
    "run_name",
    "run_status",
    "variant_name",
]

#: The seeds of a sweep when none are given.
DEFAULT_SEEDS = "0-19"
#: The folder of a sweep's run folders.
RUNS_DIR = "runs"

# Keys a sweep sets itself: a grid over them is a mistake with a better spelling.
_OWN_KEYS = {"run.seed": "--seeds", "run.maze": "--maze"}


class SweepError(ValueError):
    """A sweep's options or folder were refused before anything ran (the message names the
    option, key or folder), or runs failed."""


# ---- options ------------------------------------------------------------------------------

_SEED_PART = re.compile(r"^(\d+)(?:-(\d+))?$")


def parse_seeds(text: str) -> list[int]:
    """Seeds from ranges and lists: ``"0-19"``, ``"0,3,7"``, ``"0-4,10"`` (in that order;
    ranges inclusive). Raises SweepError naming ``--seeds`` for bad syntax, a reversed range or
    a seed given twice."""
    seeds: list[int] = []
    seen: set[int] = set()
    if not text.strip():
        raise SweepError("--seeds: empty; give ranges and lists such as 0-19, 0,3,7 or 0-4,10")
    for part in text.split(","):
        match = _SEED_PART.match(part.strip())
        if match is None:
            raise SweepError(
                f"--seeds: {part.strip()!r} in {text!r} is neither a seed nor a range LOW-HIGH "
                "(seeds are whole numbers >= 0: 0-19, 0,3,7, 0-4,10)"
            )
        low = int(match.group(1))
        high = int(match.group(2)) if match.group(2) is not None else low
        if high < low:
            raise SweepError(
                f"--seeds: range {part.strip()!r} runs backwards (LOW-HIGH, LOW <= HIGH)"
            )
        for seed in range(low, high + 1):
            if seed in seen:
                raise SweepError(f"--seeds: seed {seed} is given twice in {text!r}")
            seen.add(seed)
            seeds.append(seed)
    return seeds


def parse_grid(text: str) -> tuple[str, list[str]]:
    """One ``--grid KEY=V1,V2,...`` option: the key as written and its value texts. The key
    and values are checked against a config by :func:`plan_sweep`."""
    key, sep, values = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise SweepError(f"--grid: expected KEY=V1,V2,... (e.g. gtsom.a_T=0.8,0.85), got {text!r}")
    items = [v.strip() for v in values.split(",")]
    if not values.strip() or any(not v for v in items):
        raise SweepError(f"--grid {key}: an empty value in {values!r}; give V1,V2,...")
    if len(set(items)) != len(items):
        raise SweepError(f"--grid {key}: a value is given twice in {values!r}")
    return key, items


# ---- the plan -----------------------------------------------------------------------------

_UNSAFE = re.compile(r"[^A-Za-z0-9._+-]")


def _short_hash(text: str) -> str:
    return hashlib.sha1(text.encode("utf-8")).hexdigest()[:6]


def _safe(text: str) -> str:
    """Text for a file name: letters, digits and ``._+-`` kept, anything else ``_``; a
    short hash of the original appended when something was replaced (so distinct texts stay
    distinct)."""
    cleaned = _UNSAFE.sub("_", text)
    return cleaned if cleaned == text else f"{cleaned}-{_short_hash(text)}"


def maze_label(maze: str) -> str:
    """A maze spec as a name part: a built-in's name, a file's stem and a hash of the spec."""
    if maze in builtin_names():
        return maze
    return f"{_UNSAFE.sub('_', Path(maze).stem)}-{_short_hash(maze)}"


def variant_name(maze: str, settings: Sequence[tuple[str, str]]) -> str:
    """The name of a variant: its maze and grid settings (``cross__gtsom.activity_threshold=0.85``),
    keys sorted so the order of ``--grid`` options does not matter; filesystem-safe."""
    parts = [maze_label(maze)]
    parts += [f"{_safe(k)}={_safe(v)}" for k, v in sorted(settings)]
    return "__".join(parts)


def run_name(maze: str, settings: Sequence[tuple[str, str]], seed: int) -> str:
    """The run folder's name: the variant's name and the seed (``cross__seed=007``). Stable:
    the same maze, settings and seed always give the same name."""
    return f"{variant_name(maze, settings)}__seed={seed:03d}"


@dataclass
class PlannedRun:
    """One run of a sweep: where it goes and its resolved config."""

    #: The run folder's name (:func:`run_name`).
    name: str
    #: The variant's name (:func:`variant_name`): runs that differ by seed only share it.
    variant: str
    #: The maze spec, as given.
    maze: str
    seed: int
    #: ``(canonical key, value text)`` of each grid key, in ``--grid`` order.
    settings: tuple[tuple[str, str], ...]
    #: Every parameter of the run (``run.maze`` and ``run.seed`` set).
    config: Config = field(repr=False)
    #: The run folder.
    out_dir: Path


def plan_sweep(
    config: Config,
    out_dir: str | Path,
    *,
    mazes: Sequence[str] | None = None,
    seeds: Iterable[int] = (0,),
    grid: Sequence[tuple[str, Sequence[Any]]] = (),
) -> list[PlannedRun]:
    """Every run of a sweep, in order (mazes, then grid combinations, then seeds), each with
    its config validated. Nothing runs and nothing is written.

    ``config`` is the base (its ``run.maze`` the maze when ``mazes`` is None), ``grid`` a list
    of ``(key, values)``: values of the key's type or texts parsed by it. Raises
    :class:`~gtsom_nav.config.ConfigError` naming a bad key or value, :class:`SweepError` for a
    repeated key, maze or seed, ValueError naming a maze that does not load.
    """
    mazes = [config.run.maze] if mazes is None else list(mazes)
    if not mazes:
        raise SweepError("--maze: no maze given")
    for maze in mazes:
        if mazes.count(maze) > 1:
            raise SweepError(f"--maze: {maze!r} is given twice")
        load_maze(maze)  # ValueError naming the spec when it does not load
    seeds = list(seeds)
    if not seeds:
        raise SweepError("--seeds: no seed given")
    if len(set(seeds)) != len(seeds):
        raise SweepError("--seeds: a seed is given twice")

    # The grid: check each key and value once, on a probe, and keep the canonical texts.
    axes: list[tuple[str, list[Any]]] = []
    for key, values in grid:
        canonical = canonical_key(key)
        if canonical in _OWN_KEYS:
            raise SweepError(f"--grid {key}: the sweep sets it; use {_OWN_KEYS[canonical]}")
        if any(canonical == canonical_key(k) for k, _ in axes):
            raise SweepError(f"--grid {key}: the key is given twice")
        if not values:
            raise SweepError(f"--grid {key}: no values")
        probe = config.copy()
        for value in values:
            probe.set(key, value)  # ConfigError naming the key: unknown key or bad value
        axes.append((key, list(values)))
    names = [canonical_key(k) for k, _ in axes]

    root = Path(out_dir).resolve() / RUNS_DIR
    runs: list[PlannedRun] = []
    for maze in mazes:
        for combination in itertools.product(*(values for _, values in axes)):
            variant_config = config.copy()
            variant_config.set("run.maze", maze)
            for (key, _), value in zip(axes, combination):
                variant_config.set(key, value)
            settings = tuple((n, value_text(variant_config.get(n))) for n in names)
            for seed in seeds:
                run_config = variant_config.copy().set("run.seed", seed).validate()
                name = run_name(maze, settings, seed)
                runs.append(
                    PlannedRun(
                        name=name,
                        variant=variant_name(maze, settings),
                        maze=maze,
                        seed=seed,
                        settings=settings,
                        config=run_config,
                        out_dir=root / name,
                    )
                )
    # Two grid values that parse to one value ("0.8" and "0.80") would share a folder.
    taken: dict[str, PlannedRun] = {}
    for run in runs:
        if run.name in taken:
            raise SweepError(
                f"--grid: two combinations give the same run ({run.name}): a value is given "
                "twice in different spellings"
            )
        taken[run.name] = run
    return runs


def _flat(config: Config) -> dict[str, Any]:
    def walk(prefix: str, table: dict[str, Any]) -> Iterable[tuple[str, Any]]:
        for k, v in table.items():
            if isinstance(v, dict):
                yield from walk(f"{prefix}{k}.", v)
            else:
                yield f"{prefix}{k}", v

    return dict(walk("", config.to_dict()))


def run_status(run: PlannedRun) -> str:
    """``"complete"`` (summary.json, and episodes.csv has every configured episode),
    ``"partial"`` (a run folder to resume from its checkpoint) or ``"new"``.

    Raises SweepError when the folder holds a run of another config (naming the keys that
    differ): a sweep never continues or counts someone else's run.
    """
    config_path = run.out_dir / CONFIG_FILE
    if not config_path.is_file():
        return "new"
    held = Config.load(config_path)
    if held != run.config:
        mine, theirs = _flat(run.config), _flat(held)
        differ = [k for k in mine if mine.get(k) != theirs.get(k)]
        shown = ", ".join(f"{k} = {theirs.get(k)!r} (this sweep: {mine[k]!r})" for k in differ[:3])
        more = ", ..." if len(differ) > 3 else ""
        raise SweepError(
            f"{run.out_dir} holds a run of another config ({shown}{more}); "
            "give this sweep another --out, or remove that folder"
        )
    episodes = run.out_dir / EPISODES_FILE
    if (run.out_dir / SUMMARY_FILE).is_file() and episodes.is_file():
        if len(read_csv_rows(episodes)) == run.config.run.episodes:
            return "complete"
    return "partial"
