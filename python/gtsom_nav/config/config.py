"""The :class:`Config` class: every parameter of every level, from presets, files and
overrides (the package docstring of :mod:`gtsom_nav.config` describes the format). The field
machinery is :mod:`~gtsom_nav.config.fields`, the sections :mod:`~gtsom_nav.config.schema`."""

from __future__ import annotations

import json
import os
import sys
from collections.abc import Iterable, Mapping
from importlib import resources
from pathlib import Path
from typing import Any

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python < 3.11 only
    import tomli as tomllib

from gtsom_nav.config import schema
from gtsom_nav.config.experimental import experimental_lines, key_comment_lines
from gtsom_nav.config.fields import (
    Field,
    coerce,
    copy_struct,
    did_you_mean,
    enum_names,
    fields_of,
    leaf_paths,
    parse_text,
    struct_to_dict,
    to_toml_value,
)
from gtsom_nav.config.ranges import range_of, range_text
from gtsom_nav.config.schema import (
    ALIASES,
    EXPERIMENTAL,
    EXPERIMENTAL_TABLE,
    PRESET_PACKAGE,
    TOP_LEVEL_KEYS,
    ConfigError,
    available_sections,
    find_section,
    resolve_field,
)
from gtsom_nav.io.files import atomic_write

__all__ = ["Config"]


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
        for section in available_sections():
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
        root = resources.files(PRESET_PACKAGE).joinpath("presets")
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
        find_section(name)
        return self._sections[name]

    def sections(self) -> list[str]:
        """Names of the sections this build has, in file order."""
        return list(self._sections)

    def keys(self) -> list[str]:
        """Every key as ``"section.field"`` (``"section.sub.field"`` in a sub-table)."""
        return [
            ".".join((name, *p))
            for name, params in self._sections.items()
            for p in leaf_paths(name, type(params))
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
                value = parse_text(field, value)
            value = coerce(field, value)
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
            copy_struct(name, params, other._sections[name])
        return other

    def to_dict(self) -> dict[str, dict[str, Any]]:
        """``{section: {field: value}}`` with enums as their names and sub-tables as dicts
        (what TOML holds)."""
        return {name: struct_to_dict(name, params) for name, params in self._sections.items()}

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
        for section in schema.SECTIONS:
            if section.name not in self._sections:
                if comments:
                    lines += ["", f"# [{section.name}]: {section.doc} (not in this build yet)"]
                continue
            header = f"# ---- {section.name}: {section.doc}" if comments else None
            aliases = {v: k for k, v in ALIASES.get(section.name, {}).items()}
            self._table_lines(
                lines, section.name, self._sections[section.name], header, aliases, comments
            )
        lines += experimental_lines(self._sections, comments)
        return "\n".join(lines) + "\n"

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write :meth:`to_toml` atomically and durably (a temporary file in the same folder,
        fsynced, then a rename): a crash never leaves a truncated file."""
        atomic_write(path, self.to_toml(), durable=True)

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
        fields = fields_of(label, type(params))
        for f in fields:
            if f.kind == "struct":
                continue
            if f"{label}.{f.name}" in EXPERIMENTAL:
                continue  # written in [experimental.SECTION] (_experimental_lines)
            value = getattr(params, f.name)
            if comments:
                note = f.doc or f.name
                if f.kind == "enum":
                    assert f.type is not None
                    note += f" (one of {', '.join(enum_names(f.type))})"
                # The bracketed notes stay on one line each ("\0": a space not to break at).
                if f.name in aliases:
                    note += " " + f"[alias {aliases[f.name]}]".replace(" ", "\0")
                lines += key_comment_lines(note, f"{label}.{f.name}", f, value)
            lines.append(f"{f.name} = {to_toml_value(value)}")
        for f in fields:  # sub-tables after every scalar key of this table
            if f.kind == "struct":
                assert f.type is not None
                what = (f.type.__doc__ or "").strip().splitlines()
                title = f"# ---- {label}.{f.name}: {what[0] if what else f.doc}"
                sub_header = title if comments else None
                Config._table_lines(
                    lines, f"{label}.{f.name}", getattr(params, f.name), sub_header, {}, comments
                )

    def _locate(self, key: str, *, path: str | None) -> tuple[Any, Field, tuple[str, ...]]:
        """The struct that owns a key's field, the field, and its path of names."""
        parts = key.split(".")
        if len(parts) < 2 or not all(parts):
            raise ConfigError("a key is section.field, e.g. gtsom.a_T", key=key, path=path)
        find_section(parts[0], key=key, path=path)
        owner = self._sections[parts[0]]
        names = [parts[0]]
        aliases: Mapping[str, str] = ALIASES.get(parts[0], {})
        for i, part in enumerate(parts[1:], start=1):
            label = ".".join(parts[:i])
            field = resolve_field(label, part, type(owner), aliases=aliases, path=path)
            names.append(field.name)
            if i == len(parts) - 1:
                if field.kind == "struct":
                    raise ConfigError(
                        f"is a table of settings; name one of its keys, e.g. {key}."
                        f"{fields_of(key, field.type)[0].name}",  # type: ignore[arg-type]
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
        field: Field,
        value: Any,
        *,
        names: tuple[str, ...],
        written: str,
        path: str | None,
    ) -> None:
        limits = range_of(".".join(names)) if field.kind in ("int", "float") else None
        if limits is not None and not limits[0] <= value <= limits[1]:  # NaN fails too
            self._refuse_out_of_range(owner, field, value, limits, names, written, path)
        try:
            setattr(owner, field.name, value)
        except (TypeError, ValueError) as e:  # e.g. an int too large for the C++ field
            raise ConfigError(f"cannot take {value!r}: {e}", key=written, path=path) from None
        self._written[names] = written

    def _refuse_out_of_range(
        self,
        owner: Any,
        field: Field,
        value: Any,
        limits: tuple[Any, Any],
        names: tuple[str, ...],
        written: str,
        path: str | None,
    ) -> None:
        """Raise ConfigError for a value outside its key's range: the struct's own message
        when its validate() refuses the value too (it names the finer condition, e.g. an open
        bound), else the range's. The field keeps its previous value either way."""
        canonical = ".".join(names)
        key = written if written == canonical else f"{written} ({names[-1]})"
        previous = getattr(owner, field.name)
        try:
            setattr(owner, field.name, value)
        except (TypeError, ValueError, OverflowError):
            pass  # too large for the C++ field: the range says what it takes
        else:
            try:
                self._written[names] = written  # the struct's message names the key as written
                self._validate_section(names[0], path=path)
            except ConfigError as e:
                if e.key == key:  # about this key: the struct's words; else about another one
                    raise
            finally:
                setattr(owner, field.name, previous)
        raise ConfigError(
            f"must be in {range_text(limits)} (gtsom_nav.config.ranges), got {value!r}",
            key=key,
            path=path,
        )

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
            by_name = {f.name: f for f in fields_of(".".join(names), params_type)}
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
            hint = did_you_mean(name, self.presets())
            raise ConfigError(
                f"unknown preset {name!r}{hint}; known: {', '.join(self.presets())}", key="preset"
            )
        source = f"preset {name!r}"
        presets = resources.files(PRESET_PACKAGE).joinpath("presets")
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
            if section_name in TOP_LEVEL_KEYS:
                continue
            if section_name == EXPERIMENTAL_TABLE:
                touched += self._apply_experimental(table, source=source)
                continue
            if not isinstance(table, Mapping):
                if section_name in {s.name for s in schema.SECTIONS}:
                    raise ConfigError("expected a [section] table", key=section_name, path=source)
                raise ConfigError(
                    f"unknown top-level key{did_you_mean(section_name, TOP_LEVEL_KEYS)}; a "
                    f"file holds {', '.join(TOP_LEVEL_KEYS)} and [section] tables",
                    key=section_name,
                    path=source,
                )
            find_section(section_name, path=source)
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

    def _apply_experimental(self, data: Any, *, source: str | None) -> list[str]:
        """``[experimental.SECTION]`` tables: each key must be one of schema.EXPERIMENTAL.
        Returns the sections touched."""
        if not isinstance(data, Mapping):
            raise ConfigError(
                "expected [experimental.SECTION] tables", key=EXPERIMENTAL_TABLE, path=source
            )
        touched = []
        for section_name, table in data.items():
            label = f"{EXPERIMENTAL_TABLE}.{section_name}"
            if not isinstance(table, Mapping):
                raise ConfigError("expected a table of keys", key=label, path=source)
            find_section(section_name, key=label, path=source)
            for key in table:
                field = resolve_field(
                    section_name,
                    key,
                    type(self._sections[section_name]),
                    aliases=ALIASES.get(section_name, {}),
                    path=source,
                )
                if f"{section_name}.{field.name}" not in EXPERIMENTAL:
                    known = ", ".join(sorted(EXPERIMENTAL))
                    raise ConfigError(
                        f"not an experimental key: give it in [{section_name}] (experimental: "
                        f"{known})",
                        key=f"{label}.{key}",
                        path=source,
                    )
            self._apply_table(
                self._sections[section_name],
                table,
                names=(section_name,),
                aliases=ALIASES.get(section_name, {}),
                source=source,
            )
            touched.append(section_name)
        return touched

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
            field = resolve_field(label, key, type(owner), aliases=aliases, path=source)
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
                coerced = coerce(field, value)
            except ValueError as e:
                raise ConfigError(str(e), key=written, path=source) from None
            self._assign(
                owner, field, coerced, names=(*names, field.name), written=written, path=source
            )
