"""Change and transfer, and temporal memory: runs the studies of
studies.transfer on the held-out seeds and writes docs/results/transfer.md
(every seed, medians with 95% bootstrap intervals, the bars beside them).

Usage: .venv/bin/python -m studies.run_transfer [--seeds 1000-1019] [--out docs/results/transfer.md]
[--workers N]. A few minutes on 2 cores. Same seeds, same file, byte for byte (no timing in it).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from typing import Any

from gtsom_nav import Config
from gtsom_nav.analysis.stats import censored, median_with_ci
from gtsom_nav.io.files import atomic_write
from studies import extensions as ext
from studies.memory import CONDITIONS
from studies.memory import PRESET as MEMORY_PRESET
from studies.presets import study_config
from studies.transfer import run_study

#: Frontier optimism with inheritance from the winner's own states first (docs/design.md
#: §4.4; the suite's `frontier` column). Every extension's overrides, and the values they
#: were chosen at on tuning seeds: studies.extensions (shared with
#: studies/run_suite.py).
FRONTIER = [*ext.FRONTIER_OPTIMISM, *ext.OWN_STATES_FIRST]

#: The agents compared, each a preset and overrides: the default preset (states shared within
#: a group, the frontier bonus and the random-action margin; its unit prior acts after a move
#: to a new place) and without its prior; the `working` preset (the default before those three
#: joined it: its rows are the earlier studies' `default` rows, the same configs) and
#: the extensions tried on it one at a time: states shared (`shared`), frontier optimism,
#: random actions that skip a known wall (ext.MARGIN) and Dyna-Q planning.
VARIANTS: dict[str, tuple[str, list[str]]] = {
    "default": ("default", []),
    "default without unit_prior": ("default", ["state_space.unit_prior=false"]),
    "working": ("working", []),
    "working without unit_prior": ("working", ["state_space.unit_prior=false"]),
    "working + shared": ("working", ext.SHARED),
    "working + frontier": ("working", FRONTIER),
    "working + margin": ("working", ext.MARGIN),
    "working + planning": ("working", ext.PLANNING),
}

#: The goal-moved study's agents: VARIANTS but for planning and for the agents without their
#: prior (unit_prior does nothing within one place), and `working` with Dyna-Q planning (10
#: updates per real one, docs/design.md §5.1) without and with Dyna-Q+'s bonus (kappa 0.15).
#: Both values chosen on tuning seeds 0-19 (kappa: 0.05, 0.1, 0.15 and 0.3 tried; 0.3 never
#: reached 80% success).
GOAL_VARIANTS = {
    **{
        name: v
        for name, v in VARIANTS.items()
        if "planning" not in name and "without unit_prior" not in name
    },
    "working + planning": ("working", ext.PLANNING),
    "working + planning + bonus": ("working", [*ext.PLANNING, "q_learning.planning_bonus=0.15"]),
}

#: The goal-moved study's agents that meet the moved cross as a new place (``new_place``:
#: the map and the states go, the network and its unit priors stay): the trained agent keeps
#: what it learnt of the situations and forgets where the old goal was. Looked at on tuning
#: seeds 0-19 (`working`: the new goal at 5 against 13.5, 80% at 30.5 against 80).
GOAL_NEW_PLACE_VARIANTS = {
    f"{name}, new place": VARIANTS[name]
    for name in ("default", "default without unit_prior", "working", "working without unit_prior")
}

#: Steps after which an unused state is forgotten in the door study's second variant.
FORGET_AFTER = 2000

#: The door study's agents: the default and `working`, each also with states forgotten after
#: FORGET_AFTER steps.
DOOR_VARIANTS = {
    f"{base}{extra}": (base, overrides)
    for base in ("default", "working")
    for extra, overrides in (
        ("", []),
        (f" + forget_after {FORGET_AFTER}", [f"state_space.forget_after={FORGET_AFTER}"]),
    )
}

#: I_max with edges aged only at novel wins (docs/design.md §2.4), chosen on tuning seeds 0-19
#: (10, 15, 20, 25, 30 and 50 tried: 15 kept 4-8 groups at episode 1500 in 18 of 20).
NOVEL_EDGE_AGE = 15

#: The long-run study's agents: the default and `working`, each also with edges aged only at
#: novel wins.
LONG_VARIANTS = {
    f"{base}{extra}": (base, overrides)
    for base in ("default", "working")
    for extra, overrides in (
        ("", []),
        (
            f" + edge_aging novel_win, I_max {NOVEL_EDGE_AGE}",
            ["gtsom.edge_aging=novel_win", f"gtsom.max_edge_age={NOVEL_EDGE_AGE}"],
        ),
    )
}

#: Episodes of the long runs: the bar is at 1500; the run goes on to show what follows.
LONG_EPISODES = 3000

#: Columns that are measurements, not episode counts (the memory study's share of units and of
#: right actions at a junction, and its states): no budget applies, and None is "not
#: measured" (the robot never reached the junction), left out of the median and counted.
MEASUREMENTS = frozenset({"shared_units", "right_at_j1", "right_at_j2", "states"})

#: Episodes of the memory study per seed.
MEMORY_EPISODES = 300

#: Mazes the cross-trained agent is moved to (new_maze), with the episodes after the move.
TARGETS = {"t_maze": 100, "corridor": 100, "labyrinth": 300}


def config_of(variant: tuple[str, Sequence[str]]) -> Config:
    """A variant's config: its preset with its overrides applied in order."""
    preset, overrides = variant
    c = study_config(preset)
    for o in overrides:
        c.override(o)
    return c


def plain(v: float) -> str:
    return f"{v:g}" if v == int(v) else f"{v:.2f}"


def show(v: float, budget: int) -> str:
    return "never" if v > budget else plain(v)


def summary(rows: list[dict[str, Any]], key: str, budget: int) -> str:
    """Median [95% interval] of a column over seeds, and how many seeds never got there. A
    column of MEASUREMENTS is not a time: the seeds without a value (None: not measured) are
    left out of its median and counted."""
    if key in MEASUREMENTS:
        seen = [float(r[key]) for r in rows if r[key] is not None]
        if not seen:
            return f"none of {len(rows)}"
        m, low, high = median_with_ci([seen])
        return f"{plain(m)} [{plain(low)}, {plain(high)}] ({len(seen)} of {len(rows)})"
    m, low, high = median_with_ci([censored([r[key] for r in rows], budget + 1)])
    never = sum(r[key] is None for r in rows)
    tail = f", never in {never}" if never else ""
    return f"{show(m, budget)} [{show(low, budget)}, {show(high, budget)}]{tail}"


def cell(v: Any, key: str, budget: int) -> str:
    if key in MEASUREMENTS:
        return "-" if v is None else plain(float(v))
    return show(censored([v], budget + 1)[0], budget)


def seed_table(rows: list[dict[str, Any]], keys: Sequence[str], budget: int) -> list[str]:
    lines = ["| seed | " + " | ".join(keys) + " |", "|" + " --- |" * (len(keys) + 1)]
    for r in rows:
        cells = " | ".join(cell(r[k], k, budget) for k in keys)
        lines.append(f"| {r['seed']} | {cells} |")
    return lines


def section(
    title: str,
    intro: str,
    results: dict[str, list[dict[str, Any]]],
    keys: Sequence[str],
    budget: int,
) -> list[str]:
    """A study's table (medians per agent) and every seed's values. ``budget``: the episodes
    the study counts in (a value beyond it reads never)."""
    out = [f"## {title}", "", intro, "", "| agent | " + " | ".join(keys) + " |"]
    out.append("|" + " --- |" * (len(keys) + 1))
    for name, rows in results.items():
        out.append(f"| {name} | " + " | ".join(summary(rows, k, budget) for k in keys) + " |")
    for name, rows in results.items():
        out += ["", f"<details><summary>{name}: every seed</summary>", ""]
        out += seed_table(rows, keys, budget)
        out += ["", "</details>"]
    return [*out, ""]


def split(results: dict[str, list[dict[str, Any]]]) -> dict[str, list[dict[str, Any]]]:
    """A trained and a fresh row per agent variant, from a study's trained_*/fresh_* columns."""
    return {
        f"{name}, {who}": [
            {"seed": r["seed"], **{k[len(who) + 1 :]: v for k, v in r.items() if k.startswith(who)}}
            for r in rows
        ]
        for name, rows in results.items()
        for who in ("trained", "fresh")
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="1000-1019", help="FIRST-LAST (inclusive)")
    ap.add_argument("--out", default="docs/results/transfer.md")
    ap.add_argument("--workers", type=int, default=None)
    args = ap.parse_args()
    first, last = (int(x) for x in args.seeds.split("-"))
    seeds = list(range(first, last + 1))
    run = lambda name, variant, **kw: run_study(  # noqa: E731
        name, config_of(variant), seeds, workers=args.workers, **kw
    )
    lines = [
        "# Change and transfer, and temporal memory",
        "",
        f"Generated by `.venv/bin/python -m studies.run_transfer --seeds {args.seeds}`; the "
        "studies are",
        f"`studies.transfer` (its docstring says what each measures). Seeds {first}-{last},",
        "which nothing was tuned on. Medians over seeds with a 95% percentile bootstrap interval;",
        '"never" counts as later than any episode. Every seed is in the tables below each.',
        "",
    ]
    moved = {n: run("goal_moved", o) for n, o in GOAL_VARIANTS.items()}
    moved |= {n: run("goal_moved", o, new_place=True) for n, o in GOAL_NEW_PLACE_VARIANTS.items()}
    lines += section(
        "The goal moves after 150 episodes on the cross",
        "The goal moves from the north arm's end to the west arm's (`cross_goal_west`); the "
        "trained agent goes on (`Agent.set_maze`, the same place; the agents named `new place`: "
        "`set_maze(moved, new_place=True)`, the map and states go, the network and its unit "
        "priors stay); a fresh agent of the same "
        "seed learns the moved cross. 150 episodes counted after the move. Bar: the trained "
        "agent finds the new goal no later than the fresh one (median) and reaches 80% success "
        "over 20 episodes sooner.",
        split(moved),
        ["first_goal", "to_80", "collisions_50"],
        150,
    )
    for maze, after in TARGETS.items():
        results = {n: run("new_maze", o, maze=maze, after=after) for n, o in VARIANTS.items()}
        lines += section(
            f"Trained on the cross, moved to {maze}",
            f"150 episodes on the cross, then `{maze}` as a new place (`set_maze(maze, "
            f"new_place=True)`: the map and states go, the network stays), {after} episodes; a "
            "fresh agent of the same seed learns it. Bar: collisions in the first 20 episodes "
            "at most half of the fresh agent's.",
            split(results),
            ["collisions_20", "first_goal", "success_last_50"],
            after,
        )
    door = {name: run("door_closed", o) for name, o in DOOR_VARIANTS.items()}
    lines += section(
        "A door closes: the cross's south arm walled off after 150 episodes",
        "`cross_south_closed`: a wall across the south arm at the junction; the south start moves "
        "into the east arm. Units that won only in the south arm (over the 150 episodes), when "
        "the last of them is removed (episodes after the door closed; 0: there were none), the "
        "states anchored in the arm before and 300 episodes after and when the last of them "
        f"went, and success; with states forgotten after {FORGET_AFTER} steps unused "
        "(`state_space.forget_after`, docs/design.md §4.3) and without. Bar: those units and "
        "states removed within a bounded number of episodes, and success recovers.",
        door,
        [
            "units_only_south",
            "units_only_south_gone_by",
            "states_south_before",
            "states_south_after",
            "states_south_gone_by",
            "success_last_50_before",
            "success_last_50_after",
            "to_80_after",
        ],
        300,
    )
    long = {name: run("long_run", o, episodes=LONG_EPISODES) for name, o in LONG_VARIANTS.items()}
    lines += section(
        f"Long runs on the cross: groups at episodes 150, 500, 1500 and {LONG_EPISODES}",
        f"{LONG_EPISODES} episodes; the default and `working`, each also with the winner's edges "
        "aged only at "
        f"novel wins (`gtsom.edge_aging=novel_win`, I_max {NOVEL_EDGE_AGE}; docs/design.md §2.4). "
        "first_goal and success_101_150: the first 150 episodes, the paper's experiment; "
        "success_last_50: the run's last 50. Bar: "
        "the median number of groups at episode 1500 within 4-8.",
        long,
        [
            "groups_150",
            "groups_500",
            "groups_1500",
            f"groups_{LONG_EPISODES}",
            "units_1500",
            "states_1500",
            "first_goal",
            "success_101_150",
            "success_last_50",
        ],
        10**9,
    )
    twin = {
        n: run("twin_junctions", (MEMORY_PRESET, o), episodes=MEMORY_EPISODES)
        for n, o in CONDITIONS.items()
    }
    lines += section(
        "Temporal memory: two junctions that look the same",
        "`twin_junctions` with the sensors cut to 1.5 m (`studies.memory`): J1 "
        "(an opening on the right into a dead end: go on) and J2, 2 m after a left turn (the "
        "same opening into the goal's branch: turn right), read the same to 1e-7 m; only the "
        "recent past (the turn) tells them apart. The memory on or off (`gtsom.temporal_memory`), "
        f"on the `{MEMORY_PRESET}` preset (its states per unit), "
        "with the pose in the state or without it (`state_space.anchor=position`, "
        f"R = 1 km: one state per unit). {MEMORY_EPISODES} episodes. shared_units: of the units "
        "that won at J1 or J2, the share that won at both (0: told apart); right_at_j1/j2: the "
        "share of visits in the last 50 episodes with the right action; these over the seeds "
        "that reached the junction. No bar.",
        twin,
        ["first_goal", "success_last_50", "shared_units", "right_at_j1", "right_at_j2", "states"],
        MEMORY_EPISODES,
    )
    atomic_write(args.out, "\n".join(lines).rstrip("\n") + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
