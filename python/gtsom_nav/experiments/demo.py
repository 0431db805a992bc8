"""The GTSOM's behaviour made visible (``gtsom-nav demo``).

- :func:`run_streams`: the streams the GTSOM is judged on (:mod:`gtsom_nav.analysis.streams`:
  dwell, settle, forget, switch, blobs, moons), each through a fresh network, recorded in
  chunks (:func:`gtsom_nav.analysis.gtsom.record`) into a folder: a CSV and a PNG per
  scenario and an overview figure; :func:`summary_table` is what the command prints.
- :func:`main`: the corridor demo (``--stream corridor``): a simulated robot's 16 range
  readings as it drives through a cross-shaped junction and back, with noise; prints what
  the network learnt.
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gtsom_nav._core import Gtsom, GtsomParams
from gtsom_nav.analysis.constants import NETWORKS
from gtsom_nav.analysis.gtsom import RECORD_CHUNK, Recording, group_of_units, record
from gtsom_nav.analysis.streams import DIM, Scenario, phase_ends, scenario, scenarios_of
from gtsom_nav.io.files import atomic_write, csv_text
from gtsom_nav.io.run_folder import claim_folder
from gtsom_nav.plots.gtsom_dynamics import dynamics_figure, overview_figure

__all__ = [
    "NETWORKS",
    "OVERVIEW_FILE",
    "DemoResult",
    "corridor_stream",
    "main",
    "network_params",
    "record_chunk",
    "run_scenario",
    "run_streams",
    "summary_table",
]

#: The figure with every stream of a demo folder.
OVERVIEW_FILE = "overview.png"

#: Records per scenario the demo aims at (chunks of at most RECORD_CHUNK steps).
RECORDS_PER_SCENARIO = 200


def network_params(network: str) -> GtsomParams:
    """The GtsomParams of ``--network`` ``network`` (``default`` or ``paper``)."""
    if network == "default":
        return GtsomParams()
    if network == "paper":
        return GtsomParams.paper()
    raise ValueError(f"unknown network {network!r}; expected one of {', '.join(NETWORKS)}")


def record_chunk(steps: int) -> int:
    """Steps between records for a stream of ``steps``: about RECORDS_PER_SCENARIO records,
    at most RECORD_CHUNK steps each."""
    return max(1, min(RECORD_CHUNK, math.ceil(steps / RECORDS_PER_SCENARIO)))


def run_scenario(s: Scenario, params: GtsomParams, *, chunk: int | None = None) -> Recording:
    """Every phase of ``s`` through one fresh network, recorded every ``chunk`` steps
    (default :func:`record_chunk`); a phase's last chunk may be shorter, so each phase end is
    a record."""
    net = Gtsom(DIM, params)
    every = chunk or record_chunk(s.steps)
    rec = Recording(list(s.clusters))
    for phase in s.phases:
        rec.extend(
            record(
                net,
                phase.X,
                fresh=phase.fresh,
                points=s.points,
                point_labels=s.point_labels,
                clusters=s.clusters,
                chunk=every,
            )
        )
    return rec


@dataclass
class DemoResult:
    """What :func:`run_streams` did: the folder, each scenario's recording, phase names and
    ends (steps), and the files written."""

    out_dir: Path
    network: str
    seed: int
    recordings: dict[str, Recording] = field(default_factory=dict)
    descriptions: dict[str, str] = field(default_factory=dict)
    phases: dict[str, list[tuple[str, int]]] = field(default_factory=dict)
    files: list[Path] = field(default_factory=list)
    wall_time_s: float = 0.0


def run_streams(
    stream: str = "all",
    *,
    out_dir: str | os.PathLike[str],
    network: str = "default",
    seed: int = 0,
    scale: float = 1.0,
    steps: int | None = None,
    figures: bool = True,
) -> DemoResult:
    """Run the scenarios of ``stream`` (:func:`~gtsom_nav.analysis.streams.scenarios_of`),
    each through a fresh network of ``network``'s parameters, into ``out_dir``:
    ``<scenario>.csv`` (the recorded series: :meth:`Recording.columns`),
    ``<scenario>.png`` (:func:`~gtsom_nav.plots.gtsom_dynamics.dynamics_figure`) and
    ``overview.png``. Phase lengths are the judged ones times ``scale``, or resized to
    ``steps`` in all. Every file is written atomically; the same arguments write the same
    CSV files. ``out_dir`` must be new, empty or a demo folder (its marker, ``gtsom-nav.json``):
    FileExistsError for any other folder, whose files are never overwritten."""
    started = time.perf_counter()
    names = scenarios_of(stream)
    params = network_params(network)
    out = claim_folder(out_dir, "demo", reuse=True)
    result = DemoResult(out, network, seed)
    for name in names:
        s = scenario(name, seed=seed, scale=scale, steps=steps)
        rec = run_scenario(s, params)
        result.recordings[name] = rec
        result.descriptions[name] = s.description
        result.phases[name] = list(zip([p.name for p in s.phases], phase_ends(s)))
        csv_path = out / f"{name}.csv"
        atomic_write(csv_path, csv_text(rec.columns(), rec.rows()))
        result.files.append(csv_path)
        if figures:
            png = out / f"{name}.png"
            dynamics_figure(
                rec,
                png,
                title=f"{s.description} ({network} network, seed {seed})",
                phase_steps=phase_starts(result.phases[name]),
            )
            result.files.append(png)
    if figures:
        overview = out / OVERVIEW_FILE
        overview_figure(
            result.recordings,
            overview,
            titles={n: n.replace("_", " ") for n in names},
            phase_steps={n: phase_starts(p) for n, p in result.phases.items()},
            title=f"GTSOM on each stream ({network} network, seed {seed})",
        )
        result.files.append(overview)
    result.wall_time_s = time.perf_counter() - started
    return result


def phase_starts(phases: Sequence[tuple[str, int]]) -> list[int]:
    """The steps where a new phase starts (every phase end but the last)."""
    return [end for _, end in phases[:-1]]


def summary_table(result: DemoResult) -> str:
    """A row per phase end of every scenario: units, QE, groups, units per true cluster."""
    header = ("stream", "phase", "step", "units", "QE", "groups", "units per cluster")
    rows = []
    for name, rec in result.recordings.items():
        index = {s: i for i, s in enumerate(rec.step)}
        for phase, end in result.phases[name]:
            i = index[end]
            per = " ".join(f"{c}={n}" for c, n in zip([*rec.clusters, "none"], rec.per_cluster[i]))
            rows.append(
                (
                    name,
                    phase,
                    str(end),
                    str(rec.n_units[i]),
                    f"{rec.qe[i]:.4f}",
                    str(rec.n_groups[i]),
                    per,
                )
            )
    widths = [max(len(r[k]) for r in [header, *rows]) for k in range(len(header))]
    right = {2, 3, 4, 5}
    lines = [
        "  ".join(
            c.rjust(w) if k in right else c.ljust(w) for k, (c, w) in enumerate(zip(r, widths))
        ).rstrip()
        for r in [header, *rows]
    ]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def corridor_stream(steps: int, seed: int, n_rays: int = 16) -> tuple[np.ndarray, np.ndarray]:
    """Normalised range readings of a robot shuttling along a 1 m wide corridor that crosses
    another one at its middle. Returns (readings (steps, n_rays) in [0, 1], phase labels)."""
    rng = np.random.default_rng(seed)
    angles = 2 * np.pi * np.arange(n_rays) / n_rays
    half_width, arm, range_max = 0.5, 4.0, 4.0
    xs, labels = [], []
    pos, heading = -3.5, 1.0
    for _ in range(steps):
        pos += 0.25 * heading
        if abs(pos) > 3.5:
            heading = -heading
            pos = float(np.clip(pos, -3.5, 3.5))
        at_junction = abs(pos) < half_width
        c, s = np.cos(angles) * heading, np.sin(angles)
        with np.errstate(divide="ignore"):
            along = np.where(c > 0, (arm - pos * heading) / np.abs(c), np.inf)
            back = np.where(c < 0, (arm + pos * heading) / np.abs(c), np.inf)
            side_limit = arm if at_junction else half_width
            side = np.where(s != 0, side_limit / np.abs(s), np.inf)
        r = np.minimum(np.minimum(along, back), side)
        r = np.clip(r + rng.normal(0.0, 0.02, n_rays), 0.0, range_max) / range_max
        xs.append(r)
        if at_junction:
            labels.append("junction")
        else:  # the paper's groups 1 and 3: the nearer end wall behind or ahead
            labels.append("wall ahead" if pos * heading > 0 else "wall behind")
    return np.asarray(xs), np.asarray(labels)


def main(steps: int = 20000, seed: int = 0, params: GtsomParams | None = None) -> Gtsom:
    """The corridor demo: ``steps`` readings of :func:`corridor_stream` through a network of
    ``params`` (default GtsomParams()); prints its groups and where each wins."""
    xs, labels = corridor_stream(steps, seed)
    net = Gtsom(xs.shape[1], params if params is not None else GtsomParams())
    winners = net.step_many(xs)
    print(f"GTSOM demo: {steps} steps of 16 normalised range readings (seed {seed})")
    print(f"  {net!r}")
    print(f"  max quantisation error seen: {net.max_distance_seen:.3f}")
    groups = net.groups()
    label_of = group_of_units(net)
    tail = slice(steps // 2, None)  # after the network has settled
    print(f"  {len(groups)} group(s); where each wins over the last {steps - steps // 2} steps:")
    for g, members in enumerate(groups):
        wins = np.array([label_of.get(int(w), -1) == g for w in winners[tail]])
        if not wins.any():
            print(f"    group {g}: {len(members)} unit(s), no wins")
            continue
        names, counts = np.unique(labels[tail][wins], return_counts=True)
        share = ", ".join(f"{n} {c / wins.sum():.0%}" for n, c in zip(names, counts))
        print(f"    group {g}: {len(members)} unit(s), {wins.sum()} wins: {share}")
    return net


if __name__ == "__main__":
    main()
