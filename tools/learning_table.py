"""Print the measured table of docs/learning.md from sweep folders (gtsom-nav sweep --out ...).

    python tools/learning_table.py SWEEP_FOLDER [SWEEP_FOLDER ...]

One markdown row per variant of each folder's sweep_summary.json: the median first-goal episode
over every run (a run that never reached the goal counts as episodes + 1) with its 95%
stratified bootstrap interval and how many runs reached the goal, the IQM of success over the
last 50 episodes and of the area under the reward curve (mean episode reward), with intervals.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path


def rows(folder: Path) -> list[str]:
    summary = json.loads((folder / "sweep_summary.json").read_text(encoding="utf-8"))
    out = []
    for v in summary["variants"]:
        if v["maze"] == "all":
            continue
        out.append(
            f"| {v['maze']} | {v['variant'].split('__', 1)[-1]} | "
            f"{v['first_goal_median_all']:.1f} [{v['first_goal_all_ci_low']:.1f}, "
            f"{v['first_goal_all_ci_high']:.1f}] | {v['runs_reaching_goal']}/{v['runs']} | "
            f"{v['success_last_50_iqm']:.2f} [{v['success_last_50_ci_low']:.2f}, "
            f"{v['success_last_50_ci_high']:.2f}] | {v['reward_auc_iqm']:.1f} "
            f"[{v['reward_auc_ci_low']:.1f}, {v['reward_auc_ci_high']:.1f}] |"
        )
    return out


def main(argv: list[str]) -> int:
    print(
        "| maze | variant | first goal, median (95% CI) | reached | success 101-150, IQM (CI) "
        "| reward AUC, IQM (CI) |"
    )
    print("| --- | --- | --- | --- | --- | --- |")
    for folder in argv:
        print("\n".join(rows(Path(folder))))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
