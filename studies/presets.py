"""The studies' presets: the library's (``Config.presets()``) and two of their own in
``studies/presets/``: ``working`` (the default without its three extensions: states per unit,
no frontier bonus, no random-action margin; the reading most results before the extensions
were measured with) and ``shared`` (``working`` with states shared within a group).
"""

from __future__ import annotations

from pathlib import Path

from gtsom_nav import Config

__all__ = ["PRESET_DIR", "STUDY_PRESETS", "preset_option", "study_config"]

PRESET_DIR = Path(__file__).resolve().parent / "presets"
#: The presets only the studies use, by name.
STUDY_PRESETS = tuple(sorted(p.stem for p in PRESET_DIR.glob("*.toml")))


def study_config(name: str) -> Config:
    """The preset ``name``: a study preset (studies/presets/NAME.toml) or the library's."""
    if name in STUDY_PRESETS:
        return Config.load(PRESET_DIR / f"{name}.toml")
    return Config.preset(name)


def preset_option(name: str) -> list[str]:
    """The ``gtsom-nav run/sweep`` options that name preset ``name`` (a study preset is a file,
    given from the repository's root)."""
    if name in STUDY_PRESETS:
        return ["--config", f"studies/presets/{name}.toml"]
    return ["--preset", name]
