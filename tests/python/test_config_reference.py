"""docs/config.md against the schema, the experimental keys, and the presets as complete files
checked against the library's built-in defaults."""

from __future__ import annotations

import sys
from importlib import resources
from pathlib import Path

import pytest

from gtsom_nav import Config, ConfigError
from gtsom_nav.config.fields import enum_names, fields_of
from gtsom_nav.config.reference import KEYS, differences, markdown
from gtsom_nav.config.schema import EXPERIMENTAL, EXPERIMENTAL_VALUES, PRESET_PACKAGE

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

REPO = Path(__file__).resolve().parents[2]
LIBRARY_PRESETS = ["default", "faculty", "grid", "grid_inherit", "paper"]


def test_docs_config_md_is_the_generated_reference():
    written = (REPO / "docs" / "config.md").read_text(encoding="utf-8")
    assert written == markdown(), (
        "docs/config.md is stale: write gtsom_nav.config.reference.markdown() into it"
    )


def test_every_key_has_a_unit_and_a_reason_or_is_experimental():
    keys = set(Config.builtin().keys())
    assert not (set(KEYS) & set(EXPERIMENTAL))
    assert set(KEYS) | set(EXPERIMENTAL) == keys, sorted(keys ^ (set(KEYS) | set(EXPERIMENTAL)))
    assert all(why for _, why in KEYS.values()) and all(EXPERIMENTAL.values())
    assert len(keys) - len(EXPERIMENTAL) < 108  # the keys a user meets went down


def test_the_experimental_values_are_values_of_their_keys():
    builtin = Config.builtin()
    for key, values in EXPERIMENTAL_VALUES.items():
        section, name = key.split(".")
        field = {f.name: f for f in fields_of(section, type(builtin[section]))}[name]
        assert field.kind == "enum" and set(values) <= set(enum_names(field.type)), key


def test_the_library_is_what_the_presets_list():
    assert Config.presets() == LIBRARY_PRESETS


@pytest.mark.parametrize("name", LIBRARY_PRESETS)
def test_a_preset_is_one_complete_file_and_sets_no_probe(name):
    text = resources.files(PRESET_PACKAGE).joinpath("presets", f"{name}.toml").read_text("utf-8")
    data = tomllib.loads(text)
    assert "preset" not in data  # no chain: readable alone
    assert Config.from_dict({"preset": None, **data}) == Config.preset(name)
    written = {f"{s}.{k}" for s, table in data.items() for k in table}
    assert not (written & set(EXPERIMENTAL)), name  # no probe in a library preset
    diff = differences(name)
    assert not (set(diff) & set(EXPERIMENTAL)), name
    for key, values in EXPERIMENTAL_VALUES.items():
        assert str(Config.preset(name).get(key).name) not in values, (name, key)


def changed(a: Config, b: Config) -> set[str]:
    return {k for k in a.keys() if a.get(k) != b.get(k)}


def test_the_presets_are_what_their_files_say_against_the_default():
    default = Config.preset("default")
    assert Config() == default
    assert changed(Config.preset("grid"), default) == {
        "state_space.kind",
        "state_space.inherit_values",
        "state_space.share_in_group",
    }
    assert changed(Config.preset("grid_inherit"), Config.preset("grid")) == {
        "state_space.inherit_values"
    }
    assert changed(Config.preset("faculty"), default) == {
        "world.n_rays",
        "world.fov",
        "world.range_max",
        "world.max_steps",
        "gtsom_input.sectors",
        "gtsom_input.clip_range",
        "run.maze",
        "run.eval_every",
        "mapper.resolution",
        "mapper.icp_decimation",
    }
    # The paper's reading differs from the default in the network, the state space and the
    # default's three extensions, nowhere else.
    sections = {k.split(".")[0] for k in changed(Config.preset("paper"), default)}
    assert sections == {"gtsom", "state_space", "q_learning", "exploration"}


def test_a_saved_config_writes_the_probes_in_experimental_tables_and_reads_back_equal():
    config = Config().apply(["q_learning.planning_steps=10", "state_space.forget_after=2000"])
    text = config.to_toml()
    assert "[experimental.q_learning]\n" in text and "[experimental.state_space]\n" in text
    q_table = text.split("\n[q_learning]\n")[1].split("\n[")[0]
    assert "planning_steps" not in q_table  # only in the experimental table
    assert Config.from_toml(text) == config
    plain = Config.from_toml(text, source="x.toml")
    assert plain.get("q_learning.planning_steps") == 10


def test_a_probe_in_its_own_section_still_reads_and_a_kept_key_is_refused_as_experimental():
    old = Config.from_toml("[q_learning]\nplanning_steps = 5\n")
    assert old.get("q_learning.planning_steps") == 5
    with pytest.raises(
        ConfigError, match=r"experimental\.q_learning\.epsilon.*not an experimental"
    ):
        Config.from_toml("[experimental.q_learning]\nepsilon = 0.1\n")
    with pytest.raises(ConfigError, match=r"unknown key"):
        Config.from_toml("[experimental.q_learning]\nno_such = 1\n")
