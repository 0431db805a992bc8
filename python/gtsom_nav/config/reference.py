"""The reference of every config key (docs/config.md): its unit, its built-in default and the
result or reason that keeps it. :func:`markdown` writes the page from the bound structs and
:data:`KEYS`; tests/python/test_config_reference.py checks that docs/config.md is that text
and that every key of the schema has its entry (a key without a reason cannot be added).
"""

from __future__ import annotations

from typing import Any

from gtsom_nav.config.config import Config
from gtsom_nav.config.fields import enum_names, fields_of, to_toml_value
from gtsom_nav.config.schema import EXPERIMENTAL, EXPERIMENTAL_VALUES, SECTIONS

__all__ = ["KEYS", "differences", "markdown"]

_PAPER = "the paper's value (docs/design.md §3)"
_TASK = "the paper's robot and task (docs/design.md §6)"
_BOX2D = "Box2D's integration of a move (docs/notes.md §9.3)"
_ODOM = "odometry noise of about 2% (docs/notes.md §8: the limit of localization)"
_ICP = "scan matching at 16 rays (docs/notes.md §9.4-9.5; tools/bench/bench_mapper)"
_MCL = "the particle filter mode (mapper.mode = mcl; docs/notes.md §9.5)"
_GRID = "the grid baselines (presets grid, grid_inherit; docs/results.md)"

#: ``key -> (unit, why it is there)``; the experimental keys' why is schema.EXPERIMENTAL's.
KEYS: dict[str, tuple[str, str]] = {
    "world.robot_radius": ("m", _TASK),
    "world.robot_mass": ("kg", "contacts only (the base is velocity-controlled)"),
    "world.forward_step": ("m", "0.5 m: the horizon the learner can span (docs/notes.md §8)"),
    "world.turn_angle": ("rad", _TASK + ": 90°"),
    "world.forward_speed": ("m/s", "sets Box2D's time step"),
    "world.substeps": ("", _BOX2D),
    "world.velocity_iterations": ("", _BOX2D),
    "world.position_iterations": ("", _BOX2D),
    "world.n_rays": ("", _TASK + "; 181 in the faculty preset"),
    "world.fov": ("rad", _TASK + "; π in the faculty preset"),
    "world.range_max": ("m", _TASK + "; 20 m in the faculty preset"),
    "world.range_noise_sigma": ("m", "sensor noise of the simulated rays"),
    "world.odom_alpha1": ("rad²/rad²", _ODOM),
    "world.odom_alpha2": ("rad²/m²", _ODOM),
    "world.odom_alpha3": ("m²/m²", _ODOM),
    "world.odom_alpha4": ("m²/rad²", _ODOM),
    "world.move_reward": ("reward", _TASK),
    "world.turn_reward": ("reward", "free turns made the agent spin (docs/notes.md §8)"),
    "world.collision_reward": ("reward", _TASK),
    "world.goal_reward": ("reward", _TASK),
    "world.goal_radius": ("m", "0: the maze's own goal radius"),
    "world.max_steps": ("steps", _TASK + "; 1,500 on the faculty"),
    "gtsom.alpha": ("", _PAPER + ", eq. 1"),
    "gtsom.beta": ("", _PAPER + ", eq. 1"),
    "gtsom.tau": ("1/step", _PAPER + ", eq. 2"),
    "gtsom.kappa": ("", "0.1: the winner settles below h_T (docs/design.md §2.3; ablation)"),
    "gtsom.gamma": ("", _PAPER + ", eq. 2"),
    "gtsom.activity_threshold": ("", _PAPER + " a_T, eq. 6"),
    "gtsom.habituation_threshold": ("", _PAPER + " h_T, eq. 6"),
    "gtsom.max_edge_age": (
        "steps",
        "50: the paper's kind of groups (docs/design.md §2.3; ablation)",
    ),
    "gtsom.keep_last_edge": ("", "lets the network settle (docs/design.md §2.3; ablation)"),
    "gtsom.novelty_steps": (
        "steps",
        "2: no unit from a lone noisy sample (docs/design.md §2.3; ablation)",
    ),
    "gtsom.neighbour_rate_divisor": ("", _PAPER + ", eq. 5"),
    "gtsom.max_winner_rate": (
        "",
        "1 = the paper's eq. 5; a cap was measured (docs/design.md §2.2)",
    ),
    "gtsom.stimulus": (
        "",
        "winner_only grows and forgets; all_units is the paper's (docs/design.md §2.2; ablation)",
    ),
    "gtsom.removal_habituation": ("", '0.999, "very close to 1" (docs/design.md §2.3; ablation)'),
    "gtsom.removal_guard": (
        "",
        "min_age removes unused units at all (docs/design.md §2; ablation)",
    ),
    "gtsom.removal_min_age": ("steps", "with removal_guard = min_age (docs/design.md §2.3)"),
    "gtsom.temporal_memory": (
        "",
        "the paper's z = [x, y]; without: docs/results.md, the open problems",
    ),
    "mapper.mode": (
        "",
        "scan_to_map; icp_slam, odometry, mcl and ground_truth measured (docs/results.md §1)",
    ),
    "mapper.resolution": ("m", "5 cm cells; 10 cm in the faculty preset"),
    "mapper.initial_half_extent": ("m", "the grid's first allocation (it grows by itself)"),
    "mapper.max_map_size": ("m", "a bound on memory (docs/design.md §10)"),
    "mapper.hit_probability": ("", "MRPT's occupancy update (docs/notes.md §9.4)"),
    "mapper.icp_min_goodness": ("", _ICP),
    "mapper.icp_max_iterations": ("", _ICP),
    "mapper.icp_threshold_dist": ("m", _ICP),
    "mapper.icp_threshold_ang": ("rad", _ICP),
    "mapper.icp_alpha": ("", _ICP),
    "mapper.icp_smallest_threshold_dist": ("m", _ICP),
    "mapper.icp_gate_sigmas": ("sd", _ICP + ": a bad match is refused"),
    "mapper.icp_gate_floor_xy": ("m", _ICP),
    "mapper.icp_gate_floor_theta": ("rad", _ICP),
    "mapper.icp_heading_retries": ("", _ICP),
    "mapper.icp_localization_lin_distance": ("m", "the icp_slam mode, as MRPT's icp-slam"),
    "mapper.icp_localization_ang_distance": ("rad", "the icp_slam mode, as MRPT's icp-slam"),
    "mapper.icp_insertion_lin_distance": ("m", "the icp_slam mode, as MRPT's icp-slam"),
    "mapper.icp_insertion_ang_distance": ("rad", "the icp_slam mode, as MRPT's icp-slam"),
    "mapper.icp_points_fuse_distance": ("m", "the icp_slam mode: bounds its points map"),
    "mapper.icp_reference_rebuild_interval": ("updates", "scan_to_map's reference points map"),
    "mapper.icp_decimation": (
        "",
        "pair one scan point in N: 3 in the faculty preset (docs/performance.md)",
    ),
    "mapper.odom_alpha1": ("rad²/rad²", "the mapper's motion model (the world's noise)"),
    "mapper.odom_alpha2": ("rad²/m²", "the mapper's motion model (the world's noise)"),
    "mapper.odom_alpha3": ("m²/m²", "the mapper's motion model (the world's noise)"),
    "mapper.odom_alpha4": ("m²/rad²", "the mapper's motion model (the world's noise)"),
    "mapper.odom_min_std_xy": ("m", "the motion model's noise floor"),
    "mapper.odom_min_std_theta": ("rad", "the motion model's noise floor"),
    "mapper.mcl_particles": ("", _MCL),
    "mapper.mcl_init_std_xy": ("m", _MCL),
    "mapper.mcl_init_std_theta": ("rad", _MCL),
    "mapper.mcl_sigma_hit": ("m", _MCL),
    "state_space.kind": ("", "gtsom, or grid for " + _GRID),
    "state_space.radius": ("m", _PAPER + ": R = 40, read as cm"),
    "state_space.anchor": (
        "",
        "the heading in the anchor: nothing learnt without (docs/notes.md §8; ablation)",
    ),
    "state_space.heading_tolerance": ("rad", "π/4: the maze's four headings never share a state"),
    "state_space.inherit_values": (
        "",
        "makes up for the network's instability (docs/design.md §4; ablation)",
    ),
    "state_space.inherit_radius": ("m", "0.6 m, one step (docs/design.md §4; ablation)"),
    "state_space.inherit_scope": (
        "",
        "same_group; any_unit measured worse (docs/results.md, ablation)",
    ),
    "state_space.share_in_group": (
        "",
        "the maze suite: few states in the large mazes (docs/design.md §4.2; ablation)",
    ),
    "state_space.unit_prior": (
        "",
        "after a move to a new place: fewer collisions (docs/design.md §4.1; "
        "docs/results/transfer.md)",
    ),
    "state_space.cell_size": ("m", _GRID),
    "state_space.heading_bins": ("", _GRID),
    "state_space.origin_x": ("m", _GRID),
    "state_space.origin_y": ("m", _GRID),
    "q_learning.n_actions": ("", _TASK + ": left, right, forward"),
    "q_learning.learning_rate": ("", _PAPER),
    "q_learning.discount": ("", _PAPER + " gamma_Q"),
    "q_learning.epsilon": ("", _PAPER),
    "q_learning.reward_mode": ("", "sum, the paper's update (docs/design.md §5)"),
    "q_learning.initial_value": ("reward", _PAPER + ": 0"),
    "q_learning.trace_decay": (
        "",
        "Q(λ), the paper's open problem: first goal 14 against 18.5 at λ = 0.3 (docs/results.md)",
    ),
    "q_learning.random_action_margin": (
        "reward",
        "50: success 0.99 against 0.87 without (docs/design.md §5.2; ablation)",
    ),
    "exploration.frontier_bonus": (
        "reward/m²",
        "30: first goal 7.5 against 16.5 without (docs/learning.md; ablation)",
    ),
    "exploration.frontier_radius": ("m", "the disc the frontier bonus counts (docs/learning.md)"),
    "gtsom_input.sectors": (
        "",
        "the reduced scan of real scanners (the faculty preset, gtsom-nav replay)",
    ),
    "gtsom_input.clip_range": ("m", "the reduced scan's clip (the faculty preset: 8 m)"),
    "run.episodes": ("", _TASK + ": 150"),
    "run.seed": ("", "every random source derives from it"),
    "run.maze": ("", "`gtsom-nav mazes` lists the names"),
    "run.eval_every": ("episodes", "greedy evaluations apart from learning (evaluation.csv)"),
    "run.eval_episodes_per_start": ("", "greedy evaluations per start pose"),
}

_EXPERIMENTAL_UNITS = {
    "gtsom.edge_aging": "",
    "gtsom.max_units": "",
    "state_space.forget_after": "steps",
    "state_space.frontier_optimism": "",
    "q_learning.max_hold_steps": "steps",
    "q_learning.count_bonus": "reward",
    "q_learning.planning_steps": "",
    "q_learning.planning_bonus": "reward/√update",
    "q_learning.planning_order": "",
    "exploration.predict_collisions": "",
}

_LIBRARY_PRESETS = ("paper", "default", "grid", "grid_inherit", "faculty")


def _flat(config: Config) -> dict[str, Any]:
    out: dict[str, Any] = {}

    def walk(prefix: str, table: dict[str, Any]) -> None:
        for k, v in table.items():
            if isinstance(v, dict):
                walk(f"{prefix}.{k}", v)
            else:
                out[f"{prefix}.{k}"] = v

    for section, table in config.to_dict().items():
        walk(section, table)
    return out


def differences(preset: str) -> dict[str, Any]:
    """The keys where a library preset differs from the built-in defaults, and its values."""
    base, mine = _flat(Config.builtin()), _flat(Config.preset(preset))
    return {k: v for k, v in mine.items() if v != base[k]}


def _default_text(value: Any) -> str:
    return f"`{to_toml_value(value)}`"


def markdown() -> str:
    """docs/config.md, from the bound structs, :data:`KEYS` and schema.EXPERIMENTAL."""
    builtin = Config.builtin()
    lines = [
        "# Config keys",
        "",
        "<!-- Written by gtsom_nav.config.reference.markdown(); tests/python/"
        "test_config_reference.py checks this page against it. -->",
        "",
        "Every key of a config: `gtsom-nav run --set SECTION.KEY=VALUE`, a TOML file's",
        "`[SECTION]` tables, `gtsom_nav.Config.set`. The default is the library's built-in",
        "value (`Config.builtin()`); the presets change some of them (below). Each key says why",
        "it is there: the paper, the task, or the result that keeps it (the ablation is",
        "docs/results.md's).",
        "",
    ]
    experimental_rows = []
    for section in SECTIONS:
        params_type = section.params_type()
        if params_type is None:
            continue
        lines += [f"## [{section.name}]: {section.doc}", "", "| key | unit | default | why |"]
        lines.append("| --- | --- | --- | --- |")
        for f in fields_of(section.name, params_type):
            key = f"{section.name}.{f.name}"
            value = builtin.get(key)
            if key in EXPERIMENTAL:
                experimental_rows.append(
                    f"| `{key}` | {_EXPERIMENTAL_UNITS[key]} | {_default_text(value)} | "
                    f"{EXPERIMENTAL[key]} |"
                )
                continue
            unit, why = KEYS[key]
            if f.kind == "enum":
                assert f.type is not None
                kept = [n for n in enum_names(f.type) if n not in EXPERIMENTAL_VALUES.get(key, {})]
                why += f" (values: {', '.join(kept)})"
            lines.append(f"| `{key}` | {unit} | {_default_text(value)} | {why} |")
        lines.append("")
    lines += [
        "## Experimental",
        "",
        "Probes the studies measured that no result keeps in a preset. They work as any key",
        "(`--set`), and a saved config.toml writes them in `[experimental.SECTION]` tables at",
        "its end; no library preset sets one.",
        "",
        "| key | unit | default | what was measured |",
        "| --- | --- | --- | --- |",
        *experimental_rows,
        "",
        "Values of kept keys that are probes in the same sense:",
        "",
        "| key = value | what was measured |",
        "| --- | --- |",
    ]
    for key, values in EXPERIMENTAL_VALUES.items():
        for value, why in values.items():
            lines.append(f"| `{key} = {value}` | {why} |")
    lines += [
        "",
        "## Presets",
        "",
        "Each preset is one complete file (python/gtsom_nav/config/presets/), none starting",
        "from another; where each differs from the built-in defaults:",
        "",
    ]
    for name in _LIBRARY_PRESETS:
        diff = differences(name)
        text = ", ".join(f"`{k}` = {_default_text(v)}" for k, v in diff.items())
        lines += [f"- **{name}**: {text}", ""]
    return "\n".join(lines).rstrip("\n") + "\n"
