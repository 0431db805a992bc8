"""What the Python tests share: small configs, and the helpers of more than one test file."""

from __future__ import annotations

import numpy as np

from gtsom_nav import Config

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
