"""The studies' presets (studies/presets/) against the library's: working and shared are the
default without its extensions, and the extensions' values are the default's."""

from __future__ import annotations

from gtsom_nav import Config
from studies import extensions as ext
from studies.presets import STUDY_PRESETS, preset_option, study_config


def differing(a: Config, b: Config) -> dict[str, tuple[object, object]]:
    """The keys where two configs differ, with both values."""
    return {k: (a.get(k), b.get(k)) for k in a.keys() if a.get(k) != b.get(k)}


def test_default_is_working_with_the_extensions_at_the_values_they_were_chosen_at():
    # The default is the working preset with its three extensions, at the values
    # studies.extensions names (what the suite and the studies measured them at).
    default = Config.preset("default")
    working = study_config("working")
    assert differing(default, working.copy().apply([*ext.SHARED, *ext.BONUS, *ext.MARGIN])) == {}
    assert set(differing(default, working)) == {
        "state_space.share_in_group",
        "exploration.frontier_bonus",
        "q_learning.random_action_margin",
    }
    assert default.exploration.frontier_bonus == ext.FRONTIER_BONUS
    assert default.q_learning.random_action_margin == ext.RANDOM_ACTION_MARGIN
    # The grids start from the default: the same agent with grid cells (no group to share
    # with), so they are working's grids with the bonus and the margin, key for key.
    grid_cells = [
        "state_space.kind=grid",
        "state_space.cell_size=0.4",
        "state_space.heading_bins=4",
        "state_space.inherit_values=false",
    ]
    assert (
        differing(
            Config.preset("grid"), working.copy().apply([*grid_cells, *ext.BONUS, *ext.MARGIN])
        )
        == {}
    )
    inherit = ["state_space.inherit_values=true", "state_space.inherit_radius=0.6"]
    assert (
        differing(
            Config.preset("grid_inherit"),
            working.copy().apply([*grid_cells, *inherit, *ext.BONUS, *ext.MARGIN]),
        )
        == {}
    )
    # The presets measured before keep their meaning: shared is working with sharing alone.
    assert set(differing(study_config("shared"), working)) == {"state_space.share_in_group"}
    # The building's agent is the default's: its extensions included.
    assert Config.preset("faculty").exploration.frontier_bonus == ext.FRONTIER_BONUS
    assert Config.preset("faculty").state_space.share_in_group


def test_the_study_presets_are_files_and_the_library_has_none_of_them():
    assert STUDY_PRESETS == ("shared", "working")
    assert not set(STUDY_PRESETS) & set(Config.presets())
    assert preset_option("working") == ["--config", "studies/presets/working.toml"]
    assert preset_option("grid") == ["--preset", "grid"]
    assert study_config("default") == Config.preset("default")
