"""The gtsom-nav command line."""

from __future__ import annotations

import pytest

from gtsom_nav.cli import main


def test_demo_prints_what_the_network_learnt(capsys):
    assert main(["demo", "--stream", "corridor", "--steps", "3000", "--seed", "1"]) == 0
    out = capsys.readouterr().out
    assert "GTSOM demo: 3000 steps" in out
    assert "group 0:" in out


def test_demo_refuses_a_negative_step_count(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["demo", "--steps", "-5"])
    assert exc.value.code == 2
    assert "must be >= 0" in capsys.readouterr().err
