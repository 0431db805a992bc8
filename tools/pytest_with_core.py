"""Run pytest against a gtsom_nav._core built elsewhere (the sanitized one of `make test-asan`).

    python tools/pytest_with_core.py path/to/_core.so [pytest arguments]

The module at that path becomes ``gtsom_nav._core`` before anything imports gtsom_nav, so the
Python package (from PYTHONPATH, the source tree) runs on it instead of the installed one.
Under AddressSanitizer, start Python with LD_PRELOAD naming libasan (the ctest does).
"""

from __future__ import annotations

import importlib.util
import sys


def main(argv: list[str]) -> int:
    if len(argv) < 1:
        print(__doc__, file=sys.stderr)
        return 2
    spec = importlib.util.spec_from_file_location("gtsom_nav._core", argv[0])
    if spec is None or spec.loader is None:
        print(f"not a Python extension module: {argv[0]}", file=sys.stderr)
        return 2
    module = importlib.util.module_from_spec(spec)
    sys.modules["gtsom_nav._core"] = module
    spec.loader.exec_module(module)

    import pytest

    return int(pytest.main(argv[1:]))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
