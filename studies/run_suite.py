"""The maze suite: the `default` preset against the two fixed-grid baselines, `grid`
and `grid_inherit` (the grid with the default's Q inheritance; both with the default's
frontier bonus and random-action margin), on every maze of ``gtsom_nav.io.mazes.SUITE`` but
the faculty; writes docs/results/suite_default.md and its figure beside it,
docs/results/suite_default_curves.png (suite.md and the other suite files beside it were
written before the default took its three extensions, sharing, the frontier bonus and the
margin: their headers say at which commit).

Each (maze, preset) is one sweep folder under --work (``gtsom-nav sweep`` semantics: run the
same command again to continue; complete runs are skipped), so the suite can be run in parts
(``--mazes``) and resumed. The table: median first goal over every seed (a seed that never
reached it counts as the episode budget + 1) with its 95% bootstrap interval and how many
reached it, the median success over the last 50 episodes, the median number of states at the
end; the verdict columns apply the suite's bar (:func:`verdict`) to each GTSOM preset against
the stronger grid (the one with the higher median success, ties to the sooner first goal).

Usage: .venv/bin/python -m studies.run_suite [--mazes cross,t_maze,...] [--seeds 2000-2019]
[--work sweeps/suite] [--out docs/results/suite_default.md] [--workers N]
[--presets default,grid,grid_inherit] (the columns; any of VARIANTS) [--tuning] (the seeds
were looked at: the file says so)
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path
from typing import Any

from gtsom_nav.experiments.sweep import run_sweep
from gtsom_nav.io.files import atomic_write
from gtsom_nav.io.mazes import SUITE
from studies import extensions as ext
from studies.presets import study_config
from studies.progress import sweep_progress
from studies.suite_figure import SUCCESS_PERIOD, read_curves, suite_figure

#: Episodes per run, by maze: enough for the grid baseline to learn on tuning seeds 0-2
#: (the suite's design notes: docs/design.md §6).
EPISODES = {
    "cross": 150,
    "t_maze": 300,
    "corridor": 300,
    "labyrinth": 500,
    "zigzag": 500,
    "office": 600,
    "four_rooms": 600,
    "large": 800,
    "faculty": 300,
}
#: The grids' overrides that take the default's frontier bonus and random-action margin away:
#: the `grid` and `grid_inherit` presets as they were before those joined the default (the
#: grid baselines of the `working` preset).
WORKING_GRID = ["exploration.frontier_bonus=0", "q_learning.random_action_margin=0"]
#: Every variant a column can show: a preset and overrides (each extension's, and the value it
#: was chosen at on tuning seeds, never on the suite: studies.extensions, shared
#: with studies/run_transfer.py). The default (states shared within a group, the map's frontier
#: bonus,
#: random actions that skip a known wall) and the two fixed grids, which get the bonus and the
#: margin too; the `working` preset (the default before those three joined it), `shared`
#: (working with sharing alone) and working's two grids; and the default and the grids with
#: Dyna-Q planning and with frontier optimism (the grids get each too: the fair comparison).
#: The suite files measured before the three joined the default name the variants of then
#: (their headers say at which commit).
VARIANTS: dict[str, tuple[str, list[str]]] = {
    "default": ("default", []),
    "grid": ("grid", []),
    "grid_inherit": ("grid_inherit", []),
    "working": ("working", []),
    "shared": ("shared", []),
    "working_grid": ("grid", WORKING_GRID),
    "working_grid_inherit": ("grid_inherit", WORKING_GRID),
    "planning": ("default", ext.PLANNING),
    "grid_planning": ("grid", ext.PLANNING),
    "grid_inherit_planning": ("grid_inherit", ext.PLANNING),
    "frontier": ("default", [*ext.FRONTIER_OPTIMISM, *ext.OWN_STATES_FIRST]),
    "grid_inherit_frontier": ("grid_inherit", ext.FRONTIER_OPTIMISM),
    # Probes of why the default loses on the labyrinth and the office (docs/results.md, "The
    # labyrinth and the office"): PROBES says what each is.
    "near_inherit": ("default", ["state_space.inherit_radius=0.45"]),
    "traces": ("default", ["q_learning.trace_decay=0.3"]),
    "own_inherit": ("default", ["state_space.inherit_scope=same_unit"]),
    "own_first_inherit": ("default", ["state_space.inherit_scope=same_unit_first"]),
}
#: What a probe column is, for the file's header. Under sharing a new state inheriting within
#: 0.45 m almost never finds a state to inherit from (one step is 0.5 m); a unit's own states
#: are the same situation, a group links the situations passed in a row (a wall ahead and the
#: opening beside it).
PROBES = {
    "near_inherit": "`near_inherit` inherits within 0.45 m instead of 0.6 m.",
    "traces": "`traces` adds eligibility traces (lambda 0.3, docs/learning.md).",
    "own_inherit": "`own_inherit`: a new state inherits from its unit's own states only "
    "(`state_space.inherit_scope = same_unit`), not from its group's.",
    "own_first_inherit": "`own_first_inherit`: from its unit's own states first, else its "
    "group's (`same_unit_first`).",
}
#: The columns of the default table.
PRESETS = ("default", "grid", "grid_inherit")


def figure_name(out: Path) -> str:
    """The figure beside a table (curves per maze and preset, studies.suite_figure):
    <stem>_curves.png (suite_default.md: suite_default_curves.png)."""
    return f"{out.stem}_curves.png"


def is_grid(variant: str) -> bool:
    """A fixed-grid baseline (judged against, not judged)."""
    return VARIANTS[variant][0].startswith("grid")


def sweep_rows(folder: Path) -> list[dict[str, Any]]:
    """Per run of a sweep folder: seed, first goal (None: never), success, final states."""
    rows = []
    for run in sorted((folder / "runs").iterdir()):
        summary = json.loads((run / "summary.json").read_text())
        rows.append(
            {
                "seed": summary["seed"],
                "first_goal": summary["first_goal_episode"],
                "success": summary["success_rate_last_50"],
                "states": summary["final_states"],
            }
        )
    return rows


def cell(rows: list[dict[str, Any]], budget: int) -> dict[str, Any]:
    from gtsom_nav.analysis.stats import censored, median_with_ci

    first, low, high = median_with_ci([censored([r["first_goal"] for r in rows], budget + 1)])
    return {
        "first": first,
        "first_ci": (low, high),
        "reached": sum(r["first_goal"] is not None for r in rows),
        "n": len(rows),
        "success": float(statistics.median(r["success"] for r in rows)),
        "states": float(statistics.median(r["states"] for r in rows)),
    }


def show(c: dict[str, Any], budget: int) -> str:
    def ep(v: float) -> str:
        return "never" if v > budget else f"{round(v, 1):g}"  # bounds interpolate

    low, high = c["first_ci"]
    return (
        f"{ep(c['first'])} [{ep(low)}, {ep(high)}] ({c['reached']}/{c['n']}) / "
        f"{c['success']:.2f} / {c['states']:g}"
    )


def seed_lines(maze: str, rows_of: dict[str, list[dict[str, Any]]]) -> list[str]:
    """Every seed of one maze, a column per variant: first goal (never: not reached) / success
    over the last 50 episodes / states at the end."""
    presets = list(rows_of)
    by_seed = {p: {r["seed"]: r for r in rows} for p, rows in rows_of.items()}
    seeds = sorted(set().union(*(set(b) for b in by_seed.values())))

    def one(r: dict[str, Any] | None) -> str:
        if r is None:
            return "-"
        first = "never" if r["first_goal"] is None else str(r["first_goal"])
        return f"{first} / {r['success']:.2f} / {r['states']}"

    lines = [
        f"<details><summary>{maze}: every seed</summary>",
        "",
        "| seed | " + " | ".join(presets) + " |",
        "|" + " --- |" * (len(presets) + 1),
    ]
    for seed in seeds:
        cells = " | ".join(one(by_seed[p].get(seed)) for p in presets)
        lines.append(f"| {seed} | {cells} |")
    return [*lines, "", "</details>", ""]


def sweep_cell(
    config: Any, folder: Path, maze: str, seeds: str, workers: int | None, name: str
) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """One (maze, variant): its sweep at the maze's episode budget, run or continued in folder
    (complete runs skipped), then its rows and cell (printed)."""
    run_sweep(
        config.set("run.episodes", EPISODES[maze]),
        folder,
        mazes=[maze],
        seeds=seeds,
        workers=workers,
        figures=False,
        checkpoint_every=25,
        progress=sweep_progress(f"{maze} {name}"),
    )
    rows = sweep_rows(folder)
    one = cell(rows, EPISODES[maze])
    print(f"{maze} {name}: {show(one, EPISODES[maze])}", flush=True)
    return rows, one


def verdict(d: dict[str, Any], g: dict[str, Any], large: bool) -> str:
    """The suite's bar: first goal no later and success no lower (minus 0.02) than the stronger
    grid; on the large mazes also 30% sooner or 30% fewer states at equal success."""
    ok = d["first"] <= g["first"] and d["success"] >= g["success"] - 0.02
    if large and ok:
        ok = d["first"] <= 0.7 * g["first"] or (d["states"] <= 0.7 * g["states"])
    return "met" if ok else "not met"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mazes", default=",".join(m for m in SUITE if m != "faculty"))
    # The default was chosen after seeing seeds 1000-1019 of the suite: it is judged on others.
    ap.add_argument("--seeds", default="2000-2019")
    ap.add_argument("--work", default="sweeps/suite")
    ap.add_argument("--out", default="docs/results/suite_default.md")
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--presets", default=",".join(PRESETS), help="columns: " + ", ".join(VARIANTS))
    ap.add_argument(
        "--tuning",
        action="store_true",
        help="the seeds are tuning seeds (looked at to choose): the file says so",
    )
    args = ap.parse_args()
    mazes = [m for m in args.mazes.split(",") if m]
    unknown = [m for m in mazes if m not in EPISODES]
    if unknown:
        ap.error(f"--mazes: not in the suite: {', '.join(unknown)} (known: {', '.join(EPISODES)})")
    presets = [p for p in args.presets.split(",") if p]
    unknown = [p for p in presets if p not in VARIANTS]
    if unknown:
        ap.error(f"--presets: unknown: {', '.join(unknown)} (known: {', '.join(VARIANTS)})")
    grids = [p for p in presets if is_grid(p)]
    judged = [p for p in presets if not is_grid(p)]
    if not grids or not judged:
        ap.error("--presets: needs at least one grid baseline and one GTSOM variant")
    work = Path(args.work)
    cells: dict[str, dict[str, dict[str, Any]]] = {}
    rows: dict[str, dict[str, list[dict[str, Any]]]] = {}
    curves: dict[str, dict[str, Any]] = {}
    for maze in mazes:
        for preset in presets:
            folder = work / maze / preset
            base, overrides = VARIANTS[preset]
            config = study_config(base).apply(overrides)
            row_list, one = sweep_cell(config, folder, maze, args.seeds, args.workers, preset)
            rows.setdefault(maze, {})[preset] = row_list
            cells.setdefault(maze, {})[preset] = one
            curves.setdefault(maze, {})[preset] = read_curves(folder)
    largest = {"labyrinth", "office", "four_rooms", "large", "faculty"} & set(mazes)
    lines = [
        "# The maze suite",
        "",
        f"Generated by `.venv/bin/python -m studies.run_suite --mazes {args.mazes} --seeds "
        f"{args.seeds}"
        + ("" if presets == list(PRESETS) else f" --presets {args.presets}")
        + (" --tuning" if args.tuning else "")
        + "`. "
        + (
            "**Tuning seeds**: looked at to choose what to try, not held out, so the verdicts "
            "are no claims."
            if args.tuning
            else "Seeds nobody tuned on."
        )
        + " Each cell: median first goal [95% bootstrap "
        "interval] (seeds that reached the goal / seeds; a seed that never did counts as the "
        "budget + 1, shown as never) / median success over the last 50 episodes / median "
        "states at the end. `default`: states shared within a group (docs/design.md §4.2), "
        f"the map's frontier bonus ({ext.FRONTIER_BONUS} per m², docs/learning.md) and random "
        "actions that skip an action tried in the state and found more than "
        f"{ext.RANDOM_ACTION_MARGIN} below the best (docs/design.md §5.2); the grids get the "
        "bonus and the margin too. `working` is the default without those three, `shared` "
        "with sharing alone, `working_grid` and `working_grid_inherit` the grids without the "
        "bonus and the margin; a `_planning` column (and `planning`, the default's) adds "
        f"Dyna-Q planning, {ext.PLANNING_STEPS} updates per real one (docs/design.md §5.1); "
        "`frontier` (and `grid_inherit_frontier`) inherits at a frontier the preferences, not "
        "the cost-to-go (docs/design.md §4.4). "
        + "".join(PROBES[p] + " " for p in presets if p in PROBES)
        + "The "
        "verdicts are the suite's bar for each GTSOM column against the stronger grid column "
        "(higher median success; ties to the sooner first goal): a median first goal no later "
        "than its and a median success no lower than its minus 0.02; on the largest mazes also "
        "30% sooner to the first goal or 30% fewer states.",
        "",
        "| maze (episodes) | "
        + " | ".join(presets)
        + " | "
        + " | ".join(f"bar: {p}" for p in judged)
        + " |",
        "|" + " --- |" * (len(presets) + len(judged) + 1),
    ]
    for maze, by in cells.items():
        b = EPISODES[maze]
        stronger = max(grids, key=lambda p: (by[p]["success"], -by[p]["first"]))
        shown = " | ".join(show(by[p], b) for p in presets)
        bars = " | ".join(
            f"{verdict(by[p], by[stronger], maze in largest)} (vs {stronger})" for p in judged
        )
        lines.append(f"| {maze} ({b}) | {shown} | {bars} |")
    figure = Path(args.out).with_name(figure_name(Path(args.out)))
    suite_figure(curves, figure, groups_of=judged)
    lines += [
        "",
        f"![Per maze: success, states and groups over the episodes]({figure.name})",
        "",
        f"Per maze (`{figure.name}`): the mean over seeds of the {SUCCESS_PERIOD}-episode moving "
        "average of success with a 95% bootstrap band; the median number of states (log "
        "scale); the median number of groups of the GTSOM presets.",
        "",
        "Every seed (first goal / success over the last 50 episodes / states at the end):",
        "",
    ]
    for maze in cells:
        lines += seed_lines(maze, rows[maze])
    atomic_write(args.out, "\n".join(lines) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
