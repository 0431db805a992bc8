"""The experimental keys of a saved config: ``[experimental.SECTION]`` tables after the rest
(schema.EXPERIMENTAL names them and what was measured)."""

from __future__ import annotations

import textwrap
from collections.abc import Mapping
from typing import Any

from gtsom_nav.config.fields import enum_names, fields_of, to_toml_value
from gtsom_nav.config.ranges import range_of, range_text
from gtsom_nav.config.schema import EXPERIMENTAL, EXPERIMENTAL_TABLE

__all__ = ["experimental_lines"]


def experimental_lines(sections: Mapping[str, Any], comments: bool) -> list[str]:
    """TOML lines of every experimental key of ``sections`` (name -> params struct)."""
    by_section: dict[str, list[str]] = {}
    for key in EXPERIMENTAL:
        section, name = key.split(".", 1)
        if section in sections:
            by_section.setdefault(section, []).append(name)
    if not by_section:
        return []
    lines: list[str] = []
    if comments:
        lines += [
            "",
            "# ---- experimental: probes the studies measured that no result keeps in a preset",
            '# (docs/config.md, "Experimental"); set them here or with --set section.key=value.',
        ]
    for section, names in by_section.items():
        params = sections[section]
        fields = {f.name: f for f in fields_of(section, type(params))}
        lines += ["", f"[{EXPERIMENTAL_TABLE}.{section}]"]
        for name in names:
            f = fields[name]
            value = getattr(params, name)
            if comments:
                note = f"{f.doc or name} Measured: {EXPERIMENTAL[f'{section}.{name}']}."
                if f.kind == "enum":
                    assert f.type is not None
                    note += f" (one of {', '.join(enum_names(f.type))})"
                lines += key_comment_lines(note, f"{section}.{name}", f, value)
            lines.append(f"{name} = {to_toml_value(value)}")
    return lines


def key_comment_lines(note: str, key: str, f: Any, value: Any) -> list[str]:
    """The comment above ``key`` in a saved config: ``note``, the key's range and its built-in
    default where the value differs, wrapped at 100 columns (each bracketed note on one line)."""
    limits = range_of(key) if f.kind in ("int", "float") else None
    # "\0": a space not to break at, so that each bracketed note stays on one line.
    if limits is not None:
        note += " " + f"[range {range_text(limits)}]".replace(" ", "\0")
    if value != f.default:
        default = f"[built-in default: {to_toml_value(f.default)}]"
        note += " " + default.replace(" ", "\0")
    wrapped = textwrap.wrap(
        note,
        width=98,
        initial_indent="# ",
        subsequent_indent="#   ",
        break_long_words=False,
        break_on_hyphens=False,
    )
    return [line.replace("\0", " ") for line in wrapped]
