"""The network's share (studies/run_network_share.py): the verdict between the default and
its two-unit ablation, by hand-made cells, and the file it writes."""

from __future__ import annotations

from pathlib import Path

from studies import run_network_share as study


def cell(first: float, success: float) -> dict:
    return {
        "first": first,
        "first_ci": (first, first),
        "reached": 10,
        "n": 10,
        "success": success,
        "states": 100.0,
    }


def test_more_success_or_a_sooner_first_goal_at_equal_success_wins():
    assert study.verdict(cell(50, 0.90), cell(40, 0.87)) == "situations add"  # +0.03 success
    assert study.verdict(cell(50, 0.90), cell(40, 0.89)) == "places suffice"  # 20% sooner
    assert study.verdict(cell(89, 0.90), cell(100, 0.90)) == "situations add"  # 11% sooner
    assert study.verdict(cell(91, 0.90), cell(100, 0.90)) == "tie"  # 9%: not enough
    assert study.verdict(cell(10, 0.70), cell(200, 0.73)) == "places suffice"  # success first


def test_the_faculty_has_its_own_preset_and_folders():
    assert study.base_preset("faculty") == "faculty" and study.base_preset("office") == "default"
    work = Path("w")
    assert study.variant_folder(work, "faculty", "two_units") == work / "faculty/faculty_two_units"
    assert study.variant_folder(work, "office", "default") == work / "office/default"


def test_the_file_counts_the_mazes_where_situations_add_and_lists_every_seed():
    cells = {
        "cross": {"default": cell(10, 1.0), "two_units": cell(10, 1.0)},
        "labyrinth": {"default": cell(100, 0.9), "two_units": cell(200, 0.7)},
    }
    rows = {
        m: {
            v: [{"seed": 7, "first_goal": None, "success": 0.0, "states": 3}]
            for v in study.VARIANTS
        }
        for m in cells
    }
    text = study.markdown(cells, rows, command="cmd", groups={"cross": 5, "labyrinth": 12})
    assert "Situations add on **1 of 2** mazes." in text
    assert "| cross (150) |" in text and "| 5 | tie |" in text
    assert "| 12 | situations add |" in text
    assert "| 7 | never / 0.00 / 3 | never / 0.00 / 3 |" in text
