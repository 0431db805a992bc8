"""The docstrings of the bound enums and of their values are the `///` comments of the public
headers (bindings/gen_field_docs.py, one source): checked against the headers themselves."""

from __future__ import annotations

import enum

import pytest

from conftest import REPO, load_script
from gtsom_nav import _core

HEADERS = sorted((REPO / "cpp" / "include" / "gtsom_nav").glob("*.hpp"))
GENERATOR = REPO / "bindings" / "gen_field_docs.py"


def header_enum_docs() -> dict[str, str]:
    # The tests run from a checkout: the headers and the generator are beside them.
    assert GENERATOR.is_file() and HEADERS, "cpp/include/gtsom_nav or the generator is missing"
    gen = load_script("bindings/gen_field_docs.py")
    docs: dict[str, str] = {}
    for h in HEADERS:
        docs.update(gen.enum_docs(h.read_text(encoding="utf-8")))
    return docs


def bound_enums() -> list[type]:
    return [
        v
        for v in vars(_core).values()
        if isinstance(v, type) and "__entries" in vars(v) and not issubclass(v, enum.Enum)
    ]


def test_there_are_bound_enums():
    assert {e.__name__ for e in bound_enums()} >= {"Action", "Outcome", "LocalizationMode"}


@pytest.mark.parametrize("cls", bound_enums(), ids=lambda c: c.__name__)
def test_enum_docstrings_are_the_header_comments(cls):
    docs = header_enum_docs()
    assert cls.__doc__.splitlines()[0] == docs[cls.__name__]
    for name, (_value, doc) in cls.__entries.items():
        assert doc == docs[f"{cls.__name__}.{name}"], f"{cls.__name__}.{name}"
        assert doc, f"{cls.__name__}.{name} has no docstring"
