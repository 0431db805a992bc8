"""Regenerate docs/results.md: the reproduction, the ablation, the paper's open problems and
the baselines, from run folders it writes under runs/report/.

    .venv/bin/python -m studies.run_report                 # seeds 1000-1019, every study
    .venv/bin/python -m studies.run_report --seeds 1000-1004 --out /tmp/results.md   # a quick look
    .venv/bin/python -m studies.run_report --rerun-baselines   # the DQN runs too (else: the cache)

Rerunning skips complete runs and resumes half-done ones, so an interrupted report continues.
The studies of the report are defined here and its prose is studies/report/results.template.md; the
machinery (running, measures, statistics, tables, figures) is studies.report,
tested in tests/studies/test_report.py.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from studies.report import Method, Study, build_report

#: The seeds every method is reported on. Nobody tuned on them: the default's choices were
#: chosen on seeds 0-19, the parameters of the open-problem methods on seeds 100-119.
REPORT_SEEDS = "1000-1019"
#: Seeds of the long DQN runs (120k steps each, ~4 min per run on one core): every report
#: seed; a quick look can pass fewer.
DQN_LONG_SEEDS = REPORT_SEEDS
#: Episodes on the labyrinth (the cross: the paper's 150).
LABYRINTH_EPISODES = 500
#: The GtsomParams fields where the default's network differs from GtsomParams.paper(), with
#: the paper's values (a test checks the two readings differ in exactly these).
PAPER_NETWORK = (
    "stimulus=all_units",
    "kappa=1.0",
    "removal_habituation=0.99",
    "removal_guard=once_habituated",
    "max_edge_age=100",
    "keep_last_edge=false",
    "novelty_steps=1",
)
#: The DQN runs' cache (studies.report.baseline_cache): under version control,
#: so that a report regenerates without the 120k-step runs (~4 min of a core each).
BASELINE_CACHE = Path(__file__).resolve().parent.parent / "docs" / "results" / "baseline_runs"
#: The report's prose, with the placeholders studies.report.writer fills.
TEMPLATE = Path(__file__).resolve().parent / "report" / "results.template.md"


def default_studies() -> list[Study]:
    """The studies of docs/results.md."""
    default = Method(
        "default",
        "default",
        note=(
            "the working reading with states shared within a group, the frontier bonus and "
            "the random-action margin (presets/default.toml)"
        ),
    )
    #: The default without its three extensions: the default of the report before they joined.
    working = Method(
        "working",
        "`working` preset",
        preset="working",
        note="the default without sharing, the frontier bonus and the margin (the default before)",
    )
    reproduce = Study(
        "reproduce",
        "1. Reproduction: the default on the cross maze",
        "The paper's experiment (section 4): the cross maze, 150 episodes, the default mapper "
        "(`scan_to_map`); the same with the other localization modes, and the paper's literal "
        "reading (preset `paper`).",
        (
            default,
            Method(
                "icp_slam",
                "default, `icp_slam` mapper",
                overrides=("mapper.mode=icp_slam",),
                note="MRPT's ICP-SLAM map builder",
            ),
            Method(
                "ground_truth",
                "default, ground-truth poses",
                overrides=("mapper.mode=ground_truth",),
                note="the simulator's pose: the localization oracle",
            ),
            Method(
                "odometry",
                "default, odometry only",
                overrides=("mapper.mode=ODOMETRY",),
                note="dead reckoning, ~1 m drift over a run",
            ),
            Method(
                "paper", "`paper` preset", preset="paper", note="the paper's reading, literally"
            ),
        ),
        reference="default",
    )
    ablation = Study(
        "ablation",
        "2. Ablation: each choice of the default switched off in turn",
        "Each row is the default with one choice put back to the paper's value (or, for the "
        "inheritance scope and radius, to the prototype's choice of docs/notes.md §8); the "
        "network rows are the readings of docs/design.md §2.3, and the previous default's "
        "network for comparison; `working` is the default with its three extensions (sharing, "
        "the frontier bonus, the margin) off at once, the default before they joined it.",
        (
            default,
            Method(
                "no_sharing",
                "states not shared in a group",
                overrides=("state_space.share_in_group=false",),
                note="every unit its own states at a place (the paper; docs/design.md §4.2)",
            ),
            Method(
                "no_frontier_bonus",
                "no frontier bonus",
                overrides=("exploration.frontier_bonus=0",),
                note="no reward for newly seen map (the paper)",
            ),
            Method(
                "no_margin",
                "random actions from every action",
                overrides=("q_learning.random_action_margin=0",),
                note="ε-greedy draws any action (the paper; docs/design.md §5.2)",
            ),
            working,
            Method(
                "stimulus_all_units",
                "every unit stimulated",
                overrides=("gtsom.stimulus=all_units",),
                note="S_i = exp(-d_i) for every unit (eq. 3, the paper)",
            ),
            Method(
                "kappa_1",
                "κ = 1",
                overrides=("gtsom.kappa=1.0",),
                note="a firing winner settles at h = 0.5 (the paper)",
            ),
            Method(
                "removal_paper",
                "removal at 0.99, once-habituated guard",
                overrides=(
                    "gtsom.removal_habituation=0.99",
                    "gtsom.removal_guard=once_habituated",
                ),
                note="the paper's threshold, the guard of its literal reading",
            ),
            Method(
                "edge_age_100",
                "edges age out after 100",
                overrides=("gtsom.max_edge_age=100",),
                note="I_max = 100 (the paper)",
            ),
            Method(
                "prune_last_edge",
                "a unit's last edge ages out",
                overrides=("gtsom.keep_last_edge=false",),
                note="GNG's pruning: a unit left without edges goes at once (the paper)",
            ),
            Method(
                "novelty_1",
                "insert on the first novel step",
                overrides=("gtsom.novelty_steps=1",),
                note="eq. 6 on one step past a_T (the paper)",
            ),
            Method(
                "paper_network",
                "the paper's network",
                overrides=tuple(f"gtsom.{k}" for k in PAPER_NETWORK),
                note="all of the above at once: GtsomParams.paper()",
            ),
            Method(
                "previous_network",
                "the previous default's network",
                overrides=(
                    *(f"gtsom.{k}" for k in PAPER_NETWORK),
                    "gtsom.max_winner_rate=0.1",
                    "gtsom.max_edge_age=20",
                ),
                note=(
                    "the paper's with e_v capped at 0.1 and I_max = 20 (until the network's "
                    "revision, docs/design.md §2.3)"
                ),
            ),
            Method(
                "inherit_any_unit",
                "inherit from any unit",
                overrides=("state_space.inherit_scope=any_unit",),
                note="not only the winner's group (docs/notes.md §8)",
            ),
            Method(
                "inherit_radius_04",
                "inherit within R = 0.4 m",
                overrides=("state_space.inherit_radius=0.4",),
                note="only from the same place, not from one step away",
            ),
            Method(
                "no_inheritance",
                "no inheritance",
                overrides=("state_space.inherit_values=false",),
                note="new states start at Q = 0 (the paper)",
            ),
            Method(
                "position_anchor",
                "anchor without heading",
                overrides=("state_space.anchor=POSITION",),
                note="states anchored at (x, y) (the paper)",
            ),
        ),
        reference="default",
    )
    open_problems = Study(
        "open_problems",
        "3. The paper's open problems: eligibility traces and exploration",
        "Watkins's Q(λ) and two exploration incentives (docs/learning.md), each on top of the "
        "`working` preset (the default before the frontier bonus chosen here joined it, with "
        "sharing and the margin). Each method's parameter was chosen from 4 values "
        "on seeds 100-119 of the cross maze (the same budget for each; the rule, fixed "
        "beforehand: the lowest median first goal among values whose success interval overlaps "
        "the then default's): λ from "
        "0.3/0.6/0.9 (0.3), the count bonus β from 0.5/1/2/4 (0.5), the frontier bonus from "
        "1/3/10/30 reward per m² (30). The target: one of them reaches the goal first "
        "at least 30% sooner (median) on the cross without hurting final success. The "
        "labyrinth (13 x 11 m, several junctions and dead ends) gets "
        f"{LABYRINTH_EPISODES} episodes.",
        (
            working,
            Method(
                "lambda_03",
                "Q(λ), λ = 0.3",
                preset="working",
                overrides=("q_learning.lambda=0.3",),
                note="Watkins's, replacing traces",
            ),
            Method(
                "count_bonus_05",
                "count bonus β = 0.5",
                preset="working",
                overrides=("q_learning.count_bonus=0.5",),
                note="β/√n(s, a) added to each update's return",
            ),
            Method(
                "frontier_30",
                "frontier bonus 30",
                preset="working",
                overrides=("exploration.frontier_bonus=30",),
                note="30 reward per m² newly seen within 1.5 m",
            ),
        ),
        mazes=("cross", "labyrinth"),
        episodes={"cross": 150, "labyrinth": LABYRINTH_EPISODES},
        reference="working",
    )
    baselines = Study(
        "baselines",
        "4. Baselines on the same task",
        "Tabular Q-learning on fixed (x, y, heading) grid cells from the same localization "
        "(preset `grid`, with the default's frontier bonus and random-action margin); the agent "
        "with the GTSOM's temporal memory off (a plain growing "
        "network, z = x); stable-baselines3 DQN on the Gymnasium environment, at the same "
        "number of environment steps and at its usual budget. Greedy success: the last "
        "greedy evaluation (every start pose once, no exploration, no learning; every 10 "
        "episodes during the run, on throw-away copies of the agent).",
        (
            default,
            Method("grid", "grid states", preset="grid", note="0.4 m cells x 4 headings"),
            Method(
                "no_temporal_memory",
                "no temporal memory",
                overrides=("gtsom.temporal_memory=false",),
                note="z = x: a plain growing network",
            ),
            Method(
                "dqn_same_steps",
                "DQN, same steps",
                kind="dqn",
                note="stable-baselines3 DQN (docs/baselines.md) on ranges + the mapper's pose, "
                "for the median number of steps the default took over 150 episodes",
            ),
            Method(
                "dqn_120k",
                "DQN, 120k steps",
                kind="dqn",
                dqn_steps=120_000,
                dqn_eval_every_steps=5000,
                seeds=DQN_LONG_SEEDS,
                note="DQN's usual budget (rl-baselines3-zoo's tuned small-task settings; ~4 "
                "min per run on one core); its AUC and first goal are over its thousands of "
                "episodes",
            ),
        ),
        reference="default",
    )
    return [reproduce, ablation, open_problems, baselines]


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=(__doc__ or "").split("\n\n")[0])
    parser.add_argument("--out", default="docs/results.md", help="the report (markdown)")
    parser.add_argument("--work", default="runs/report", help="where the run folders go")
    parser.add_argument("--seeds", default=REPORT_SEEDS, help="seeds for every method")
    parser.add_argument("--workers", type=int, default=None, help="runs at once (every core)")
    parser.add_argument("--template", default=str(TEMPLATE), help="the report's markdown template")
    parser.add_argument(
        "--baseline-cache",
        default=str(BASELINE_CACHE),
        help="finished DQN run folders, reused instead of running them again ('' for none)",
    )
    parser.add_argument(
        "--rerun-baselines",
        action="store_true",
        help="run the DQN baselines again (ignore the cache; store the new runs in it)",
    )
    args = parser.parse_args(argv)
    build_report(
        Path(args.out),
        Path(args.work),
        seeds=args.seeds,
        studies=default_studies(),
        workers=args.workers,
        template=Path(args.template).read_text(encoding="utf-8"),
        baseline_cache=Path(args.baseline_cache) if args.baseline_cache else None,
        rerun_baselines=args.rerun_baselines,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
