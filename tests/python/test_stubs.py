"""The type stubs of gtsom_nav._core (python/gtsom_nav/_core.pyi, made by `make stubs`)
name exactly what the compiled module has: no class, function or member missing or stale."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import gtsom_nav
from gtsom_nav import _core

STUB = Path(gtsom_nav.__file__).with_name("_core.pyi")


def public(names):
    return {n for n in names if not n.startswith("_")}


def stub_members() -> dict[str, set[str]]:
    tree = ast.parse(STUB.read_text(encoding="utf-8"))
    members: dict[str, set[str]] = {"": set()}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            names = set()
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    names.add(item.name)
                elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                    names.add(item.target.id)
                elif isinstance(item, ast.Assign):
                    names.update(t.id for t in item.targets if isinstance(t, ast.Name))
            members[node.name] = public(names)
        elif isinstance(node, ast.FunctionDef):
            members[""].add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            members[""].add(node.target.id)
    members[""] = {n for n in members[""] if not n.startswith("_")}
    return members


def module_members() -> dict[str, set[str]]:
    members: dict[str, set[str]] = {"": set()}
    for name, value in vars(_core).items():
        if name.startswith("_"):
            continue
        if inspect.isclass(value):
            members[name] = public(vars(value))
        else:
            members[""].add(name)
    return members


def test_stubs_exist_and_are_shipped():
    assert STUB.is_file()
    assert Path(gtsom_nav.__file__).with_name("py.typed").is_file()


def test_stubs_name_every_class_and_function():
    stub, real = stub_members(), module_members()
    assert set(stub) == set(real), "classes differ: run `make stubs`"
    for cls in real:
        missing = real[cls] - stub[cls]
        stale = stub[cls] - real[cls]
        assert not missing and not stale, f"{cls or 'module'}: missing {missing}, stale {stale}"
