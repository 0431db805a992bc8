"""Field reflection and value coercion of params structs: the machinery under
:class:`~gtsom_nav.config.Config`, apart from it.

A params struct is a bound C++ struct (def_readwrite properties, documented by their
docstrings) or a dataclass (documented by ``metadata["doc"]``); its fields are read from a
default instance (:func:`fields_of`), each a bool, int, float, str, bound enum or a nested
params struct. Values are checked against a field's kind (:func:`coerce`), override texts
parsed by it (:func:`parse_text`) and written back as TOML (:func:`to_toml_value`).
"""

from __future__ import annotations

import dataclasses
import difflib
import json
import math
from collections.abc import Iterable, Mapping
from typing import Any

__all__ = [
    "Field",
    "coerce",
    "copy_struct",
    "did_you_mean",
    "enum_names",
    "fields_of",
    "leaf_paths",
    "parse_text",
    "struct_to_dict",
    "to_toml_value",
    "value_text",
]


@dataclasses.dataclass(frozen=True)
class Field:
    name: str
    kind: str  # "bool" | "int" | "float" | "str" | "enum" | "struct"
    default: Any
    doc: str
    type: type | None = None  # the enum type, or the nested params struct


def is_enum_type(t: type) -> bool:
    return isinstance(getattr(t, "__members__", None), Mapping)


def field_names_docs(params_type: type) -> list[tuple[str, str]]:
    if dataclasses.is_dataclass(params_type):
        return [(f.name, f.metadata.get("doc", "")) for f in dataclasses.fields(params_type)]
    return [
        (name, attr.__doc__ or "")
        for name, attr in vars(params_type).items()
        if isinstance(attr, property) and attr.fset is not None
    ]


def is_params_type(t: type) -> bool:
    """A nested params struct: fields as attributes and a validate() of its own."""
    return callable(getattr(t, "validate", None)) and bool(field_names_docs(t))


def kind_of(value: Any) -> str | None:
    if isinstance(value, bool):
        return "bool"
    if is_enum_type(type(value)):
        return "enum"
    if isinstance(value, int):
        return "int"
    if isinstance(value, float):
        return "float"
    if isinstance(value, str):
        return "str"
    if is_params_type(type(value)):
        return "struct"
    return None


_FIELDS_CACHE: dict[type, tuple[Field, ...]] = {}


def fields_of(label: str, params_type: type) -> tuple[Field, ...]:
    """The fields of a params struct, from a default instance, in definition order."""
    cached = _FIELDS_CACHE.get(params_type)
    if cached is not None:
        return cached
    default = params_type()
    fields = []
    for name, doc in field_names_docs(params_type):
        value = getattr(default, name)
        kind = kind_of(value)
        if kind is None:
            raise TypeError(
                f"{label}.{name}: a {type(value).__name__} field cannot be configured; config "
                "fields are bool, int, float, str, enum or a nested params struct"
            )
        if kind == "struct":
            fields_of(f"{label}.{name}", type(value))  # refuse unsupported fields early
        typ = type(value) if kind in ("enum", "struct") else None
        fields.append(Field(name, kind, value, " ".join(doc.split()), typ))
    result = tuple(fields)
    _FIELDS_CACHE[params_type] = result
    return result


def leaf_paths(label: str, params_type: type) -> list[tuple[str, ...]]:
    """Every scalar field as a path of names, scalars before sub-tables (TOML's order)."""
    fields = fields_of(label, params_type)
    paths: list[tuple[str, ...]] = [(f.name,) for f in fields if f.kind != "struct"]
    for f in fields:
        if f.kind == "struct":
            assert f.type is not None
            paths += [(f.name, *rest) for rest in leaf_paths(f"{label}.{f.name}", f.type)]
    return paths


def did_you_mean(word: str, choices: Iterable[str]) -> str:
    choices = list(choices)
    close = difflib.get_close_matches(word, choices, n=1, cutoff=0.6)
    if not close:
        lowered = {c.lower(): c for c in choices}
        if word.lower() in lowered:
            close = [lowered[word.lower()]]
    return f" (did you mean {close[0]!r}?)" if close else ""


# ---- values --------------------------------------------------------------------------------

_TRUE = {"true", "1", "yes", "on"}
_FALSE = {"false", "0", "no", "off"}


def enum_names(enum_type: type) -> list[str]:
    return list(getattr(enum_type, "__members__"))  # noqa: B009 - a bound enum, not a type


def enum_from_name(enum_type: type, text: str) -> Any | None:
    def norm(s: str) -> str:
        return s.replace("_", "").replace("-", "").lower()

    members: Mapping[str, Any] = getattr(enum_type, "__members__")  # noqa: B009
    for name, member in members.items():
        if norm(name) == norm(text):
            return member
    return None


def coerce(field: Field, value: Any) -> Any:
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
        member = enum_from_name(field.type, value)
        if member is not None:
            return member
    raise ValueError(f"expected one of {', '.join(enum_names(field.type))}, got {got}")


def parse_text(field: Field, text: str) -> Any:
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
    return coerce(field, raw)  # str, enum, struct (refused)


def to_toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if is_enum_type(type(value)):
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


def plain(value: Any) -> Any:
    return value.name if is_enum_type(type(value)) else value


def struct_to_dict(label: str, params: Any) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for f in fields_of(label, type(params)):
        value = getattr(params, f.name)
        out[f.name] = (
            struct_to_dict(f"{label}.{f.name}", value) if f.kind == "struct" else plain(value)
        )
    return out


def copy_struct(label: str, source: Any, target: Any) -> None:
    for f in fields_of(label, type(source)):
        if f.kind == "struct":
            copy_struct(f"{label}.{f.name}", getattr(source, f.name), getattr(target, f.name))
        else:
            setattr(target, f.name, getattr(source, f.name))


def value_text(value: Any) -> str:
    """A value as its canonical text (what config.toml would say, unquoted): sweep settings
    and run folder names."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if is_enum_type(type(value)):
        return str(value.name)
    if isinstance(value, float):
        return repr(value)
    return str(value)
