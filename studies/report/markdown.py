"""The report's text: a markdown template's placeholders (``{{name}}``, ``{{name ARG}}``: the
writer's module docstring lists them) filled from the studies' summaries."""

from __future__ import annotations

import datetime as _dt
import re
from collections.abc import Mapping, Sequence
from importlib import resources
from pathlib import Path

from gtsom_nav.analysis.stats import SUCCESS_WINDOW
from gtsom_nav.io.files import atomic_write
from studies.report.measures import (
    GROUP_RANGE,
    MethodSummary,
    Study,
)
from studies.report.tables import bars, commands, reference, seed_table, study_table

#: A placeholder of a report template: ``{{name}}`` or ``{{name ARG}}``.
PLACEHOLDER = re.compile(r"\{\{\s*(\w+)(?:\s+(\S+?))?\s*\}\}")
NAMES = (
    "date",
    "work",
    "seeds",
    "success_window",
    "group_low",
    "group_high",
    "bars",
    "timing",
)
BLOCKS = ("typical", "studies")


def default_template() -> str:
    """The package's report template (``template.md``): the measures, the bars, the typical
    run of the first method, every study; no prose about any one result."""
    return resources.files(__package__).joinpath("template.md").read_text("utf-8")


def check_template(template: str, studies: Sequence[Study]) -> list[str]:
    """The method keys of the template's ``{{typical ...}}`` placeholders, in order (the first
    study's first method for a bare ``{{typical}}``). Raises ValueError naming an unknown
    placeholder or a method the first study does not have, before anything runs."""
    keys = []
    first = {m.key for m in studies[0].methods} if studies else set()
    for match in PLACEHOLDER.finditer(template):
        name, arg = match.group(1), match.group(2)
        if name not in (*NAMES, *BLOCKS) or (arg is not None and name != "typical"):
            raise ValueError(
                f"report template: unknown placeholder {match.group(0)!r}; known: "
                + ", ".join(f"{{{{{n}}}}}" for n in (*NAMES, *BLOCKS))
                + ", {{typical KEY}}"
            )
        if name == "typical":
            if not studies or not studies[0].methods:
                raise ValueError("report template: {{typical}} needs a study with a method")
            key = arg if arg is not None else studies[0].methods[0].key
            if key not in first:
                raise ValueError(
                    f"report template: {match.group(0)}: the first study ({studies[0].key!r}) "
                    f"has no method {key!r}; it has {', '.join(sorted(first))}"
                )
            keys.append(key)
    return keys


def study_lines(
    study: Study,
    summaries: list[MethodSummary],
    *,
    seeds: str,
    work: str,
    figure: str | None,
) -> list[str]:
    lines = [f"## {study.title}", "", study.intro, ""]
    lines += study_table(study, summaries)
    notes = [f"- {m.label}: {m.note}" for m in study.methods if m.note]
    if notes:
        lines += ["", *notes]
    if figure is not None:
        lines += ["", figure]
    lines += [
        "",
        "Commands (the report runs these):",
        "",
        *commands(study, seeds, work, summaries),
    ]
    if study.key == "reproduce":
        lines += ["", "Every seed of the default:", "", *seed_table(summaries[0])]
    return lines


def write_markdown(
    path: Path,
    studies: Sequence[Study],
    results: dict[str, list[MethodSummary]],
    *,
    seeds: str,
    work: str,
    figures: dict[str, str],
    typical: Mapping[str, Sequence[str]] | None = None,
    template: str | None = None,
    timing: str = "",
) -> None:
    """The report from the studies' summaries: ``template`` (default
    :func:`default_template`) with its placeholders filled. ``figures`` is each study's figure
    line by study key, ``typical`` each typical run's lines by method key."""
    text = default_template() if template is None else template
    typical = dict(typical or {})
    values = {
        "date": _dt.date.today().isoformat(),
        "work": work,
        "seeds": seeds,
        "success_window": str(SUCCESS_WINDOW),
        "group_low": str(GROUP_RANGE[0]),
        "group_high": str(GROUP_RANGE[1]),
        "bars": "\n".join(bars(results, reference(studies, "open_problems"))),
        "timing": timing,
        "studies": "\n\n".join(
            "\n".join(
                study_lines(
                    study,
                    results[study.key],
                    seeds=seeds,
                    work=work,
                    figure=figures.get(study.key),
                )
            )
            for study in studies
        ),
    }

    def fill(match: re.Match[str]) -> str:
        name, arg = match.group(1), match.group(2)
        if name == "typical":
            key = arg if arg is not None else studies[0].methods[0].key
            return "\n".join(typical[key])
        return values[name]

    check_template(text, studies)  # unknown placeholders: ValueError naming them
    atomic_write(path, PLACEHOLDER.sub(fill, text))
