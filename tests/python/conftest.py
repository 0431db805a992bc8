"""What the Python tests share: small configs, and the helpers of more than one test file."""

from __future__ import annotations

import os

import numpy as np
from hypothesis import settings

from gtsom_nav import Config

# Hypothesis: a few seconds per property test by default; HYPOTHESIS_PROFILE=fuzz (make fuzz)
# for a long search. No deadline: a slow example on a loaded machine is not a failure.
settings.register_profile("default", max_examples=100, deadline=None)
settings.register_profile("fuzz", max_examples=20_000, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))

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
