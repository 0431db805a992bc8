"""The studies behind docs/results.md: the report writer, the maze suite, the change,
transfer and memory studies, the place counts, the probes measured on them and their presets.

They import :mod:`gtsom_nav` (the library); the library never imports them, and ``pip
install`` ships none of this (tests/python/test_package_contents.py). Run a study from the
repository's root, e.g. ``.venv/bin/python -m studies.run_suite --help``.
"""
