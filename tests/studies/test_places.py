"""studies.places: the cells of poses and the winners and states per place, by hand,
and the grid state space's cells agreeing with them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtsom_nav import Config
from gtsom_nav.experiments.run import new_agent
from studies.places import place_aliasing, place_cells


def test_cells_by_hand_position_floors_and_heading_bins_centred_on_zero():
    cells = place_cells(
        [0.0, 0.39, 0.41, -0.01, 1.3],
        [0.0, 0.0, 0.79, 0.0, -0.5],
        [0.0, math.pi / 4 - 1e-9, math.pi / 4 + 1e-9, -math.pi / 4 + 1e-9, math.pi],
    )
    assert cells.tolist() == [[0, 0, 0], [0, 0, 0], [1, 1, 1], [-1, 0, 0], [3, -2, 2]]
    # -pi is heading bin 2 as pi is, and a heading just under 2 pi wraps into bin 0
    assert place_cells([0.0, 0.0], [0.0, 0.0], [-math.pi, 2 * math.pi - 1e-12])[:, 2].tolist() == [
        2,
        0,
    ]


def test_winners_and_states_per_place_by_hand():
    trace = {  # place A (0, 0, 0): winners 1, 2, 1 and states 10, 11; place B (1, 0, 0): 3
        "est_x": [0.1, 0.2, 0.3, 0.5, 0.6],
        "est_y": [0.0, 0.1, 0.2, 0.0, 0.1],
        "est_theta": [0.0, 0.1, -0.1, 0.0, 0.2],
        "winner": [1, 2, 1, 3, 3],
        "state": [10, 11, 10, 12, 12],
    }
    a = place_aliasing(trace)
    assert a == {"places": 2.0, "winners_mean": 1.5, "winners_median": 1.5, "states_mean": 1.5}
    # one heading bin and 1 m cells: one place, three winners, three states
    b = place_aliasing(trace, cell_size=1.0, heading_bins=1)
    assert (b["places"], b["winners_mean"], b["states_mean"]) == (1.0, 3.0, 3.0)


def test_a_grid_agents_states_are_its_places_one_each():
    # the grid preset's state is its (x, y, heading) cell: one state and no more per place
    config = Config.preset("grid").set("run.maze", "cross").set("run.seed", 3)
    agent = new_agent(config)
    agent.recording = True
    agent.run(5)
    trace = agent.trace()
    a = place_aliasing(trace)
    # place_cells is a second reading of GridStateSpace's cell rule: the two must agree, one
    # state per place and one place per state
    assert a["places"] > 5 and a["states_mean"] == 1.0
    assert a["places"] == len(np.unique(trace["state"]))


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"cell_size": 0.0}, "cell_size must be finite and > 0"),
        ({"cell_size": float("nan")}, "cell_size must be finite and > 0"),
        ({"heading_bins": 0}, "heading_bins must be an int >= 1"),
        ({"heading_bins": True}, "heading_bins must be an int >= 1"),
    ],
)
def test_bad_cell_parameters_are_refused_by_name(kwargs, message):
    with pytest.raises(ValueError, match=message):
        place_cells([0.0], [0.0], [0.0], **kwargs)


def test_bad_traces_are_refused_naming_what_is_wrong():
    with pytest.raises(ValueError, match="of one length"):
        place_cells([0.0, 1.0], [0.0], [0.0])
    with pytest.raises(ValueError, match="finite"):
        place_cells([np.inf], [0.0], [0.0])
    with pytest.raises(ValueError, match=r"missing column\(s\) winner"):
        place_aliasing({"est_x": [], "est_y": [], "est_theta": [], "state": []})
    with pytest.raises(ValueError, match="no rows"):
        place_aliasing({k: [] for k in ("est_x", "est_y", "est_theta", "winner", "state")})
    with pytest.raises(ValueError, match="one value per row"):
        place_aliasing(
            {"est_x": [0.0], "est_y": [0.0], "est_theta": [0.0], "winner": [1, 2], "state": [1]}
        )
