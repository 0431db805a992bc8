"""The sane range of every integer and float key of a config.

A value outside its key's range is refused by :meth:`Config.set <gtsom_nav.config.Config.set>`,
:meth:`~gtsom_nav.config.Config.load` and ``--set`` with a :class:`ConfigError` naming the key
and the limits (``run.episodes: must be in [1, 1000000], got 99999999999999999999999``), before
it reaches a struct. NaN and infinities are outside every range.

The ranges are an outer envelope against absurd magnitudes (a typo, an extra digit, a value
too large for the C++ field); each struct's ``validate()`` still checks the finer conditions
(an open bound such as ``> 0``, an order between two fields). Where the C++ header documents a
range, the range is that one. Every saved config.toml states each key's range in its comment.
tests/python/test_config.py checks that every numeric key has a range here, so a new field
cannot be added without one.
"""

from __future__ import annotations

import math
from typing import Union

__all__ = ["RANGES", "range_of", "range_text"]

Number = Union[int, float]

_PI = math.pi
_BIG_REWARD = 1e9  # reward units: far beyond any reward of a run, still exact in sums of them

#: ``"section.field"`` -> (lowest, highest), both inclusive.
RANGES: dict[str, tuple[Number, Number]] = {
    # [world]: the ranges of WorldParams' own documentation (world.hpp)
    "world.robot_radius": (0.001, 100.0),  # metres
    "world.robot_mass": (1e-6, 1e6),  # kg
    "world.forward_step": (0.0001, 100.0),  # metres
    "world.turn_angle": (0.0, _PI),  # radians; validate(): > 0
    "world.forward_speed": (0.001, 1000.0),  # metres per second
    "world.substeps": (1, 10_000),
    "world.velocity_iterations": (1, 1000),
    "world.position_iterations": (1, 1000),
    "world.n_rays": (1, 4096),
    "world.fov": (0.0, 2 * _PI),  # radians; validate(): > 0
    "world.range_max": (0.001, 10_000.0),  # metres
    "world.range_noise_sigma": (0.0, 10_000.0),  # metres
    "world.odom_alpha1": (0.0, 100.0),  # variance ratios
    "world.odom_alpha2": (0.0, 100.0),
    "world.odom_alpha3": (0.0, 100.0),
    "world.odom_alpha4": (0.0, 100.0),
    "world.move_reward": (-_BIG_REWARD, _BIG_REWARD),
    "world.turn_reward": (-_BIG_REWARD, _BIG_REWARD),
    "world.collision_reward": (-_BIG_REWARD, _BIG_REWARD),
    "world.goal_reward": (-_BIG_REWARD, _BIG_REWARD),
    "world.goal_radius": (0.0, 10_000.0),  # metres; 0 = the maze's
    "world.max_steps": (1, 10_000_000),  # steps per episode
    # [gtsom]
    "gtsom.alpha": (0.0, 1.0),  # validate(): < 1
    "gtsom.beta": (0.0, 1.0),  # validate(): < 1
    "gtsom.tau": (0.0, 1.0),  # validate(): > 0
    "gtsom.kappa": (0.0, 1e6),
    "gtsom.gamma": (0.0, 1e6),
    "gtsom.activity_threshold": (0.0, 1.0),  # validate(): > 0
    "gtsom.habituation_threshold": (0.0, 1.0),  # validate(): > 0
    "gtsom.max_edge_age": (1, 1_000_000_000),  # steps
    "gtsom.neighbour_rate_divisor": (1.0, 1e9),
    "gtsom.novelty_steps": (1, 1_000_000),  # steps
    "gtsom.max_winner_rate": (0.0, 1.0),  # validate(): > 0
    "gtsom.removal_habituation": (0.0, 1.0),  # validate(): > 0
    "gtsom.removal_min_age": (1, 1_000_000_000),  # steps
    "gtsom.max_units": (0, 10_000_000),  # 0 = no cap
    # [mapper]
    "mapper.resolution": (0.0001, 100.0),  # metres
    "mapper.initial_half_extent": (0.0, 10_000.0),  # metres
    "mapper.max_map_size": (0.0, 10_000.0),  # metres; validate(): <= 40000 cells, >= 2 extents
    "mapper.hit_probability": (0.5, 1.0),  # validate(): open at both ends
    "mapper.icp_min_goodness": (0.0, 1.0),
    "mapper.icp_max_iterations": (1, 100_000),
    "mapper.icp_threshold_dist": (0.0, 10_000.0),  # metres
    "mapper.icp_threshold_ang": (0.0, 2 * _PI),  # radians
    "mapper.icp_alpha": (0.0, 1.0),  # validate(): open at both ends
    "mapper.icp_smallest_threshold_dist": (0.0, 10_000.0),  # metres
    "mapper.icp_gate_sigmas": (0.0, 1e6),
    "mapper.icp_gate_floor_xy": (0.0, 10_000.0),  # metres
    "mapper.icp_gate_floor_theta": (0.0, 2 * _PI),  # radians
    "mapper.icp_localization_lin_distance": (0.0, 10_000.0),  # metres
    "mapper.icp_localization_ang_distance": (0.0, 2 * _PI),  # radians
    "mapper.icp_insertion_lin_distance": (0.0, 10_000.0),  # metres
    "mapper.icp_insertion_ang_distance": (0.0, 2 * _PI),  # radians
    "mapper.icp_points_fuse_distance": (0.0, 10_000.0),  # metres
    "mapper.icp_heading_retries": (0, 16),
    "mapper.icp_decimation": (1, 64),
    "mapper.icp_reference_rebuild_interval": (1, 1_000_000_000),  # steps
    "mapper.odom_alpha1": (0.0, 100.0),  # variance ratios
    "mapper.odom_alpha2": (0.0, 100.0),
    "mapper.odom_alpha3": (0.0, 100.0),
    "mapper.odom_alpha4": (0.0, 100.0),
    "mapper.odom_min_std_xy": (0.0, 100.0),  # metres; validate(): > 0
    "mapper.odom_min_std_theta": (0.0, 2 * _PI),  # radians; validate(): > 0
    "mapper.mcl_particles": (1, 1_000_000),
    "mapper.mcl_init_std_xy": (0.0, 100.0),  # metres
    "mapper.mcl_init_std_theta": (0.0, 2 * _PI),  # radians
    "mapper.mcl_sigma_hit": (0.0, 100.0),  # metres
    # [state_space]
    "state_space.radius": (0.0, 10_000.0),  # metres; validate(): > 0
    "state_space.heading_tolerance": (0.0, _PI),  # radians; validate(): > 0
    "state_space.inherit_radius": (0.0, 10_000.0),  # metres
    "state_space.forget_after": (0, 1_000_000_000),  # steps; 0 = never
    "state_space.cell_size": (0.0, 10_000.0),  # metres; validate(): > 0
    "state_space.heading_bins": (1, 3600),
    "state_space.origin_x": (-1e5, 1e5),  # metres; kMaxCoordinate
    "state_space.origin_y": (-1e5, 1e5),  # metres; kMaxCoordinate
    # [q_learning]
    "q_learning.n_actions": (1, 1024),  # QLearner::kMaxActions
    "q_learning.learning_rate": (0.0, 1.0),  # validate(): > 0
    "q_learning.discount": (0.0, 1.0),
    "q_learning.epsilon": (0.0, 1.0),
    "q_learning.initial_value": (-_BIG_REWARD, _BIG_REWARD),
    "q_learning.max_hold_steps": (0, 10_000_000),  # steps; 0 = never
    "q_learning.trace_decay": (0.0, 1.0),
    "q_learning.count_bonus": (0.0, _BIG_REWARD),
    "q_learning.planning_steps": (0, 100_000),  # QLearner::kMaxPlanningSteps
    "q_learning.planning_bonus": (0.0, _BIG_REWARD),
    "q_learning.random_action_margin": (0.0, _BIG_REWARD),
    # [exploration]
    "exploration.frontier_bonus": (0.0, _BIG_REWARD),  # reward per m²
    "exploration.frontier_radius": (0.0, 10.0),  # metres; validate(): > 0
    # [gtsom_input]
    "gtsom_input.sectors": (0, 4096),  # 0 = the raw scan; validate(): <= world.n_rays
    "gtsom_input.clip_range": (0.0, 10_000.0),  # metres; 0 = world.range_max
    # [run]
    "run.episodes": (1, 1_000_000),
    "run.seed": (0, 2**64 - 1),
    "run.eval_every": (0, 1_000_000),  # episodes; 0 = never
    "run.eval_episodes_per_start": (1, 10_000),
}


def range_of(key: str) -> tuple[Number, Number] | None:
    """The range of the canonical key ``"section.field"``, or None (a key without one)."""
    return RANGES.get(key)


def range_text(limits: tuple[Number, Number]) -> str:
    """``[low, high]`` as written in errors and config.toml comments."""

    def text(v: Number) -> str:
        if isinstance(v, int):
            return str(v)
        if v == _PI:
            return f"{v:.6g} (pi)"
        if v == 2 * _PI:
            return f"{v:.6g} (2 pi)"
        return f"{v:g}"

    return f"[{text(limits[0])}, {text(limits[1])}]"
