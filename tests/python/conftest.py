"""What the Python tests share: small configs, and the helpers of more than one test file."""

from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path
from types import ModuleType

import numpy as np
from hypothesis import HealthCheck, settings

from gtsom_nav import Config

# Hypothesis profiles of the property tests (tests/python/test_fuzz_*.py, test_config_fuzz.py).
# "ci", the default, keeps them to a few seconds each; "fuzz" (HYPOTHESIS_PROFILE=fuzz,
# `make fuzz`) searches far longer. No deadline: a C++ call's time varies with the shared
# machine's load, and a slow example is no bug here (a hang is: the fuzz targets bound their
# own input sizes).
settings.register_profile(
    "ci", max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.register_profile(
    "fuzz",
    max_examples=2000,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

#: The checkout the tests run from (its tools/ and bindings/ scripts are beside them).
REPO = Path(__file__).resolve().parents[2]


def load_script(relative: str) -> ModuleType:
    """A script of the checkout (``tools/make_faculty_map.py``: not a package) as a module,
    registered under its stem (dataclasses look their module up in sys.modules)."""
    path = REPO / relative
    spec = importlib.util.spec_from_file_location(path.stem, path)
    assert spec is not None and spec.loader is not None, f"{path}: missing"
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault(path.stem, module)
    spec.loader.exec_module(module)
    return module


#: Ground-truth localization: a run of a few episodes takes milliseconds (for the tests where
#: the mapper is not what is tested).
GROUND_TRUTH = "mapper.mode=ground_truth"


def small_config(episodes: int | None, *settings: str, preset: str = "default") -> Config:
    """``preset`` with ``run.episodes`` (None: the preset's) and ``key=value`` settings,
    applied in order."""
    config = Config.preset(preset)
    if episodes is not None:
        config.set("run.episodes", episodes)
    return config.apply(settings)


def room_pixels(w=30, h=10):
    """A room of w x h pixels: black (0) border one pixel thick, white (254) inside."""
    px = np.full((h, w), 254, dtype=np.uint8)
    px[0, :] = px[-1, :] = px[:, 0] = px[:, -1] = 0
    return px
