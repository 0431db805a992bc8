"""Property tests of the config parser: any override text, TOML text or table either gives a
valid config or raises ConfigError (the one exception gtsom_nav.config documents); nothing
else escapes, and what is accepted round-trips through TOML.

Fast by default (the conftest's hypothesis profile); ``HYPOTHESIS_PROFILE=fuzz`` (make fuzz)
searches longer.
"""

from __future__ import annotations

import argparse
import math

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from gtsom_nav.cli.args import config_from_args
from gtsom_nav.config import ALIASES, RANGES, Config, ConfigError
from gtsom_nav.config.ranges import range_text

BASE = Config()
KEYS = BASE.keys()
ALIAS_KEYS = [f"{section}.{alias}" for section, table in ALIASES.items() for alias in table]
BASE_TOML = BASE.to_toml()


def accepted_is_valid(config: Config) -> None:
    """What the parser accepted is a valid config that TOML repeats exactly."""
    config.validate()
    again = Config.from_toml(config.to_toml())
    assert again == config
    for key, (low, high) in RANGES.items():
        value = config.get(key)
        assert low <= value <= high, (key, value)


def mutated(text: str, data: st.DataObject) -> str:
    """``text`` with a few characters deleted, replaced or inserted at random places."""
    chars = list(text)
    for _ in range(data.draw(st.integers(1, 4), label="edits")):
        i = data.draw(st.integers(0, max(len(chars) - 1, 0)), label="at")
        op = data.draw(st.sampled_from(["delete", "replace", "insert"]), label="op")
        c = data.draw(st.characters(codec="utf-8"), label="char")
        if op == "delete" and chars:
            del chars[i]
        elif op == "replace" and chars:
            chars[i] = c
        else:
            chars.insert(i, c)
    return "".join(chars)


keys = st.one_of(
    st.sampled_from(KEYS),
    st.sampled_from(ALIAS_KEYS),
    st.text(max_size=30),
    st.sampled_from(KEYS).map(lambda k: k.upper()),
    st.sampled_from(KEYS).map(lambda k: k + ".x"),
)
values = st.one_of(
    st.text(max_size=30),
    st.integers().map(str),
    st.integers(min_value=-(10**30), max_value=10**30).map(str),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.sampled_from(["true", "false", "nan", "inf", "-inf", "1e999", "0x10", "1_000", '""', "'"]),
)


@given(key=keys, value=values, sep=st.sampled_from(["=", " = ", "==", ""]))
@example(key="run.episodes", value="99999999999999999999999", sep="=")
@example(key="world.n_rays", value="1e3", sep="=")
@example(key="gtsom.a_T", value="nan", sep="=")
def test_an_override_gives_a_valid_config_or_a_config_error(key, value, sep):
    config = Config()
    try:
        config.override(f"{key}{sep}{value}")
    except ConfigError:
        return
    accepted_is_valid(config)


@given(st.text(max_size=200))
@example("[run]\nepisodes = 99999999999999999999999\n")
@example("[run]\nepisodes = nan\n")
@example("[world]\nn_rays = 1e400\n")
@example('preset = "default"\n[gtsom]\na_T = 0.5\nactivity_threshold = 0.5\n')
def test_any_toml_text_gives_a_valid_config_or_a_config_error(text):
    try:
        config = Config.from_toml(text, source="fuzz.toml")
    except ConfigError:
        return
    accepted_is_valid(config)


@settings(suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_a_mutated_saved_config_gives_a_valid_config_or_a_config_error(data):
    text = mutated(BASE_TOML, data)
    try:
        config = Config.from_toml(text, source="mutated.toml")
    except ConfigError:
        return
    accepted_is_valid(config)


toml_scalars = st.one_of(
    st.booleans(),
    st.integers(),
    st.floats(),
    st.text(max_size=10),
    st.lists(st.integers(), max_size=3),
)
tables = st.dictionaries(
    st.sampled_from([k.split(".", 1)[1].split(".")[0] for k in KEYS]) | st.text(max_size=8),
    toml_scalars | st.dictionaries(st.text(max_size=8), toml_scalars, max_size=3),
    max_size=4,
)


@given(
    st.dictionaries(
        st.sampled_from([*BASE.sections(), "preset", "nonsense"]),
        tables | toml_scalars,
        max_size=3,
    )
)
def test_any_table_gives_a_valid_config_or_a_config_error(data):
    try:
        config = Config.from_dict(data, source="fuzz")
    except ConfigError:
        return
    accepted_is_valid(config)


numeric = [k for k in RANGES if k in KEYS]


@given(key=st.sampled_from(numeric), value=st.floats(allow_nan=True) | st.integers())
@example(key="mapper.resolution", value=4.835724670870637e-174)  # refused by another field too
def test_a_value_outside_its_range_is_refused_naming_the_key_and_limits(key, value):
    low, high = RANGES[key]
    config = Config()
    kind_is_int = isinstance(BASE.get(key), int)
    if kind_is_int and not isinstance(value, int):
        value = int(value) if math.isfinite(value) else 10**40
    try:
        config.set(key, value)
    except ConfigError as e:
        if not low <= value <= high:  # the range's words, or the struct's finer ones
            assert str(e).startswith(key), str(e)
            if "gtsom_nav.config.ranges" in str(e):
                assert f"must be in {range_text((low, high))}" in str(e), str(e)
        return
    assert low <= value <= high
    accepted_is_valid(config)


shorthand = st.one_of(st.none(), st.integers(min_value=1, max_value=5))


@given(
    episodes=shorthand,
    overrides=st.lists(st.tuples(keys, values).map("=".join), max_size=3),
)
@example(episodes=2, overrides=["run.episodes=99999999999999999999999"])
@example(episodes=None, overrides=["run.episodes=99999999999999999999999"])
def test_command_line_options_give_a_valid_config_or_a_config_error(episodes, overrides):
    args = argparse.Namespace(
        config=None, preset=None, maze=None, episodes=episodes, seed=None, overrides=overrides
    )
    try:
        config = config_from_args(args)
    except ConfigError:
        return
    accepted_is_valid(config)
    if episodes is not None:
        assert config.run.episodes == episodes
