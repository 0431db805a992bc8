"""Fuzzing the checkpoint readers (Gtsom, QLearner, the state spaces, GridMapper, and World and
every component inside an Agent's checkpoint): from_bytes, __setstate__ and pickle.

Every blob is a frame (cpp/src/detail/binary_io.hpp: tag, version, length, payload, FNV-1a
checksum), so a random change is refused by the checksum before any field is parsed. To reach
the field parsers too, the mutations here are applied either to the raw bytes or to the payload
of one frame (the outer one or one nested in it) whose length and checksum, and those of every
frame around it, are then written anew.

The properties: a mutated blob either loads or raises RuntimeError (the documented exception
of every from_bytes; nothing else: no ValueError, MemoryError, crash or hang); and what loads
is a true checkpoint: it saves back to the very same bytes and survives a few steps of use.
"""

from __future__ import annotations

import functools
import os
import pickle
import struct
from dataclasses import dataclass, field

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import gtsom_nav as gn

# ---- frames ---------------------------------------------------------------------------------

_FNV_OFFSET = 14695981039346656037
_FNV_PRIME = 1099511628211
_MASK = (1 << 64) - 1


def fnv1a(data: bytes) -> int:
    h = _FNV_OFFSET
    for b in data:
        h = ((h ^ b) * _FNV_PRIME) & _MASK
    return h


@dataclass
class Frame:
    """One checkpoint frame: its payload is a list of raw byte runs and nested frames."""

    tag: bytes
    version: int
    parts: list = field(default_factory=list)

    def payload(self) -> bytes:
        return b"".join(p if isinstance(p, bytes) else p.serialize() for p in self.parts)

    def serialize(self) -> bytes:
        payload = self.payload()
        body = (
            struct.pack("=I", len(self.tag))
            + self.tag
            + struct.pack("=IQ", self.version, len(payload))
            + payload
        )
        return body + struct.pack("=Q", fnv1a(body))

    def frames(self) -> list[Frame]:
        """This frame and every frame nested in it."""
        out = [self]
        for p in self.parts:
            if isinstance(p, Frame):
                out += p.frames()
        return out


def _frame_at(data: bytes, i: int) -> tuple[Frame, int] | None:
    """The well-formed frame starting at data[i] (checksum included), and its end; or None."""
    if i + 4 > len(data):
        return None
    (n,) = struct.unpack_from("=I", data, i)
    if not 0 < n < 64 or i + 4 + n + 12 > len(data):
        return None
    tag = data[i + 4 : i + 4 + n]
    if not all(65 <= c <= 90 or c == 95 for c in tag):  # the tags are A-Z and _
        return None
    version, size = struct.unpack_from("=IQ", data, i + 4 + n)
    start = i + 4 + n + 12
    end = start + size
    if end + 8 > len(data):
        return None
    (checksum,) = struct.unpack_from("=Q", data, end)
    if checksum != fnv1a(data[i:end]):
        return None
    return Frame(tag, version, _parse_parts(data[start:end])), end + 8


def _parse_parts(payload: bytes) -> list:
    parts, raw, i = [], bytearray(), 0
    while i < len(payload):
        found = _frame_at(payload, i) if payload[i] in range(1, 64) else None
        if found is None:
            raw.append(payload[i])
            i += 1
            continue
        if raw:
            parts.append(bytes(raw))
            raw = bytearray()
        parts.append(found[0])
        i = found[1]
    if raw:
        parts.append(bytes(raw))
    return parts


def parse_frame(blob: bytes) -> Frame:
    found = _frame_at(blob, 0)
    assert found is not None and found[1] == len(blob), "not one whole frame"
    return found[0]


# ---- mutations ------------------------------------------------------------------------------

#: Numbers a mutation writes over the bytes at an offset: the extremes of every field type.
EXTREMES = (
    [struct.pack("=i", v) for v in (0, 1, -1, 2, 2**31 - 1, -(2**31), 1 << 24, (1 << 24) + 1)]
    + [struct.pack("=q", v) for v in (0, -1, 2**63 - 1, -(2**63), 1 << 32, 1 << 36, 1 << 40)]
    + [struct.pack("=Q", v) for v in (2**64 - 1, (1 << 32) + 1, (1 << 20) + 1)]
    + [struct.pack("=d", v) for v in (0.0, -1.0, 1e308, -1e308, 5e-324, 1e-300)]
    + [struct.pack("=d", v) for v in (float("nan"), float("inf"), float("-inf"))]
    + [b"\x02", b"\xff", b"\x00"]
)


@st.composite
def mutation(draw, n: int):
    """One edit of a byte string of length n: (kind, offset, argument)."""
    kind = draw(st.sampled_from(["flip", "truncate", "insert", "delete", "number", "splice"]))
    at = draw(st.integers(0, max(n - 1, 0)))
    if kind == "flip":
        return kind, at, draw(st.integers(1, 255))
    if kind == "insert":
        return kind, at, draw(st.binary(min_size=1, max_size=16) | st.sampled_from(EXTREMES))
    if kind == "delete":
        return kind, at, draw(st.integers(1, 16))
    if kind == "number":
        return kind, at, draw(st.sampled_from(EXTREMES))
    if kind == "splice":  # a run copied from elsewhere in the same bytes
        return kind, at, (draw(st.integers(0, max(n - 1, 0))), draw(st.integers(1, 64)))
    return kind, at, None


def apply(data: bytes, edit) -> bytes:
    kind, at, arg = edit
    at = min(at, len(data))
    if kind == "flip":
        return data[:at] + bytes([data[at] ^ arg]) + data[at + 1 :] if at < len(data) else data
    if kind == "truncate":
        return data[:at]
    if kind == "insert":
        return data[:at] + arg + data[at:]
    if kind == "delete":
        return data[:at] + data[at + arg :]
    if kind == "number":
        return data[:at] + arg + data[at + len(arg) :]
    src, size = arg
    return data[:at] + data[src : src + size] + data[at + size :]


@functools.cache
def _tree(blob: bytes) -> Frame:
    return parse_frame(blob)


@st.composite
def mutated_blob(draw, blob: bytes):
    """A mutation of a valid checkpoint: 1 to 3 edits of one frame's payload (the outer frame's
    or a nested one's), re-framed with good lengths and checksums; or, one time in ten, of the
    raw bytes (the checksum's job)."""
    tree = _tree(blob)
    frames = tree.frames()
    target = draw(st.sampled_from(frames))
    if draw(st.integers(0, 9)) == 0:
        data = blob
        for _ in range(draw(st.integers(1, 3))):
            data = apply(data, draw(mutation(len(data))))
        return data
    data = target.payload()
    for _ in range(draw(st.integers(1, 3))):
        data = apply(data, draw(mutation(len(data))))
    saved = target.parts
    target.parts = [data]
    try:
        return tree.serialize()
    finally:
        target.parts = saved


# ---- valid checkpoints to mutate --------------------------------------------------------------


@functools.cache
def gtsom_blob() -> bytes:
    # Fast habituation and ageing: 80 steps grow 37 units, 57 edges and some removals.
    p = gn.GtsomParams(tau=0.5, removal_min_age=30, max_edge_age=20)
    g = gn.Gtsom(3, p)
    rng = np.random.default_rng(1)
    for _ in range(80):
        g.step(rng.random(3))
    return g.to_bytes()


@functools.cache
def q_learner_blob(planning_steps: int = 0) -> bytes:
    q = gn.QLearner(gn.QLearnerParams(planning_steps=planning_steps), seed=2)
    for s in range(5):
        q.add_state(s)
    for s in range(5):
        q.act(s)
        q.observe_reward(-1.0)
    q.act(2)  # held: a decision pending
    return q.to_bytes()


@functools.cache
def state_space_blob(kind: str) -> bytes:
    space = gn.make_state_space(gn.StateSpaceParams(kind=getattr(gn.StateSpaceKind, kind)))
    for i in range(20):
        space.identify(i % 3, gn.Pose2D(0.3 * i, 0.1 * i, 0.2 * i))
    return space.to_bytes()


def _scan() -> gn.RangeScan:
    n = 16
    return gn.RangeScan(
        ranges=np.full(n, 0.8), angle_min=-np.pi, angle_increment=2 * np.pi / n, range_max=5.0
    )


@functools.cache
def grid_mapper_blob(mode: str) -> bytes:
    m = gn.GridMapper(gn.GridMapperParams(mode=mode, initial_half_extent=1.0), seed=1)
    m.reset_episode(gn.Pose2D(0, 0, 0), _scan())
    for _ in range(5):
        m.update(_scan(), gn.Odometry(0.01, 0.0, 0.0))
    return m.to_bytes()


def agent_setup():
    params = gn.AgentParams()
    params.seed = 2
    params.mapper.mode = gn.LocalizationMode.odometry
    params.mapper.initial_half_extent = 1.0
    params.world.max_steps = 15
    return gn.Maze.builtin("cross"), params


@functools.cache
def agent_blob() -> bytes:
    maze, params = agent_setup()
    a = gn.Agent(maze, params)
    a.run(2)
    return a.to_bytes("fuzz")


# ---- the properties -----------------------------------------------------------------------------


def check_loads_or_refuses(load, blob: bytes, use=None):
    """`load(blob)` raises RuntimeError, or gives an object that saves back to `blob` exactly
    and that `use` can work with."""
    try:
        obj = load(blob)
    except RuntimeError:
        return None
    assert obj.to_bytes() == blob, "a loaded checkpoint does not save back to its bytes"
    if use is not None:
        try:
            use(obj)
        except ValueError:
            pass  # an input this (valid, if odd) state refuses, as documented: no crash
    return obj


def use_gtsom(g: gn.Gtsom) -> None:
    rng = np.random.default_rng(0)
    for _ in range(5):
        g.step(rng.random(g.input_dim))
    g.groups()
    g.to_bytes()


def use_q_learner(q: gn.QLearner) -> None:
    q.q_table()
    if q.current_state >= 0:
        q.observe_reward(-1.0)
    for s in list(q.states())[:3]:
        q.act(int(s))
        q.observe_reward(-1.0)
    q.end_episode(terminal=True)
    q.to_bytes()


def use_state_space(s) -> None:
    s.state_table()
    for i in range(5):
        s.identify(i % 3, gn.Pose2D(0.25 * i, 0.1, 0.0))
    s.to_bytes()


def use_grid_mapper(m: gn.GridMapper) -> None:
    m.occupancy_grid()
    m.reset_episode(gn.Pose2D(0, 0, 0), _scan())
    for _ in range(3):
        m.update(_scan(), gn.Odometry(0.01, 0.0, 0.0), gn.Pose2D(0, 0, 0))
    m.to_bytes()


def recorded_maze_name(blob: bytes) -> bytes | None:
    """The maze name an Agent checkpoint records (after the frame header and the tag), or None
    where the lengths on the way do not fit."""
    try:
        pos = 4 + int.from_bytes(blob[:4], "little") + 4 + 8
        pos += 8 + int.from_bytes(blob[pos : pos + 8], "little")
        n = int.from_bytes(blob[pos : pos + 8], "little")
    except ValueError:
        return None
    name = blob[pos + 8 : pos + 8 + n]
    return name if len(name) == n and n < 256 else None


class LoadedAgent:
    """An Agent loaded from a checkpoint tagged "fuzz", saved with the same tag. The maze is
    the cross under the name the checkpoint records: a checkpoint identifies its maze by the
    content hash, and the name is the caller's maze's (a renamed maze loads and saves under its
    own name), so the round trip checks every other byte."""

    def __init__(self, blob: bytes):
        maze, params = agent_setup()
        name = recorded_maze_name(blob)
        if name:
            maze = gn.Maze(maze.walls, maze.starts, maze.goal, name=name)
        self.agent = gn.Agent.from_bytes(maze, params, blob, "fuzz")

    def to_bytes(self) -> bytes:
        return self.agent.to_bytes("fuzz")


load_agent = LoadedAgent


def use_agent(a: LoadedAgent) -> None:
    a.agent.run(1)


@given(st.data())
def test_gtsom_from_bytes_mutated(data):
    blob = data.draw(mutated_blob(gtsom_blob()))
    check_loads_or_refuses(gn.Gtsom.from_bytes, blob, use_gtsom)


@pytest.mark.parametrize("planning_steps", [0, 3])
@given(data=st.data())
def test_q_learner_from_bytes_mutated(planning_steps, data):
    blob = data.draw(mutated_blob(q_learner_blob(planning_steps)))
    check_loads_or_refuses(gn.QLearner.from_bytes, blob, use_q_learner)


@pytest.mark.parametrize("kind", ["gtsom", "grid"])
@given(data=st.data())
def test_state_space_from_bytes_mutated(kind, data):
    blob = data.draw(mutated_blob(state_space_blob(kind)))
    check_loads_or_refuses(gn.StateSpace.from_bytes, blob, use_state_space)


@pytest.mark.parametrize("mode", ["odometry", "icp_slam", "scan_to_map"])
@given(data=st.data())
def test_grid_mapper_from_bytes_mutated(mode, data):
    blob = data.draw(mutated_blob(grid_mapper_blob(mode)))
    check_loads_or_refuses(gn.GridMapper.from_bytes, blob, use_grid_mapper)


@given(st.data())
def test_agent_from_bytes_mutated(data):
    """The Agent's frame holds the World's and every component's: each is mutated in turn."""
    blob = data.draw(mutated_blob(agent_blob()))
    check_loads_or_refuses(load_agent, blob, use_agent)


@given(st.binary(max_size=256))
def test_random_bytes_are_refused(blob):
    for load in (
        gn.Gtsom.from_bytes,
        gn.QLearner.from_bytes,
        gn.StateSpace.from_bytes,
        gn.GridMapper.from_bytes,
        load_agent,
    ):
        with pytest.raises(RuntimeError):
            load(blob)


def test_the_frames_are_found():
    """The fuzzer reaches the nested frames: the Agent's holds the World's and the others."""
    tags = {f.tag for f in parse_frame(agent_blob()).frames()}
    assert {b"AGENT", b"WORLD", b"GTSOM", b"QLEARNER", b"GRID_MAPPER", b"STATE_SPACE"} <= tags
    assert parse_frame(gtsom_blob()).serialize() == gtsom_blob()


# ---- __setstate__ and pickle --------------------------------------------------------------------


def _fresh(cls):
    return {
        gn.Gtsom: lambda: gn.Gtsom(3),
        gn.QLearner: gn.QLearner,
        gn.GridMapper: gn.GridMapper,
        gn.GtsomStateSpace: gn.GtsomStateSpace,
        gn.GridStateSpace: gn.GridStateSpace,
    }[cls]()


SETSTATE_CASES = [
    (gn.Gtsom, gtsom_blob),
    (gn.QLearner, q_learner_blob),
    (gn.GridMapper, lambda: grid_mapper_blob("odometry")),
    (gn.GtsomStateSpace, lambda: state_space_blob("gtsom")),
    (gn.GridStateSpace, lambda: state_space_blob("grid")),
]


@pytest.mark.parametrize(("cls", "blob"), SETSTATE_CASES, ids=lambda c: getattr(c, "__name__", ""))
def test_setstate_on_a_live_object_loads_or_raises(cls, blob):
    """Regression: ``Gtsom().__setstate__(os.urandom(64))`` raised nothing (pybind11
    ignores a second __init__, and py::pickle's __setstate__ is one), nor did a valid state
    change the object."""
    obj = _fresh(cls)
    with pytest.raises(RuntimeError):
        obj.__setstate__(os.urandom(64))
    obj.__setstate__(blob())
    assert obj.to_bytes() == blob()
    again = pickle.loads(pickle.dumps(obj))
    assert type(again) is cls and again.to_bytes() == blob()


# ---- regressions found by the fuzzing (each failed before its fix) ----------------------------


def _gtsom_with_edge_of_unit_0_to(to: int) -> bytes:
    """gtsom_blob() with the first edge of storage unit 0 pointing at unit `to` instead, and
    only at that end (the payload re-framed with a good checksum)."""
    g = gn.Gtsom.from_bytes(gtsom_blob())
    tree = parse_frame(gtsom_blob())
    payload = bytearray(tree.payload())
    empty = parse_frame(gn.Gtsom(3, g.params).to_bytes()).payload()
    unit0 = len(empty) - 28  # before next_id, p, steps, the run of novel steps
    edge0 = unit0 + 8 + 8 * g.weight_dim + 32 + 8
    assert struct.unpack_from("=Q", payload, edge0 - 8)[0] >= 1  # unit 0 has an edge
    struct.pack_into("=i", payload, edge0, to)
    tree.parts = [bytes(payload)]
    return tree.serialize()


def test_an_edge_stored_at_one_end_only_is_refused():
    """Loaded before the fix; the next step that made unit 0 the winner dereferenced the
    missing other end (find_edge(...)->age) and crashed the process."""
    g = gn.Gtsom.from_bytes(gtsom_blob())
    neighbours = set(g.neighbours(int(g.ids[0])))
    to = next(i for i in range(1, g.n_units) if int(g.ids[i]) not in neighbours)
    with pytest.raises(RuntimeError, match="GTSOM checkpoint corrupt: edges"):
        gn.Gtsom.from_bytes(_gtsom_with_edge_of_unit_0_to(to))


def test_a_parameter_out_of_range_is_a_runtime_error():
    """Was ValueError (the constructor's check) where from_bytes documents RuntimeError."""
    tree = parse_frame(gtsom_blob())
    payload = bytearray(tree.payload())
    struct.pack_into("=d", payload, 4, float("nan"))  # the first parameter, after input_dim
    tree.parts = [bytes(payload)]
    with pytest.raises(RuntimeError, match="checkpoint corrupt: GTSOM: GtsomParams"):
        gn.Gtsom.from_bytes(tree.serialize())


@pytest.mark.parametrize("where", ["gtsom input_dim", "qlearner n_actions"])
def test_a_huge_count_is_refused_before_it_is_allocated(where):
    """Was MemoryError (std::bad_alloc), or the out-of-memory killer: 2^31 - 1 inputs or
    actions made the constructor allocate 16 GB before anything else was read."""
    blob, load = (
        (gtsom_blob(), gn.Gtsom.from_bytes)
        if where.startswith("gtsom")
        else (q_learner_blob(), gn.QLearner.from_bytes)
    )
    tree = parse_frame(blob)
    payload = bytearray(tree.payload())
    struct.pack_into("=i", payload, 0, 2**31 - 1)  # both payloads start with that int
    tree.parts = [bytes(payload)]
    with pytest.raises(RuntimeError, match="checkpoint corrupt"):
        load(tree.serialize())


def _with_generator_text(blob: bytes, edit, tag: bytes) -> bytes:
    """The checkpoint with the text of the random engine state in frame `tag` changed by
    `edit`, its length prefix and the frames written anew."""
    tree = parse_frame(blob)
    frame = next(f for f in tree.frames() if f.tag == tag)
    payload = frame.payload()
    for i in range(len(payload) - 8):
        (n,) = struct.unpack_from("=Q", payload, i)
        text = payload[i + 8 : i + 8 + n]
        if 1000 < n < 20000 and len(text) == n and set(text) <= set(b"0123456789 -.e+"):
            new = edit(text)
            frame.parts = [payload[:i] + struct.pack("=Q", len(new)) + new + payload[i + 8 + n :]]
            return tree.serialize()
    raise AssertionError("no generator state found")


@pytest.mark.parametrize(
    "load, blob, tag",
    [
        (gn.QLearner.from_bytes, q_learner_blob, b"QLEARNER"),
        (gn.GridMapper.from_bytes, lambda: grid_mapper_blob("odometry"), b"GRID_MAPPER"),
        (load_agent, agent_blob, b"WORLD"),
    ],
    ids=["qlearner", "grid_mapper", "world"],
)
def test_stray_text_in_a_generator_state_is_refused(load, blob, tag):
    """Loaded before the fix (operator>> skips a leading space and ignores what follows the
    engine), and saved back without it: a loaded checkpoint must save back to its own bytes."""
    assert load(_with_generator_text(blob(), lambda t: t, tag)).to_bytes() == blob()
    for edit in (lambda t: t + b" ", lambda t: b" " + t, lambda t: t + b" 7"):
        with pytest.raises(RuntimeError, match="generator"):
            load(_with_generator_text(blob(), edit, tag))


@pytest.mark.parametrize(
    "load, blob, kind",
    [
        (gn.StateSpace.from_bytes, lambda: state_space_blob("gtsom"), b"\x00"),
        (gn.StateSpace.from_bytes, lambda: state_space_blob("grid"), b"\x01"),
    ],
    ids=["gtsom", "grid"],
)
def test_a_state_space_whose_params_name_another_kind_is_refused(load, blob, kind):
    """Loaded before the fix, the constructor overwriting params.kind: saved back otherwise."""
    tree = parse_frame(blob())
    payload = tree.payload()
    other = b"\x01" if kind == b"\x00" else b"\x00"
    assert payload[0:1] == kind and payload[1:2] == kind  # the frame's kind, then params.kind
    tree.parts = [payload[:1] + other + payload[2:]]
    with pytest.raises(RuntimeError, match=r"params\.kind"):
        load(tree.serialize())


def test_a_flag_byte_other_than_0_or_1_is_refused():
    """QLearner's in_episode (the byte before its three counters and, without planning, the
    empty model list, the planning count and the empty sweep queue) read as 'not 0': 2 loaded
    as True and saved back as 1."""
    tree = parse_frame(q_learner_blob())
    payload = tree.payload()
    flag = len(payload) - 3 * 8 - 8 - 8 - 8 - 1
    assert payload[flag] in (0, 1)
    tree.parts = [payload[:flag] + b"\x02" + payload[flag + 1 :]]
    with pytest.raises(RuntimeError, match="in episode is not a boolean"):
        gn.QLearner.from_bytes(tree.serialize())


def test_a_planning_model_of_an_unknown_state_or_action_is_refused():
    """The last model's (state, action) in the payload's tail: state i64, action i32, return,
    bootstrap, next state, update time, then the planning count (i64) and the sweep's empty
    queue (its count, i64)."""
    tree = parse_frame(q_learner_blob(planning_steps=3))
    payload = tree.payload()
    assert gn.QLearner.from_bytes(tree.serialize()).n_modelled == 5
    at = len(payload) - 8 - 8 - (8 + 8 + 8 + 8 + 4 + 8)  # the last model's state id
    for offset, value in ((0, (99).to_bytes(8, "little")), (8, (7).to_bytes(4, "little"))):
        tree.parts = [payload[: at + offset] + value + payload[at + offset + len(value) :]]
        with pytest.raises(RuntimeError, match="QLEARNER checkpoint corrupt: model 4"):
            gn.QLearner.from_bytes(tree.serialize())


def test_a_maze_name_that_is_not_utf8_is_quoted_in_the_error():
    """Was UnicodeDecodeError: the message quoted the checkpoint's bytes, and pybind11 could not
    make a str of them."""
    tree = parse_frame(agent_blob())
    payload = tree.payload()
    at = payload.index(b"cross")  # the maze name, after the tag
    tree.parts = [payload[:at] + b"cr\xffss" + payload[at + 5 :]]
    # The maze is identified by its content hash: the name is quoted when the hash differs.
    cross, params = agent_setup()
    g = cross.goal
    moved = gn.Maze(cross.walls, cross.starts, gn.Goal(g.x, g.y - 0.25, g.radius), name="cross")
    with pytest.raises(RuntimeError, match=r"checkpoint is of maze 'cr\\xffss' \(content hash"):
        gn.Agent.from_bytes(moved, params, tree.serialize(), "fuzz")
