"""One configuration for every level of gtsom-nav: a TOML file, named presets, overrides.

A config has one section per level, each backed by a params struct::

    [world]        WorldParams        the robot, its range sensors and odometry noise, actions,
                                      rewards, the step cap (execution level)
    [gtsom]        GtsomParams        the GTSOM network (DESIGN.md §2-3)
    [mapper]       GridMapperParams   the occupancy grid and localization
    [state_space]  StateSpaceParams   state identification (DESIGN.md §4)
    [q_learning]   QLearnerParams     Q-learning (DESIGN.md §5), Q(lambda), the count bonus
    [exploration]  ExplorationParams  learning-only exploration bonuses from the map (frontier)
    [run]          RunParams          the experiment around the agent: episodes, seed

Defaults live in one place, the structs: a section's keys, types, documentation and built-in
defaults are read from a default instance of its struct (the C++ structs bound in
:mod:`gtsom_nav._core`, whose docstrings are the ``///`` comments), never retyped here. A
section whose struct is not bound in this build is listed in :data:`SECTIONS` but unavailable:
it appears by itself once ``_core`` binds the struct of that name. A field that is itself a
params struct is a sub-table, ``[section.sub]``, and its keys are ``section.sub.field``.

Presets are TOML files in ``gtsom_nav/presets/``; each may start from another with a top-level
``preset = "NAME"``:

- ``paper``: the literal reading of DESIGN.md §2-6, every value of §3 written out;
- ``default``: ``paper`` plus the working choices of DESIGN.md §8 implemented so far (a heading
  in the state's anchor; new states inherit the Q-values of the nearest state within R);
- ``grid``: ``default`` with the fixed (x, y, heading) grid states, the planning baseline.

A config file has the same form. The keys it leaves out come from its preset, ``default``
unless it says otherwise. ``Config.to_toml()`` writes every key, so a saved config repeats a
run exactly. Overrides are ``"section.key=value"`` strings (``--set gtsom.a_T=0.85``), parsed
by the key's type. The paper's symbols are accepted as aliases (:data:`ALIASES`).

Every refusal is a :class:`ConfigError` (a ``ValueError``) that names the key, as written, and
why, and for a file the file.
"""

from __future__ import annotations

import dataclasses
import difflib
import json
import math
import os
import sys
import tempfile
import textwrap
from collections.abc import Iterable, Mapping
from importlib import resources
from pathlib import Path
from typing import Any

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python < 3.11 only
    import tomli as tomllib

from gtsom_nav import _core

__all__ = [
    "ALIASES",
    "SECTIONS",
    "Config",
    "ConfigError",
    "RunParams",
    "Section",
]


class ConfigError(ValueError):
    """A config file, preset, override or value was refused.

    ``key`` is the offending key as it was written (``"gtsom.a_T"``), or ``None``;
    ``path`` the file it came from, or ``None``; ``reason`` the why alone.
    """

    def __init__(self, reason: str, *, key: str | None = None, path: str | None = None):
        self.reason = reason
        self.key = key
        self.path = path
        where = ": ".join(p for p in (path, key) if p)
        super().__init__(f"{where}: {reason}" if where else reason)


# ---- the run section: no C++ struct yet ------------------------------------------------


def _doc(text: str) -> dict[str, str]:
    return {"doc": text}


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


@dataclasses.dataclass
class RunParams:
    """Parameters of one run (the experiment around the agent).

    A Python struct until the C++ Experiment binds its own; then its ``Section`` names that
    struct instead, and this class goes.
    """

    episodes: int = dataclasses.field(default=150, metadata=_doc("episodes per run; >= 1"))
    seed: int = dataclasses.field(
        default=0,
        metadata=_doc("master seed: every random generator of a run derives from it; >= 0"),
    )
    maze: str = dataclasses.field(
        default="cross",
        metadata=_doc("a built-in maze name, an ASCII maze file (.txt) or a ROS map (.yaml)"),
    )
    eval_every: int = dataclasses.field(
        default=10,
        metadata=_doc(
            "learning episodes between greedy evaluations (evaluation.csv; the last episode "
            "is always followed by one); 0 = never; >= 0"
        ),
    )
    eval_episodes_per_start: int = dataclasses.field(
        default=1,
        metadata=_doc("greedy evaluation episodes per start pose of the maze, each; >= 1"),
    )

    def validate(self) -> None:
        """Raise ValueError naming the first bad field."""
        if not (isinstance(self.episodes, int) and self.episodes >= 1):
            raise ValueError(f"RunParams.episodes must be >= 1, got {self.episodes!r}")
        if not (isinstance(self.seed, int) and 0 <= self.seed < 2**64):
            raise ValueError(f"RunParams.seed must be in [0, 2**64), got {self.seed!r}")
        if not (isinstance(self.maze, str) and self.maze):
            raise ValueError(f"RunParams.maze must be a non-empty string, got {self.maze!r}")
        if not (_is_int(self.eval_every) and self.eval_every >= 0):
            raise ValueError(
                f"RunParams.eval_every must be an integer >= 0 (0 = never), got {self.eval_every!r}"
            )
        if not (_is_int(self.eval_episodes_per_start) and self.eval_episodes_per_start >= 1):
            raise ValueError(
                "RunParams.eval_episodes_per_start must be an integer >= 1, got "
                f"{self.eval_episodes_per_start!r}"
            )


# ---- the section registry ----------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Section:
    """One section of the config: its name, its params struct, a line of documentation.

    ``params`` is the name of a struct bound in :mod:`gtsom_nav._core` (looked up when used,
    so a struct bound later is picked up without a change here) or a Python class. Either must
    default-construct, expose its fields as attributes (def_readwrite properties, or dataclass
    fields) and have ``validate()`` raising ValueError naming the field.
    """

    name: str
    params: str | type
    doc: str

    def params_type(self) -> type | None:
        """The struct, or None when this build does not bind it."""
        if isinstance(self.params, str):
            return getattr(_core, self.params, None)
        return self.params


#: Every section, in file order. To add a level, name its bound struct here.
SECTIONS: tuple[Section, ...] = (
    # WorldParams holds the range sensors and the odometry noise too: no sections of their own.
    Section(
        "world", "WorldParams", "the robot, sensors, noise, actions, rewards (execution level)"
    ),
    Section("gtsom", "GtsomParams", "the GTSOM network (clustering level, DESIGN.md §2-3)"),
    Section("mapper", "GridMapperParams", "the occupancy grid and localization"),
    Section("state_space", "StateSpaceParams", "state identification (DESIGN.md §4)"),
    Section("q_learning", "QLearnerParams", "Q-learning (planning level, DESIGN.md §5)"),
    Section(
        "exploration",
        "ExplorationParams",
        "learning-only exploration bonuses from the map (issue 6); never in a recorded reward",
    ),
    Section("run", RunParams, "the experiment: episodes and seed"),
)

#: The paper's symbols, accepted wherever a key is: ``section -> {alias: field}``.
ALIASES: dict[str, dict[str, str]] = {
    "gtsom": {"a_T": "activity_threshold", "h_T": "habituation_threshold", "I_max": "max_edge_age"},
    "state_space": {"R": "radius"},
    # "lambda" is a Python keyword, hence the field's name; the alias is the usual symbol.
    "q_learning": {"lr": "learning_rate", "gamma_Q": "discount", "lambda": "trace_decay"},
}

#: Top-level keys of a file (outside every section).
_TOP_LEVEL_KEYS = ("preset",)

_PRESET_PACKAGE = "gtsom_nav"  # presets/*.toml inside the package


@dataclasses.dataclass(frozen=True)
class _Field:
    name: str
    kind: str  # "bool" | "int" | "float" | "str" | "enum" | "struct"
    default: Any
    doc: str
    type: type | None = None  # the enum type, or the nested params struct


def _is_enum_type(t: type) -> bool:
    return isinstance(getattr(t, "__members__", None), Mapping)


def _field_names_docs(params_type: type) -> list[tuple[str, str]]:
    if dataclasses.is_dataclass(params_type):
        return [(f.name, f.metadata.get("doc", "")) for f in dataclasses.fields(params_type)]
    return [
        (name, attr.__doc__ or "")
        for name, attr in vars(params_type).items()
        if isinstance(attr, property) and attr.fset is not None
    ]


def _is_params_type(t: type) -> bool:
    """A nested params struct: fields as attributes and a validate() of its own."""
    return callable(getattr(t, "validate", None)) and bool(_field_names_docs(t))


def _kind_of(value: Any) -> str | None:
    if isinstance(value, bool):
        return "bool"
    if _is_enum_type(type(value)):
        return "enum"
    if isinstance(value, int):
        return "int"
    if isinstance(value, float):
        return "float"
    if isinstance(value, str):
        return "str"
    if _is_params_type(type(value)):
        return "struct"
    return None


_FIELDS_CACHE: dict[type, tuple[_Field, ...]] = {}


def _fields_of(label: str, params_type: type) -> tuple[_Field, ...]:
    """The fields of a params struct, from a default instance, in definition order."""
    cached = _FIELDS_CACHE.get(params_type)
    if cached is not None:
        return cached
    default = params_type()
    fields = []
    for name, doc in _field_names_docs(params_type):
        value = getattr(default, name)
        kind = _kind_of(value)
        if kind is None:
            raise TypeError(
                f"{label}.{name}: a {type(value).__name__} field cannot be configured; config "
                "fields are bool, int, float, str, enum or a nested params struct"
            )
        if kind == "struct":
            _fields_of(f"{label}.{name}", type(value))  # refuse unsupported fields early
        typ = type(value) if kind in ("enum", "struct") else None
        fields.append(_Field(name, kind, value, " ".join(doc.split()), typ))
    result = tuple(fields)
    _FIELDS_CACHE[params_type] = result
    return result


def _leaf_paths(label: str, params_type: type) -> list[tuple[str, ...]]:
    """Every scalar field as a path of names, scalars before sub-tables (TOML's order)."""
    fields = _fields_of(label, params_type)
    paths = [(f.name,) for f in fields if f.kind != "struct"]
    for f in fields:
        if f.kind == "struct":
            assert f.type is not None
            paths += [(f.name, *rest) for rest in _leaf_paths(f"{label}.{f.name}", f.type)]
    return paths


def _available_sections() -> list[Section]:
    return [s for s in SECTIONS if s.params_type() is not None]


def _section(name: str, *, key: str | None = None, path: str | None = None) -> Section:
    for s in SECTIONS:
        if s.name == name:
            if s.params_type() is None:
                raise ConfigError(
                    f"section [{name}] is not available in this build yet "
                    f"(gtsom_nav._core has no {s.params})",
                    key=key or name,
                    path=path,
                )
            return s
    known = ", ".join(s.name for s in _available_sections())
    hint = _did_you_mean(name, [s.name for s in SECTIONS])
    raise ConfigError(f"unknown section [{name}]{hint}; known: {known}", key=key or name, path=path)


def _did_you_mean(word: str, choices: Iterable[str]) -> str:
    choices = list(choices)
    close = difflib.get_close_matches(word, choices, n=1, cutoff=0.6)
    if not close:
        lowered = {c.lower(): c for c in choices}
        if word.lower() in lowered:
            close = [lowered[word.lower()]]
    return f" (did you mean {close[0]!r}?)" if close else ""


def _resolve_field(
    label: str, key: str, params_type: type, *, aliases: Mapping[str, str], path: str | None
) -> _Field:
    """The field named ``key`` (or its alias) of a struct; ``label`` is its table, for errors."""
    fields = _fields_of(label, params_type)
    by_name = {f.name: f for f in fields}
    if key in by_name:
        return by_name[key]
    if key in aliases:
        return by_name[aliases[key]]
    alias_text = f" (aliases: {', '.join(aliases)})" if aliases else ""
    raise ConfigError(
        f"unknown key{_did_you_mean(key, [*by_name, *aliases])}; known: "
        f"{', '.join(by_name)}{alias_text}",
        key=f"{label}.{key}",
        path=path,
    )


# ---- values --------------------------------------------------------------------------------

_TRUE = {"true", "1", "yes", "on"}
_FALSE = {"false", "0", "no", "off"}


def _enum_names(enum_type: type) -> list[str]:
    return list(enum_type.__members__)


def _enum_from_name(enum_type: type, text: str) -> Any | None:
    def norm(s: str) -> str:
        return s.replace("_", "").replace("-", "").lower()

    for name, member in enum_type.__members__.items():
        if norm(name) == norm(text):
            return member
    return None


def _coerce(field: _Field, value: Any) -> Any:
    """A TOML or Python value checked against the field's type; raises ValueError(why)."""
    got = f"{value!r} ({type(value).__name__})"
    if field.kind == "bool":
        if isinstance(value, bool):
            return value
        raise ValueError(f"expected true or false, got {got}")
    if field.kind == "int":
        if isinstance(value, int) and not isinstance(value, bool):
            return value
        raise ValueError(f"expected an integer, got {got}")
    if field.kind == "float":
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return float(value)
        raise ValueError(f"expected a number, got {got}")
    if field.kind == "str":
        if isinstance(value, str):
            return value
        raise ValueError(f"expected a string, got {got}")
    if field.kind == "struct":
        raise ValueError(f"is a table of settings ([...{field.name}]), not a value; got {got}")
    assert field.type is not None  # enum: a member, or its name
    if isinstance(value, field.type):
        return value
    if isinstance(value, str):
        member = _enum_from_name(field.type, value)
        if member is not None:
            return member
    raise ValueError(f"expected one of {', '.join(_enum_names(field.type))}, got {got}")


def _parse_text(field: _Field, text: str) -> Any:
    """An override's value text parsed by the field's type; raises ValueError(why)."""
    raw = text.strip()
    if len(raw) >= 2 and raw[0] == raw[-1] and raw[0] in "\"'":
        raw = raw[1:-1]
    if field.kind == "bool":
        if raw.lower() in _TRUE:
            return True
        if raw.lower() in _FALSE:
            return False
        raise ValueError(f"expected true or false, got {text!r}")
    if field.kind == "int":
        try:
            return int(raw, 10)
        except ValueError:
            raise ValueError(f"expected an integer, got {text!r}") from None
    if field.kind == "float":
        try:
            return float(raw)
        except ValueError:
            raise ValueError(f"expected a number, got {text!r}") from None
    return _coerce(field, raw)  # str, enum, struct (refused)


def _to_toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if _is_enum_type(type(value)):
        return json.dumps(value.name)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    return json.dumps(value, ensure_ascii=False)


def _plain(value: Any) -> Any:
    return value.name if _is_enum_type(type(value)) else value


def _struct_to_dict(label: str, params: Any) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for f in _fields_of(label, type(params)):
        value = getattr(params, f.name)
        out[f.name] = (
            _struct_to_dict(f"{label}.{f.name}", value) if f.kind == "struct" else _plain(value)
        )
    return out


def _copy_struct(label: str, source: Any, target: Any) -> None:
    for f in _fields_of(label, type(source)):
        if f.kind == "struct":
            _copy_struct(f"{label}.{f.name}", getattr(source, f.name), getattr(target, f.name))
        else:
            setattr(target, f.name, getattr(source, f.name))


# ---- the config ---------------------------------------------------------------------------


class Config:
    """Every parameter of every level, validated.

    ``Config()`` is the ``default`` preset; ``Config.preset(name)`` another preset;
    ``Config.load(path)`` a file; ``Config.builtin()`` the structs' own defaults. Sections are
    attributes holding the params structs (``cfg.gtsom`` is a ``GtsomParams``, ready to pass
    to ``Gtsom``). They are live objects: change values with :meth:`set` or :meth:`override`
    (checked), or edit the struct and call :meth:`validate`.
    """

    def __init__(self, preset: str | None = "default") -> None:
        """The named preset (``None``: the structs' built-in defaults)."""
        self._sections: dict[str, Any] = {}
        self._written: dict[tuple[str, ...], str] = {}  # field path -> key as the user wrote it
        self.preset_name: str | None = None
        for section in _available_sections():
            self._sections[section.name] = section.params_type()()  # type: ignore[misc]
        if preset is not None:
            self._apply_preset(preset, chain=())

    # ---- constructors -------------------------------------------------------------------

    @classmethod
    def builtin(cls) -> Config:
        """The structs' own defaults, no preset applied."""
        return cls(preset=None)

    @classmethod
    def preset(cls, name: str) -> Config:
        """A named preset (see :meth:`presets`)."""
        return cls(preset=name)

    @staticmethod
    def presets() -> list[str]:
        """Names of the built-in presets."""
        root = resources.files(_PRESET_PACKAGE).joinpath("presets")
        return sorted(p.name[: -len(".toml")] for p in root.iterdir() if p.name.endswith(".toml"))

    @classmethod
    def load(cls, path: str | os.PathLike[str], overrides: Iterable[str] = ()) -> Config:
        """Read a TOML file (what it leaves out comes from its ``preset``, ``default`` unless it
        names another), then apply ``"key=value"`` overrides."""
        source = os.fspath(path)
        try:
            text = Path(source).read_bytes().decode("utf-8")
        except FileNotFoundError:
            raise ConfigError("no such file", path=source) from None
        except (OSError, UnicodeDecodeError) as e:
            raise ConfigError(f"cannot read: {e}", path=source) from None
        return cls.from_toml(text, source=source).apply(overrides)

    @classmethod
    def from_toml(cls, text: str, *, source: str | None = None) -> Config:
        """Parse TOML text (as :meth:`load`, ``source`` naming it in errors)."""
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise ConfigError(f"invalid TOML: {e}", path=source) from None
        return cls.from_dict(data, source=source)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], *, source: str | None = None) -> Config:
        """A config from ``{"preset": ..., section: {key: value}}`` (as a TOML file reads)."""
        config = cls(preset=None)
        config._apply_mapping(data, source=source, default_base="default", chain=())
        return config

    # ---- reading and writing values -----------------------------------------------------

    def __getattr__(self, name: str) -> Any:
        sections = self.__dict__.get("_sections", {})
        if name in sections:
            return sections[name]
        raise AttributeError(f"Config has no section or attribute {name!r}")

    def __getitem__(self, name: str) -> Any:
        """The params struct of a section (``cfg["gtsom"]``)."""
        _section(name)
        return self._sections[name]

    def sections(self) -> list[str]:
        """Names of the sections this build has, in file order."""
        return list(self._sections)

    def keys(self) -> list[str]:
        """Every key as ``"section.field"`` (``"section.sub.field"`` in a sub-table)."""
        return [
            ".".join((name, *p))
            for name, params in self._sections.items()
            for p in _leaf_paths(name, type(params))
        ]

    def get(self, key: str) -> Any:
        """The value of ``"section.field"`` (aliases accepted)."""
        owner, field, _ = self._locate(key, path=None)
        return getattr(owner, field.name)

    def set(self, key: str, value: Any) -> Config:
        """Set ``"section.field"`` (aliases accepted) to a value of its type, or to a string
        parsed by its type; the section is validated. Returns self."""
        owner, field, names = self._locate(key, path=None)
        try:
            if isinstance(value, str) and field.kind not in ("str", "enum"):
                value = _parse_text(field, value)
            value = _coerce(field, value)
        except ValueError as e:
            raise ConfigError(str(e), key=key) from None
        self._assign(owner, field, value, names=names, written=key, path=None)
        self._validate_section(names[0], path=None)
        return self

    def override(self, assignment: str) -> Config:
        """Apply one ``"section.key=value"`` override (the command line's ``--set``)."""
        key, sep, value = assignment.partition("=")
        key = key.strip()
        if not sep or not key:
            raise ConfigError(f"an override is section.key=value, got {assignment!r}")
        if not value.strip():
            raise ConfigError("empty value", key=key)
        return self.set(key, value)

    def apply(self, overrides: Iterable[str]) -> Config:
        """Apply ``"section.key=value"`` overrides in order. Returns self."""
        if isinstance(overrides, str):
            overrides = [overrides]
        for assignment in overrides:
            self.override(assignment)
        return self

    def validate(self) -> Config:
        """Validate every section (after editing the structs directly). Returns self."""
        for section in self._sections:
            self._validate_section(section, path=None)
        return self

    def copy(self) -> Config:
        """An independent copy."""
        other = Config(preset=None)
        other.preset_name = self.preset_name
        for name, params in self._sections.items():
            _copy_struct(name, params, other._sections[name])
        return other

    def to_dict(self) -> dict[str, dict[str, Any]]:
        """``{section: {field: value}}`` with enums as their names and sub-tables as dicts
        (what TOML holds)."""
        return {name: _struct_to_dict(name, params) for name, params in self._sections.items()}

    def to_toml(self, *, comments: bool = True) -> str:
        """Every key of every section, as TOML that :meth:`from_toml` reads back equal. With
        comments, each key's documentation, its alias, and its built-in default where the
        value differs."""
        lines: list[str] = []
        if comments:
            lines += [
                "# gtsom-nav configuration: every parameter of every level.",
                "# Load it with gtsom_nav.Config.load(path); override with section.key=value.",
            ]
        if self.preset_name is not None:
            if comments:
                lines.append("# Keys missing from this file would come from this preset:")
            lines.append(f"preset = {json.dumps(self.preset_name)}")
        for section in SECTIONS:
            if section.name not in self._sections:
                if comments:
                    lines += ["", f"# [{section.name}]: {section.doc} (not in this build yet)"]
                continue
            header = f"# ---- {section.name}: {section.doc}" if comments else None
            aliases = {v: k for k, v in ALIASES.get(section.name, {}).items()}
            self._table_lines(
                lines, section.name, self._sections[section.name], header, aliases, comments
            )
        return "\n".join(lines) + "\n"

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write :meth:`to_toml` atomically (a temporary file in the same folder, then a
        rename): a crash never leaves a truncated file."""
        target = Path(path)
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                f.write(self.to_toml())
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, target)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Config):
            return NotImplemented
        return self.to_dict() == other.to_dict()

    __hash__ = None  # type: ignore[assignment]

    def __str__(self) -> str:
        return self.to_toml()

    def __repr__(self) -> str:
        return f"Config(preset={self.preset_name!r}, sections={self.sections()})"

    # ---- internals ------------------------------------------------------------------------

    @staticmethod
    def _table_lines(
        lines: list[str],
        label: str,
        params: Any,
        header: str | None,
        aliases: Mapping[str, str],
        comments: bool,
    ) -> None:
        lines.append("")
        if header:
            lines.append(header)
        lines.append(f"[{label}]")
        fields = _fields_of(label, type(params))
        for f in fields:
            if f.kind == "struct":
                continue
            value = getattr(params, f.name)
            if comments:
                note = f.doc or f.name
                if f.kind == "enum":
                    assert f.type is not None
                    note += f" (one of {', '.join(_enum_names(f.type))})"
                if f.name in aliases:
                    note += f" [alias {aliases[f.name]}]"
                if value != f.default:
                    note += f" [built-in default: {_to_toml_value(f.default)}]"
                lines += textwrap.wrap(
                    note, width=98, initial_indent="# ", subsequent_indent="#   "
                )
            lines.append(f"{f.name} = {_to_toml_value(value)}")
        for f in fields:  # sub-tables after every scalar key of this table
            if f.kind == "struct":
                assert f.type is not None
                what = (f.type.__doc__ or "").strip().splitlines()
                sub_header = f"# ---- {label}.{f.name}: {what[0] if what else f.doc}"
                sub_header = sub_header if comments else None
                Config._table_lines(
                    lines, f"{label}.{f.name}", getattr(params, f.name), sub_header, {}, comments
                )

    def _locate(self, key: str, *, path: str | None) -> tuple[Any, _Field, tuple[str, ...]]:
        """The struct that owns a key's field, the field, and its path of names."""
        parts = key.split(".")
        if len(parts) < 2 or not all(parts):
            raise ConfigError("a key is section.field, e.g. gtsom.a_T", key=key, path=path)
        _section(parts[0], key=key, path=path)
        owner = self._sections[parts[0]]
        names = [parts[0]]
        aliases: Mapping[str, str] = ALIASES.get(parts[0], {})
        for i, part in enumerate(parts[1:], start=1):
            label = ".".join(parts[:i])
            field = _resolve_field(label, part, type(owner), aliases=aliases, path=path)
            names.append(field.name)
            if i == len(parts) - 1:
                if field.kind == "struct":
                    raise ConfigError(
                        f"is a table of settings; name one of its keys, e.g. {key}."
                        f"{_fields_of(key, field.type)[0].name}",  # type: ignore[arg-type]
                        key=key,
                        path=path,
                    )
                return owner, field, tuple(names)
            if field.kind != "struct":
                raise ConfigError(f"{label}.{part} is a value, not a table", key=key, path=path)
            owner = getattr(owner, field.name)
            aliases = {}
        raise AssertionError("unreachable")

    def _assign(
        self,
        owner: Any,
        field: _Field,
        value: Any,
        *,
        names: tuple[str, ...],
        written: str,
        path: str | None,
    ) -> None:
        try:
            setattr(owner, field.name, value)
        except (TypeError, ValueError) as e:  # e.g. an int too large for the C++ field
            raise ConfigError(f"cannot take {value!r}: {e}", key=written, path=path) from None
        self._written[names] = written

    def _validate_section(self, section: str, *, path: str | None) -> None:
        params = self._sections[section]
        try:
            params.validate()
        except ValueError as e:
            message = str(e)
            head, _, why = message.partition(" ")
            names = self._field_path_in_message(section, params, head)
            if names is None:
                raise ConfigError(message, key=section, path=path) from None
            written = self._written.get(names, ".".join(names))
            canonical = ".".join(names)
            key = written if written == canonical else f"{written} ({names[-1]})"
            raise ConfigError(why or message, key=key, path=path) from None

    @staticmethod
    def _field_path_in_message(section: str, params: Any, head: str) -> tuple[str, ...] | None:
        """The field a struct's validate() message names, as "Struct.field", "Struct.sub.field"
        or "sub.field"; None if it names none."""
        parts = head.rstrip(":").split(".")
        if parts and parts[0] == type(params).__name__:
            parts = parts[1:]
        names = [section]
        params_type: type = type(params)
        for part in parts:
            by_name = {f.name: f for f in _fields_of(".".join(names), params_type)}
            field = by_name.get(part)
            if field is None:
                return None
            names.append(part)
            if field.kind != "struct":
                return tuple(names)
            assert field.type is not None
            params_type = field.type
        return None

    def _apply_preset(self, name: str, *, chain: tuple[str, ...]) -> None:
        if name in chain:
            raise ConfigError(f"presets start from each other in a loop: {' -> '.join(chain)}")
        if name not in self.presets():
            hint = _did_you_mean(name, self.presets())
            raise ConfigError(
                f"unknown preset {name!r}{hint}; known: {', '.join(self.presets())}", key="preset"
            )
        source = f"preset {name!r}"
        presets = resources.files(_PRESET_PACKAGE).joinpath("presets")
        text = presets.joinpath(f"{name}.toml").read_text("utf-8")
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise ConfigError(f"invalid TOML: {e}", path=source) from None
        self._apply_mapping(data, source=source, default_base=None, chain=(*chain, name))
        self.preset_name = name

    def _apply_mapping(
        self,
        data: Mapping[str, Any],
        *,
        source: str | None,
        default_base: str | None,
        chain: tuple[str, ...],
    ) -> None:
        base = data.get("preset", default_base)
        if base is not None:
            if not isinstance(base, str):
                raise ConfigError(
                    f"expected a preset name, got {base!r}", key="preset", path=source
                )
            try:
                self._apply_preset(base, chain=chain)
            except ConfigError as e:
                if e.path is None and source is not None:
                    raise ConfigError(e.reason, key=e.key, path=source) from None
                raise
        touched: list[str] = []
        for section_name, table in data.items():
            if section_name in _TOP_LEVEL_KEYS:
                continue
            if not isinstance(table, Mapping):
                if section_name in {s.name for s in SECTIONS}:
                    raise ConfigError("expected a [section] table", key=section_name, path=source)
                raise ConfigError(
                    f"unknown top-level key{_did_you_mean(section_name, _TOP_LEVEL_KEYS)}; a "
                    f"file holds {', '.join(_TOP_LEVEL_KEYS)} and [section] tables",
                    key=section_name,
                    path=source,
                )
            _section(section_name, path=source)
            self._apply_table(
                self._sections[section_name],
                table,
                names=(section_name,),
                aliases=ALIASES.get(section_name, {}),
                source=source,
            )
            touched.append(section_name)
        for section_name in touched:
            self._validate_section(section_name, path=source)

    def _apply_table(
        self,
        owner: Any,
        table: Mapping[str, Any],
        *,
        names: tuple[str, ...],
        aliases: Mapping[str, str],
        source: str | None,
    ) -> None:
        label = ".".join(names)
        seen: dict[str, str] = {}
        for key, value in table.items():
            written = f"{label}.{key}"
            field = _resolve_field(label, key, type(owner), aliases=aliases, path=source)
            if field.name in seen:
                raise ConfigError(
                    f"given twice (also as {seen[field.name]!r})", key=written, path=source
                )
            seen[field.name] = key
            if field.kind == "struct":
                if not isinstance(value, Mapping):
                    raise ConfigError(
                        f"expected a table of settings ([{written}]), got {value!r}",
                        key=written,
                        path=source,
                    )
                self._apply_table(
                    getattr(owner, field.name),
                    value,
                    names=(*names, field.name),
                    aliases={},
                    source=source,
                )
                continue
            if isinstance(value, Mapping):
                raise ConfigError("expected a value, got a table", key=written, path=source)
            try:
                coerced = _coerce(field, value)
            except ValueError as e:
                raise ConfigError(str(e), key=written, path=source) from None
            self._assign(
                owner, field, coerced, names=(*names, field.name), written=written, path=source
            )
