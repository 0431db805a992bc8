"""gtsom_nav.Config: TOML files, presets, overrides, and errors that name the key."""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import pytest

import gtsom_nav as gn
from gtsom_nav.config import Config, ConfigError
from gtsom_nav.config import schema as config_module
from gtsom_nav.config.config import tomllib  # tomllib, or tomli before Python 3.11

# ---- defaults and presets -----------------------------------------------------------------


def test_defaults_come_from_the_structs():
    builtin = Config.builtin()
    assert builtin.gtsom == gn.GtsomParams()
    assert builtin.state_space == gn.StateSpaceParams()
    assert builtin.q_learning == gn.QLearnerParams()
    assert builtin.run == config_module.RunParams()
    # Every field of every bound struct is a key (sub-structs flattened), nothing else, and
    # its value is the struct's default.
    for section in builtin.sections():
        expected = flatten(type(builtin[section])())
        keys = [k for k in builtin.keys() if k.split(".", 1)[0] == section]
        assert {k.split(".", 1)[1] for k in keys} == set(expected)
        for key in keys:
            assert builtin.get(key) == expected[key.split(".", 1)[1]]


def flatten(params, prefix=""):
    """{"field": value, "sub.field": value} of a params struct, independently of config.py."""
    if dataclasses.is_dataclass(params):
        items = {f.name: getattr(params, f.name) for f in dataclasses.fields(params)}
    else:
        items = params.to_dict()
    out = {}
    for name, value in items.items():
        if hasattr(value, "to_dict") or dataclasses.is_dataclass(value):
            out.update(flatten(value, f"{prefix}{name}."))
        else:
            out[f"{prefix}{name}"] = value
    return out


def test_presets_paper_default_grid():
    assert {"paper", "default", "grid"} <= set(Config.presets())
    paper = Config.preset("paper")
    # docs/design.md §3, literally.
    g = paper.gtsom
    assert (g.alpha, g.beta, g.tau, g.activity_threshold, g.habituation_threshold) == (
        0.70,
        0.30,
        0.002,
        0.9,
        0.7,
    )
    assert (g.max_edge_age, g.kappa, g.gamma) == (100, 1.0, 1.0)
    assert paper.state_space.radius == 0.40
    assert paper.state_space.anchor == gn.AnchorMode.position
    assert paper.state_space.inherit_values is False
    q = paper.q_learning
    assert (q.learning_rate, q.discount, q.epsilon) == (0.9, 0.95, 0.05)
    assert paper.run.episodes == 150

    default = Config()
    assert default == Config.preset("default")
    assert default.preset_name == "default"
    assert default.state_space.anchor == gn.AnchorMode.position_heading
    assert default.state_space.inherit_values is True
    assert default.state_space.inherit_scope == gn.InheritScope.same_group
    # The presets' networks are the class's two readings: a user who writes GtsomParams()
    # gets the default preset's network, GtsomParams.paper() the paper preset's.
    assert default.gtsom == gn.GtsomParams()
    assert paper.gtsom == gn.GtsomParams.paper()
    changed = {k for k, v in default.gtsom.to_dict().items() if paper.gtsom.to_dict()[k] != v}
    assert changed == {
        "stimulus",
        "kappa",
        "removal_habituation",
        "removal_guard",
        "max_edge_age",
        "keep_last_edge",
        "novelty_steps",
    }
    # The learner is the paper's but for the random-action margin (one of the default's extensions).
    changed = {
        k for k, v in default.q_learning.to_dict().items() if paper.q_learning.to_dict()[k] != v
    }
    assert changed == {"random_action_margin"}

    grid = Config.preset("grid")
    assert grid.state_space.kind == gn.StateSpaceKind.grid
    assert isinstance(gn.make_state_space(grid.state_space), gn.GridStateSpace)


def differing(a: Config, b: Config) -> dict[str, tuple[object, object]]:
    """The keys where two configs differ, with both values."""
    return {k: (a.get(k), b.get(k)) for k in a.keys() if a.get(k) != b.get(k)}


def test_unknown_preset_is_refused_with_a_hint():
    with pytest.raises(ConfigError, match=r"unknown preset 'papr' \(did you mean 'paper'\?\)"):
        Config.preset("papr")


# ---- files --------------------------------------------------------------------------------


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "run.toml"
    path.write_text(text, encoding="utf-8")
    return path


def test_a_file_overrides_its_preset_and_aliases_work(tmp_path):
    path = write(tmp_path, 'preset = "paper"\n[gtsom]\na_T = 0.85\n[q_learning]\nepsilon = 0\n')
    cfg = Config.load(path)
    assert cfg.gtsom.activity_threshold == 0.85
    assert cfg.q_learning.epsilon == 0.0 and isinstance(cfg.q_learning.epsilon, float)
    assert cfg.state_space.anchor == gn.AnchorMode.position  # from "paper"
    # Without a preset key a file starts from "default".
    assert Config.load(write(tmp_path, "[run]\nseed = 4\n")).state_space.inherit_values is True


def test_every_preset_round_trips_through_toml_and_save(tmp_path):
    for name in Config.presets():
        cfg = Config.preset(name).set("run.seed", 12)
        text = cfg.to_toml()
        assert str(cfg) == text
        assert Config.from_toml(text) == cfg
        assert Config.from_toml(cfg.to_toml(comments=False)) == cfg
        path = tmp_path / f"{name}.toml"
        cfg.save(path)
        assert Config.load(path) == cfg
        assert not list(tmp_path.glob(".*.tmp"))  # the temporary file was renamed away


def test_printed_config_documents_every_key():
    text = Config().to_toml()
    data = tomllib.loads(text)
    assert data["preset"] == "default"
    assert set(data) == {"preset", "experimental", *Config().sections()}
    assert "# a_T of eq. 6" in text and "[alias a_T]" in text
    assert "[built-in default: false]" in text  # inherit_values differs from the struct
    assert 'anchor = "position_heading"' in text
    assert "one of sum, semi_markov" in text


def test_file_errors_name_the_file(tmp_path):
    missing = tmp_path / "nope.toml"
    with pytest.raises(ConfigError, match=r"nope\.toml: no such file") as e:
        Config.load(missing)
    assert e.value.path == str(missing)
    with pytest.raises(ConfigError, match=r"run\.toml: invalid TOML"):
        Config.load(write(tmp_path, "[gtsom\nalpha = 1\n"))
    with pytest.raises(ConfigError, match=r"run\.toml: gtsom\.a_T \(activity_threshold\): must be"):
        Config.load(write(tmp_path, "[gtsom]\na_T = 1.5\n"))


@pytest.mark.parametrize(
    ("text", "key", "why"),
    [
        ("[gtsom]\na_T = 1.5\n", "gtsom.a_T (activity_threshold)", r"must be in \(0, 1\]"),
        ("[gtsom]\nactivity_threshold = 0\n", "gtsom.activity_threshold", "must be in"),
        ("[gtsom]\nmax_edge_age = 0\n", "gtsom.max_edge_age", "must be >= 1"),
        ("[gtsom]\nmax_edge_age = 2.5\n", "gtsom.max_edge_age", "expected an integer"),
        ('[gtsom]\nalpha = "high"\n', "gtsom.alpha", "expected a number"),
        ("[gtsom]\ntemporal_memory = 1\n", "gtsom.temporal_memory", "expected true or false"),
        ('[gtsom]\nstimulus = "some"\n', "gtsom.stimulus", "expected one of all_units"),
        ("[gtsom]\na_t = 0.8\n", "gtsom.a_t", r"unknown key \(did you mean 'a_T'\?\)"),
        (
            "[gtsom]\na_T = 0.8\nactivity_threshold = 0.8\n",
            "gtsom.activity_threshold",
            "given twice",
        ),
        ("[gtsom]\nalpha = { x = 1 }\n", "gtsom.alpha", "expected a value"),
        ("[gtsmo]\nalpha = 0.5\n", "gtsmo", r"unknown section \[gtsmo\] \(did you mean 'gtsom'"),
        ("gtsom = 3\n", "gtsom", r"expected a \[section\] table"),
        ("seed = 3\n", "seed", "unknown top-level key"),
        ('preset = "nope"\n', "preset", "unknown preset 'nope'"),
        ("[state_space]\nR = -1.0\n", "state_space.R (radius)", "must be finite and > 0"),
        (
            '[state_space]\nanchor = "sideways"\n',
            "state_space.anchor",
            "expected one of position, position_heading",
        ),
        ('[q_learning]\nreward_mode = "mean"\n', "q_learning.reward_mode", "semi_markov"),
        ("[q_learning]\nlr = 2.0\n", "q_learning.lr (learning_rate)", "must be in"),
        ("[run]\nepisodes = 0\n", "run.episodes", "must be >= 1"),
        ("[run]\nseed = -1\n", "run.seed", "must be in"),
    ],
)
def test_config_errors_name_the_key_and_why(tmp_path, text, key, why):
    path = write(tmp_path, text)
    with pytest.raises(ConfigError) as e:
        Config.load(path)
    assert e.value.key == key
    assert e.value.path == str(path)
    assert str(e.value).startswith(f"{path}: {key}: ")
    assert isinstance(e.value, ValueError)
    assert re.search(why, e.value.reason), e.value.reason


# ---- overrides ----------------------------------------------------------------------------


def test_overrides_are_parsed_by_the_fields_type():
    cfg = Config().apply(
        [
            "gtsom.activity_threshold=0.85",
            "gtsom.I_max = 50",
            "gtsom.temporal_memory=false",
            "gtsom.stimulus=winner_and_neighbours",
            "state_space.anchor=Position",
            "q_learning.reward_mode=semi_markov",
            "q_learning.gamma_Q=0.99",
            "run.episodes=10",
        ]
    )
    assert cfg.gtsom.activity_threshold == 0.85
    assert cfg.get("gtsom.a_T") == 0.85
    assert cfg.gtsom.max_edge_age == 50
    assert cfg.gtsom.temporal_memory is False
    assert cfg.gtsom.stimulus == gn.StimulusMode.winner_and_neighbours
    assert cfg.state_space.anchor == gn.AnchorMode.position
    assert cfg.q_learning.reward_mode == gn.RewardMode.semi_markov
    assert cfg.q_learning.discount == 0.99
    assert cfg.run.episodes == 10


def test_load_applies_overrides_after_the_file(tmp_path):
    path = write(tmp_path, "[gtsom]\na_T = 0.85\n")
    assert Config.load(path, ["gtsom.a_T=0.8"]).gtsom.activity_threshold == 0.8


@pytest.mark.parametrize(
    ("override", "key", "why"),
    [
        ("gtsom.a_T=1.5", "gtsom.a_T (activity_threshold)", "must be in"),
        ("gtsom.a_T=abc", "gtsom.a_T", "expected a number"),
        ("run.episodes=1.5", "run.episodes", "expected an integer"),
        ("gtsom.temporal_memory=maybe", "gtsom.temporal_memory", "expected true or false"),
        ("gtsom.nothing=1", "gtsom.nothing", "unknown key"),
        ("nothing.alpha=1", "nothing.alpha", "unknown section"),
        ("gtsom=1", "gtsom", "a key is section.field"),
        ("gtsom.alpha=", "gtsom.alpha", "empty value"),
        # Too large for the C++ int: the range says what the key takes.
        ("q_learning.n_actions=99999999999", "q_learning.n_actions", r"must be in \[1, 1024\]"),
    ],
)
def test_override_errors_name_the_key(override, key, why):
    with pytest.raises(ConfigError, match=why) as e:
        Config().override(override)
    assert e.value.key == key


def test_a_refused_override_says_so_without_an_equals_sign():
    with pytest.raises(ConfigError, match=r"section\.key=value"):
        Config().override("gtsom.alpha")


def test_set_takes_python_values_and_checks_them():
    cfg = Config()
    cfg.set("state_space.anchor", gn.AnchorMode.position).set("state_space.R", 1)
    assert cfg.state_space.radius == 1.0 and isinstance(cfg.state_space.radius, float)
    with pytest.raises(ConfigError, match="expected true or false"):
        cfg.set("state_space.inherit_values", 1)
    # Direct edits of the structs are checked by validate().
    cfg.q_learning.epsilon = 2.0
    with pytest.raises(ConfigError, match=r"q_learning\.epsilon: must be in"):
        cfg.validate()


def test_copies_are_independent():
    a = Config()
    b = a.copy()
    b.set("gtsom.alpha", 0.5)
    assert a.gtsom.alpha == 0.70 and b.gtsom.alpha == 0.5
    assert a != b and b.preset_name == "default"


def test_nan_is_refused_by_the_structs():
    with pytest.raises(ConfigError, match=r"gtsom\.tau"):
        Config().set("gtsom.tau", math.nan)


# ---- the registration mechanism for the sections still to come ----------------------------


def test_a_section_appears_when_its_struct_exists(monkeypatch):
    @dataclasses.dataclass
    class WorldParams:
        forward_step: float = dataclasses.field(default=0.5, metadata={"doc": "metres"})

        def validate(self):
            if not self.forward_step > 0:
                raise ValueError(f"WorldParams.forward_step must be > 0, got {self.forward_step}")

    sections = tuple(
        config_module.Section("world", WorldParams, s.doc) if s.name == "world" else s
        for s in config_module.SECTIONS
    )
    monkeypatch.setattr(config_module, "SECTIONS", sections)
    cfg = Config().apply(["world.forward_step=0.25"])
    assert cfg.sections()[0] == "world"
    assert cfg.world.forward_step == 0.25
    comment = "# metres [range [0.0001, 100]] [built-in default: 0.5]"
    expected = f"[world]\n{comment}\nforward_step = 0.25"
    assert expected in cfg.to_toml()
    assert Config.from_toml(cfg.to_toml()) == cfg
    with pytest.raises(ConfigError, match=r"world\.forward_step: must be > 0"):
        cfg.set("world.forward_step", -1.0)


def test_a_section_whose_struct_is_missing_is_refused_by_name(monkeypatch):
    sections = (*config_module.SECTIONS, config_module.Section("radar", "NoSuchParams", "x"))
    monkeypatch.setattr(config_module, "SECTIONS", sections)
    with pytest.raises(ConfigError, match=r"\[radar\] is not available in this build yet"):
        Config.from_toml("[radar]\nrange = 1\n")
    assert "radar" not in Config().sections()
    assert "# [radar]: x (not in this build yet)" in Config().to_toml()


# ---- nested params structs: sub-tables ----------------------------------------------------
# Tested on a stand-in section, so that the test does not depend on how a real struct is laid
# out today (GridMapperParams was nested, then flat).


@dataclasses.dataclass
class Inner:
    """Settings of the inner part."""

    iterations: int = dataclasses.field(default=3, metadata={"doc": "iterations; >= 1"})

    def validate(self):
        if self.iterations < 1:
            raise ValueError(f"Inner.iterations must be >= 1, got {self.iterations}")


@dataclasses.dataclass
class Outer:
    scale: float = dataclasses.field(default=1.0, metadata={"doc": "metres"})
    inner: Inner = dataclasses.field(default_factory=Inner, metadata={"doc": "Inner"})

    def validate(self):
        if not self.scale > 0:
            raise ValueError(f"Outer.scale must be > 0, got {self.scale}")
        try:
            self.inner.validate()
        except ValueError as e:
            raise ValueError(f"Outer.inner.{str(e).split('.', 1)[1]}") from None


@pytest.fixture
def nested(monkeypatch):
    sections = tuple(
        config_module.Section("world", Outer, s.doc) if s.name == "world" else s
        for s in config_module.SECTIONS
    )
    monkeypatch.setattr(config_module, "SECTIONS", sections)


def test_nested_structs_are_sub_tables(nested, tmp_path):
    cfg = Config().apply(["world.inner.iterations=7", "world.scale=2"])
    assert cfg.world.inner.iterations == 7 and cfg.world.scale == 2.0
    assert cfg.get("world.inner.iterations") == 7
    assert "world.inner.iterations" in cfg.keys()
    text = cfg.to_toml()
    assert "[world.inner]" in text and "# ---- world.inner: Settings of the inner part." in text
    assert text.index("scale = 2.0") < text.index("[world.inner]")  # scalars before sub-tables
    assert tomllib.loads(text)["world"]["inner"]["iterations"] == 7
    assert Config.from_toml(text) == cfg
    assert cfg.to_dict()["world"] == {"scale": 2.0, "inner": {"iterations": 7}}
    copy = cfg.copy()
    copy.set("world.inner.iterations", 9)
    assert cfg.world.inner.iterations == 7  # the copy's sub-struct is its own
    path = write(tmp_path, "[world.inner]\niterations = 4\n")
    assert Config.load(path).world.inner.iterations == 4


@pytest.mark.parametrize(
    ("override", "key", "why"),
    [
        ("world.inner.iterations=0", "world.inner.iterations", "must be >= 1"),
        ("world.inner.iteration=3", "world.inner.iteration", "did you mean"),
        ("world.inner=3", "world.inner", "is a table of settings"),
        ("world.scale.x=3", "world.scale.x", "is a value, not a table"),
    ],
)
def test_nested_errors_name_the_key(nested, override, key, why):
    with pytest.raises(ConfigError, match=why) as e:
        Config().override(override)
    assert e.value.key == key


def test_nested_file_errors_name_the_key(nested, tmp_path):
    with pytest.raises(ConfigError) as e:
        Config.load(write(tmp_path, "[world]\ninner = 3\n"))
    assert e.value.key == "world.inner" and "table of settings" in e.value.reason
    with pytest.raises(ConfigError) as e:
        Config.load(write(tmp_path, "[world.inner]\niterations = 0\n"))
    assert e.value.key == "world.inner.iterations"


def test_the_mapper_section_takes_its_mode_by_name():
    cfg = Config().apply(["mapper.mode=icp_slam", "mapper.resolution=0.1"])
    assert cfg.mapper.mode == gn.LocalizationMode.icp_slam
    assert Config.from_toml(cfg.to_toml()) == cfg
    with pytest.raises(ConfigError, match="expected one of icp_slam") as e:
        cfg.override("mapper.mode=sonar")
    assert e.value.key == "mapper.mode"


def test_a_config_pickles_and_its_sections_build_the_objects():
    import pickle

    cfg = Config().apply(["gtsom.a_T=0.8", "mapper.resolution=0.1", "run.seed=3"])
    again = pickle.loads(pickle.dumps(cfg))
    assert again == cfg and again.preset_name == "default"
    assert isinstance(gn.make_state_space(cfg.state_space), gn.GtsomStateSpace)
    learner = gn.QLearner(cfg.q_learning, seed=cfg.run.seed)
    assert learner.params == cfg.q_learning and learner.seed == 3
    assert gn.Gtsom(16, cfg.gtsom).params.activity_threshold == 0.8


# ---- ranges -------------------------------------------------------------------------------


def test_every_numeric_key_has_a_range_and_every_range_a_key():
    from gtsom_nav.config import RANGES

    config = Config()
    numeric = {
        k
        for k in config.keys()
        if isinstance(config.get(k), (int, float))
        and not isinstance(config.get(k), bool)
        and not hasattr(config.get(k), "name")  # an enum member
    }
    assert numeric == set(RANGES)
    for preset in Config.presets():  # every preset's value lies in its range
        p = Config.preset(preset)
        for key, (low, high) in RANGES.items():
            assert low <= p.get(key) <= high, (preset, key)


@pytest.mark.parametrize(
    ("key", "value", "limits"),
    [
        ("run.episodes", 99999999999999999999999, "[1, 1000000]"),
        ("run.episodes", "99999999999999999999999", "[1, 1000000]"),
        ("run.seed", 2**64, "[0, 2**64)"),  # RunParams.validate()'s own words
        ("world.n_rays", 5000, "[1, 4096]"),
        ("gtsom.max_edge_age", "1e12", None),  # not an integer: refused by its type
        ("gtsom.a_T", "inf", "(0, 1]"),  # GtsomParams.validate()'s finer words win
        ("mapper.mcl_particles", 10**20, "[1, 1000000]"),
        ("q_learning.discount", "nan", "[0, 1]"),
    ],
)
def test_a_value_out_of_its_range_is_refused_naming_key_and_limits(key, value, limits):
    with pytest.raises(ConfigError) as exc:
        Config().set(key, value)
    assert str(exc.value).startswith(f"{key}")
    if limits is not None:
        assert f"must be in {limits}" in str(exc.value)


def test_a_file_value_out_of_its_range_names_the_file_key_and_limits(tmp_path):
    path = tmp_path / "huge.toml"
    path.write_text("[run]\nepisodes = 99999999999999999999999\n")
    with pytest.raises(ConfigError, match=r"huge\.toml: run\.episodes: must be in \[1, 1000000\]"):
        Config.load(path)


def test_a_saved_config_states_each_keys_range():
    text = Config().to_toml()
    assert "[range [1, 1000000]]" in text  # run.episodes
    assert "[range [1, 4096]]" in text  # world.n_rays


def test_a_shorthand_and_a_set_of_the_same_key_are_refused():
    import argparse

    from gtsom_nav.cli.args import config_from_args

    def args(**given):
        base = {"config": None, "preset": None, "maze": None, "episodes": None, "seed": None}
        return argparse.Namespace(**{**base, "overrides": [], **given})

    with pytest.raises(ConfigError, match=r"run\.episodes: given twice, by --episodes"):
        config_from_args(args(episodes=2, overrides=["run.episodes=99999999999999999999999"]))
    with pytest.raises(ConfigError, match=r"run\.seed: given twice, by --seed"):
        config_from_args(args(seed=1, overrides=["run.seed=1"]))
    with pytest.raises(ConfigError, match=r"run\.maze: given twice, by --maze"):
        config_from_args(args(maze="cross", overrides=["run.maze = corridor"]))
    # Alone, each is the same setting.
    assert config_from_args(args(episodes=7)).run.episodes == 7
    assert config_from_args(args(overrides=["run.episodes=7"])).run.episodes == 7
