"""
C++ core of gtsom-nav (GTSOM network, maze world, mapper, agent). Import `gtsom_nav`, not this module.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import os
import typing
__all__: list[str] = ['Action', 'Agent', 'AgentParams', 'AgentStep', 'AnchorMode', 'Bounds', 'CellCount', 'DEFAULT_GOAL_RADIUS', 'DEFAULT_ROBOT_RADIUS', 'EdgeAging', 'EpisodeRecord', 'EvaluationEpisode', 'EvaluationParams', 'ExplorationParams', 'Goal', 'GridMapper', 'GridMapperParams', 'GridStateSpace', 'Gtsom', 'GtsomInputParams', 'GtsomParams', 'GtsomStateSpace', 'GtsomStep', 'InheritScope', 'LocalizationMode', 'MAX_GRID_CELLS', 'MapAccuracy', 'MapperEpisodeRecord', 'MapperUpdate', 'Maze', 'NO_STATE', 'OccupancyGrid', 'Odometry', 'Outcome', 'PlanningOrder', 'Pose2D', 'QLearner', 'QLearnerParams', 'RangeScan', 'RemovalGuard', 'RewardMode', 'Segment', 'StateInfo', 'StateObservation', 'StateQuery', 'StateSpace', 'StateSpaceKind', 'StateSpaceParams', 'StimulusMode', 'World', 'WorldBatch', 'WorldParams', 'WorldStep', 'component_seed', 'evaluate', 'evaluation_seed', 'forward_blocked', 'make_state_space', 'mrpt_icp_slam_trajectory', 'ray_layout', 'read_rawlog_arrays', 'reduce_scans', 'replay_scans', 'simplemap_to_occupancy_grid', 'write_rawlog', 'write_simplemap']
class Pose2D:
    """
    A pose in the plane: x, y in metres, theta in radians.
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, other: Pose2D) -> bool:
        ...
    def __init__(self, x: typing.SupportsFloat | typing.SupportsIndex = 0.0, y: typing.SupportsFloat | typing.SupportsIndex = 0.0, theta: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __iter__(self) -> collections.abc.Iterator:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def theta(self) -> float:
        """
        radians, counter-clockwise from +x
        """
    @theta.setter
    def theta(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x(self) -> float:
        """
        metres
        """
    @x.setter
    def x(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> float:
        """
        metres
        """
    @y.setter
    def y(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Odometry:
    """
    An odometry increment in the robot frame of the previous pose.
    """
    def __init__(self, dx: typing.SupportsFloat | typing.SupportsIndex = 0.0, dy: typing.SupportsFloat | typing.SupportsIndex = 0.0, dtheta: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __iter__(self) -> collections.abc.Iterator:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def dtheta(self) -> float:
        """
        heading change, radians
        """
    @dtheta.setter
    def dtheta(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dx(self) -> float:
        """
        forward displacement, metres
        """
    @dx.setter
    def dx(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dy(self) -> float:
        """
        leftward displacement, metres
        """
    @dy.setter
    def dy(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class StimulusMode:
    """
    Which units receive a stimulus S_i in the habituation update (eq. 2).
    
    Members:
    
      all_units : Every unit: S_i = exp(-||z - w_i||) (eq. 3 read literally; the paper's reading).
    
      winner_and_neighbours : As in GWR: the winner and its graph neighbours get S_i = exp(-||z - w_i||), others 0.
    
      winner_only : Only the winner, with S_v = 1 ("it fired", as GWR's firing counter); others 0. Under a steady input the winner's h settles at kappa / (kappa + gamma), independent of how far the input is, so insertion (h_v < h_T) stays possible for distant inputs (docs/design.md §2.3).
    """
    __members__: typing.ClassVar[dict[str, StimulusMode]]
    all_units: typing.ClassVar[StimulusMode]
    winner_and_neighbours: typing.ClassVar[StimulusMode]
    winner_only: typing.ClassVar[StimulusMode]
    @typing.overload
    def __eq__(self, other: StimulusMode) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: StimulusMode) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class RemovalGuard:
    """
    What keeps a fresh unit (h = 1 at insertion) from being removed as "unused" at once.
    
    Members:
    
      none : No guard: any unit above removal_habituation goes (removes most new units at once).
    
      once_habituated : Only a unit whose habituation has once fallen below habituation_threshold (docs/design.md §2). A unit that is never used enough to habituate is never removed by this rule.
    
      min_age : Only a unit that has been in the network for at least removal_min_age steps.
    """
    __members__: typing.ClassVar[dict[str, RemovalGuard]]
    min_age: typing.ClassVar[RemovalGuard]
    none: typing.ClassVar[RemovalGuard]
    once_habituated: typing.ClassVar[RemovalGuard]
    @typing.overload
    def __eq__(self, other: RemovalGuard) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: RemovalGuard) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class EdgeAging:
    """
    When the winner's edges age (the graph's rule, docs/design.md §2.1 "Edges"; §2.4).
    
    Members:
    
      every_win : At every win (GNG's and GWR's rule, the paper's reading): an edge the two nearest units no longer refresh goes after max_edge_age wins of one of its ends.
    
      novel_win : Only at a novel win, one whose activity exp(-||z - w_v||) is below a_T (the insertion test of eq. 6): an input the winner already matches says nothing about the links between units, so a route repeated exactly does not take the graph apart.
    """
    __members__: typing.ClassVar[dict[str, EdgeAging]]
    every_win: typing.ClassVar[EdgeAging]
    novel_win: typing.ClassVar[EdgeAging]
    @typing.overload
    def __eq__(self, other: EdgeAging) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: EdgeAging) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class GtsomParams:
    """
    Parameters of the GTSOM network; the defaults are this library's reading of eqs. 1-6 (docs/design.md §2.3), GtsomParams.paper() the paper's, literally (docs/design.md §3). Keyword-constructible and validated.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def paper() -> GtsomParams:
        """
        The paper's reading, literally: every value of docs/design.md §3, eq. 3 stimulating every unit, no cap on e_v, removal guarded by once_habituated.
        """
    def __copy__(self) -> GtsomParams:
        ...
    def __deepcopy__(self, memo: dict) -> GtsomParams:
        ...
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Keyword constructor: every field has a default; unknown keys and bad values raise.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: dict) -> None:
        ...
    def copy(self) -> GtsomParams:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (name -> value).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def activity_threshold(self) -> float:
        """
        a_T of eq. 6 (activity threshold): insert when exp(-||z - w_v||) < a_T. In (0, 1]; sets the granularity (higher: more units).
        """
    @activity_threshold.setter
    def activity_threshold(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha(self) -> float:
        """
        Integrator constant alpha of the temporal memory (eq. 1), in [0, 1).
        """
    @alpha.setter
    def alpha(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def beta(self) -> float:
        """
        Differentiator constant beta of the temporal memory (eq. 1), in [0, 1).
        """
    @beta.setter
    def beta(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def edge_aging(self) -> EdgeAging:
        """
        When the winner's edges age (the paper: every_win). novel_win keeps the groups of a long run on one route (docs/design.md §2.4); it is an option, off by default.
        """
    @edge_aging.setter
    def edge_aging(self, value: EdgeAging) -> None:
        ...
    @property
    def gamma(self) -> float:
        """
        Habituation decay constant gamma (eq. 2), >= 0.
        """
    @gamma.setter
    def gamma(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def habituation_threshold(self) -> float:
        """
        Habituation threshold h_T (eq. 6): insert only when the winner's h_v < h_T. In (0, 1]; sets the growing speed (higher: faster growth).
        """
    @habituation_threshold.setter
    def habituation_threshold(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kappa(self) -> float:
        """
        Habituation recovery constant kappa (eq. 2), >= 0. A steadily firing winner settles at h = kappa / (kappa + gamma) = 0.09 (the paper: 1.0, which settles at 0.5).
        """
    @kappa.setter
    def kappa(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def keep_last_edge(self) -> bool:
        """
        An edge that is its other end's last edge does not age out, so a unit goes only as unused (removal_habituation; docs/notes/core.md §9). The paper: false (GNG's pruning).
        """
    @keep_last_edge.setter
    def keep_last_edge(self, value: bool) -> None:
        ...
    @property
    def max_edge_age(self) -> int:
        """
        I_max: an edge whose age exceeds this many steps is removed. >= 1. (The paper: 100; at 50 the agent's network falls into the paper's kind of groups, docs/design.md §2.3.)
        """
    @max_edge_age.setter
    def max_edge_age(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_units(self) -> int:
        """
        Hard cap on the number of units (0: no cap). Insertion stops at the cap.
        """
    @max_units.setter
    def max_units(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_winner_rate(self) -> float:
        """
        Upper bound on the winner's learning rate e_v (eq. 5 gives e_v = 1 whenever the quantisation error is the largest seen so far). In (0, 1]; 1 = no cap (the paper).
        """
    @max_winner_rate.setter
    def max_winner_rate(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def neighbour_rate_divisor(self) -> float:
        """
        Neighbour learning rate e_n = e_v / neighbour_rate_divisor (eq. 5). >= 1.
        """
    @neighbour_rate_divisor.setter
    def neighbour_rate_divisor(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def novelty_steps(self) -> int:
        """
        Insert (eq. 6) only once the activity has stayed below a_T for this many consecutive steps. >= 1 (the paper: 1, the first such step). At 2 a lone noise sample past the threshold no longer makes a unit; a new situation, which lasts, still does (docs/design.md §2.3).
        """
    @novelty_steps.setter
    def novelty_steps(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def removal_guard(self) -> RemovalGuard:
        """
        Guard against removing a fresh unit (h = 1 at insertion) by habituation (the paper's reading: once_habituated).
        """
    @removal_guard.setter
    def removal_guard(self, value: RemovalGuard) -> None:
        ...
    @property
    def removal_habituation(self) -> float:
        """
        A unit is "unused", and removed, when its habituation exceeds this value ("very close to 1"). In (0, 1]. Recovering from 0.09 at rate tau * kappa, a unit passes 0.999 after ~34k steps without a win (the paper's 0.99: ~23k).
        """
    @removal_habituation.setter
    def removal_habituation(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def removal_min_age(self) -> int:
        """
        With RemovalGuard::min_age: steps a unit must have lived before it can be removed as unused. >= 1.
        """
    @removal_min_age.setter
    def removal_min_age(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stimulus(self) -> StimulusMode:
        """
        Which units are stimulated in the habituation update (the paper: all_units).
        """
    @stimulus.setter
    def stimulus(self, value: StimulusMode) -> None:
        ...
    @property
    def tau(self) -> float:
        """
        Habituation rate tau (eq. 2), per step, in (0, 1].
        """
    @tau.setter
    def tau(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def temporal_memory(self) -> bool:
        """
        Feed z = [x, y] (true) or z = x alone (false: a plain growing network, no temporal memory).
        """
    @temporal_memory.setter
    def temporal_memory(self, value: bool) -> None:
        ...
class GtsomStep:
    """
    What one call of Gtsom.step did.
    """
    def __repr__(self) -> str:
        ...
    @property
    def distance(self) -> float:
        """
        quantisation error ||z - w_v|| before adaptation
        """
    @property
    def inserted(self) -> int:
        """
        id of the unit created now, or -1
        """
    @property
    def removed(self) -> list[int]:
        """
        ids of the units removed now (a list)
        """
    @property
    def second(self) -> int:
        """
        id of the second-best unit s, or -1
        """
    @property
    def winner(self) -> int:
        """
        id of the best-matching unit v
        """
class Gtsom:
    """
    A growing temporal self-organizing map (GTSOM).
    
    Each step takes one raw input vector x (length ``input_dim``), passes it through the
    differentiator-integrator memory, and lets the units compete for z = [x, y]. The network
    inserts units where the input is new, adapts the winner and its neighbours, habituates, and
    removes old edges and unused units. Unit ids are stable and never reused.
    
    Every array property returns a new array (a copy): it does not change as the network learns.
    One network may be shared between Python threads: while ``step_many`` runs (GIL released),
    any other call on the network from another thread raises RuntimeError ("Gtsom: busy in
    step_many() on another thread"); it does not wait.
    """
    @staticmethod
    def from_bytes(data: bytes) -> Gtsom:
        """
        a network from to_bytes(); RuntimeError on a wrong or corrupt buffer
        """
    def __contains__(self, unit_id: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def __getstate__(self) -> bytes:
        ...
    def __init__(self, input_dim: typing.SupportsInt | typing.SupportsIndex, params: GtsomParams = ...) -> None:
        """
        Create an empty network for inputs of ``input_dim`` components.
        """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: bytes) -> None:
        """
        Load a to_bytes() checkpoint into this object (unpickling calls it); RuntimeError on a wrong or corrupt state, which leaves the object unchanged.
        """
    def group_labels(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        index into groups() of every unit, in ids order
        """
    def group_of(self, unit_id: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.int64]:
        """
        the group (connected component) of one unit, sorted; IndexError for an unknown id
        """
    def groups(self) -> list:
        """
        connected components of the unit graph (the paper's groups): a list of id arrays, each sorted, ordered by smallest id
        """
    def neighbours(self, unit_id: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.int64]:
        """
        graph neighbours of one unit, sorted; IndexError for an unknown id
        """
    def reset_memory(self) -> None:
        """
        Clear the temporal memory (e.g. at an episode start); units and edges stay.
        """
    def step(self, x: numpy.typing.ArrayLike) -> GtsomStep:
        """
        One step on a 1-D input of any real dtype (contiguous or not). Returns a GtsomStep. Raises (and changes nothing) on a wrong length, NaN/inf or a non-numeric array.
        """
    def step_many(self, X: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.int64]:
        """
        Run one step per row of a (T, input_dim) array in C++ (the GIL released); returns the T winner ids. The whole array is checked before the first step. While it runs, any other call on this network (from another thread) raises RuntimeError.
        """
    def to_bytes(self) -> bytes:
        """
        the whole network in the versioned binary format
        """
    def weight(self, unit_id: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        weight vector of one unit (a copy); IndexError for an unknown id
        """
    @property
    def edge_ages(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        age of each edge, in the row order of edges; a copy
        """
    @property
    def edges(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        edges as (n_edges, 2) unit ids, each row (a, b) with a < b, rows sorted; a copy
        """
    @property
    def habituation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        habituation of each unit, in ids order; a copy
        """
    @property
    def ids(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        unit ids in storage order (the row order of weights and habituation); a copy
        """
    @property
    def input_dim(self) -> int:
        ...
    @property
    def last_input(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        the latest z = [x, y] the units saw; a copy
        """
    @property
    def max_distance_seen(self) -> float:
        """
        the running maximum p(t) of eq. 5
        """
    @property
    def memory(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        the temporal memory (x_bar, y) of eq. 1; copies
        """
    @property
    def n_edges(self) -> int:
        ...
    @property
    def n_units(self) -> int:
        ...
    @property
    def params(self) -> GtsomParams:
        """
        the parameters (a copy)
        """
    @property
    def steps(self) -> int:
        """
        steps taken so far
        """
    @property
    def weight_dim(self) -> int:
        """
        dimension of z: 2*input_dim with temporal memory, else input_dim
        """
    @property
    def weights(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        weights, (n_units, weight_dim), rows in ids order; a copy
        """
class LocalizationMode:
    """
    How the mapper estimates the robot's pose, i.e. at which pose each scan enters the grid.
    
    Members:
    
      icp_slam : ICP-SLAM as in MRPT's CMetricMapBuilderICP (built here on CICP): each scan is matched by ICP against a points map of the raw scan points. With 16 rays that map is too sparse: in the cross maze it did no better than odometry (tools/bench/bench_mapper), hence not the default.
    
      scan_to_map : Scan-to-map ICP (MRPT's CICP): each scan is matched, from the odometry prediction, against a dense points map made of the occupied cells of this mapper's own grid. Dense wall points make point-to-point ICP behave like point-to-line matching, which sparse 16-ray scans (what CMetricMapBuilderICP matches against) cannot. The default.
    
      odometry : Dead reckoning: odometry increments composed, nothing corrects the drift. The honest baseline every other mode must beat.
    
      ground_truth : The simulator's true pose, given to update(). For ablations and for building reference maps only: a real robot has no such input.
    
      mcl : MRPT's particle filter (CMonteCarloLocalization2D) on a map saved by an earlier run (GridMapper's prior_map). The prior map is kept as is: no scan is inserted.
    """
    __members__: typing.ClassVar[dict[str, LocalizationMode]]
    ground_truth: typing.ClassVar[LocalizationMode]
    icp_slam: typing.ClassVar[LocalizationMode]
    mcl: typing.ClassVar[LocalizationMode]
    odometry: typing.ClassVar[LocalizationMode]
    scan_to_map: typing.ClassVar[LocalizationMode]
    @typing.overload
    def __eq__(self, other: LocalizationMode) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: LocalizationMode) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class GridMapperParams:
    """
    Parameters of a GridMapper; keyword-constructible and validated. `mode` takes a LocalizationMode or a member's name (e.g. 'scan_to_map').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def real_scanner() -> GridMapperParams:
        """
        The parameters for a real laser scanner and a real robot's odometry (e.g. a SICK LMS: 361 rays over 180 degrees, 80 m): the defaults with a real robot's odometry noise (odom_alpha1..4 = 0.01) and the ICP settings of MRPT's icp-slam_demo_classic.ini. Tuned on MRPT's SENA log against MRPT's ICP-SLAM (docs/design.md, "Real scans").
        """
    def __copy__(self) -> GridMapperParams:
        ...
    def __deepcopy__(self, memo: dict) -> GridMapperParams:
        ...
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Keyword constructor: every field has a default; unknown keys and bad values raise.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: dict) -> None:
        ...
    def copy(self) -> GridMapperParams:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (name -> value).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def hit_probability(self) -> float:
        """
        Probability written into a cell by one hit (MRPT's maxOccupancyUpdateCertainty), in (0.5, 1). A free pass moves the cell by the same log-odds amount toward 0.
        """
    @hit_probability.setter
    def hit_probability(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_alpha(self) -> float:
        """
        Factor in (0, 1) by which the thresholds shrink when ICP has converged at one level.
        """
    @icp_alpha.setter
    def icp_alpha(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_decimation(self) -> int:
        """
        ICP pairs one scan point in this many (MRPT's corresponding_points_decimation; the offset turns at each shrinking of the thresholds, so every point takes part over a match), in [1, 64]. A match's cost is proportional to the points paired: 1 suits the simulator's 16 rays; a scanner of one ray per degree needs far fewer (MRPT's own icp-slam_demo_classic.ini pairs one point in 5 of its 361).
        """
    @icp_decimation.setter
    def icp_decimation(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_gate_floor_theta(self) -> float:
        """
        ... plus this, radians.
        """
    @icp_gate_floor_theta.setter
    def icp_gate_floor_theta(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_gate_floor_xy(self) -> float:
        """
        ... plus this, metres.
        """
    @icp_gate_floor_xy.setter
    def icp_gate_floor_xy(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_gate_sigmas(self) -> float:
        """
        scan_to_map: a match is refused when it moves the pose further from the odometry prediction than this many standard deviations of the predicted uncertainty plus the floors below. Guards against ICP sliding into a similar-looking place (the cross maze is 4-way symmetric) and widens by itself while matches fail.
        """
    @icp_gate_sigmas.setter
    def icp_gate_sigmas(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_heading_retries(self) -> int:
        """
        scan_to_map: when the match from the prediction fails, ICP is retried from this many other headings (+1, -1, +2, -2, ... predicted standard deviations away, at least 0.02 rad each); the best accepted match wins. 0 disables the retries. <= 16.
        """
    @icp_heading_retries.setter
    def icp_heading_retries(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_insertion_ang_distance(self) -> float:
        """
        ... or turned this much, radians.
        """
    @icp_insertion_ang_distance.setter
    def icp_insertion_ang_distance(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_insertion_lin_distance(self) -> float:
        """
        icp_slam: a scan enters the builder's points map once the robot has moved this far since the last insertion, metres...
        """
    @icp_insertion_lin_distance.setter
    def icp_insertion_lin_distance(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_localization_ang_distance(self) -> float:
        """
        ... or turned this much, radians.
        """
    @icp_localization_ang_distance.setter
    def icp_localization_ang_distance(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_localization_lin_distance(self) -> float:
        """
        icp_slam: scan-to-map ICP runs once the robot has moved this far since the last ICP, metres...
        """
    @icp_localization_lin_distance.setter
    def icp_localization_lin_distance(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_max_iterations(self) -> int:
        """
        Maximum ICP iterations per match (>= 1).
        """
    @icp_max_iterations.setter
    def icp_max_iterations(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_min_goodness(self) -> float:
        """
        A match is accepted when more than this fraction of the scan's points found a correspondence (MRPT's default 0.40 accepted bad matches with 16 rays). In [0, 1].
        """
    @icp_min_goodness.setter
    def icp_min_goodness(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_points_fuse_distance(self) -> float:
        """
        icp_slam: new map points closer than this to an existing point are fused with it, metres. Keeps the builder's points map (and ICP's cost) bounded on revisits.
        """
    @icp_points_fuse_distance.setter
    def icp_points_fuse_distance(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_reference_rebuild_interval(self) -> int:
        """
        scan_to_map: the points map of occupied cells grows as cells become occupied, and is rebuilt from the echoes of the cells still occupied every this many steps (>= 1).
        """
    @icp_reference_rebuild_interval.setter
    def icp_reference_rebuild_interval(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_smallest_threshold_dist(self) -> float:
        """
        Smallest correspondence distance, metres: the final match precision.
        """
    @icp_smallest_threshold_dist.setter
    def icp_smallest_threshold_dist(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_threshold_ang(self) -> float:
        """
        Initial correspondence angular distance, radians (MRPT's default).
        """
    @icp_threshold_ang.setter
    def icp_threshold_ang(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_threshold_dist(self) -> float:
        """
        Initial correspondence distance, metres; shrunk by icp_alpha down to icp_smallest_threshold_dist as ICP converges. MRPT's default 0.75 m let scan points in unmapped parts of a corridor pair with the mapped end of it and drag the pose along.
        """
    @icp_threshold_dist.setter
    def icp_threshold_dist(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial_half_extent(self) -> float:
        """
        Half-size of the grid allocated at construction, metres, centred on the first start pose. The grid grows by itself when scans reach beyond it.
        """
    @initial_half_extent.setter
    def initial_half_extent(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_map_size(self) -> float:
        """
        Largest width and height the grid may grow to, metres: a bound on memory (at resolution 0.05 m, 400 m is 8000 x 8000 one-byte cells, 64 MB). A start pose or an odometry increment that would put the robot's sensor range beyond it is refused (std::invalid_argument naming the pose and this field). At least 2 initial_half_extent and at most 40000 cells of resolution.
        """
    @max_map_size.setter
    def max_map_size(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mcl_init_std_theta(self) -> float:
        """
        ... and radians.
        """
    @mcl_init_std_theta.setter
    def mcl_init_std_theta(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mcl_init_std_xy(self) -> float:
        """
        Initial spread of the particles around a start pose (the start is known), metres.
        """
    @mcl_init_std_xy.setter
    def mcl_init_std_xy(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mcl_particles(self) -> int:
        """
        particles per filter (fixed sample size), >= 1
        """
    @mcl_particles.setter
    def mcl_particles(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mcl_sigma_hit(self) -> float:
        """
        Likelihood-field sensor model: standard deviation of a hit around a wall, metres.
        """
    @mcl_sigma_hit.setter
    def mcl_sigma_hit(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mode(self) -> LocalizationMode:
        """
        how poses are estimated (LocalizationMode or its name)
        """
    @mode.setter
    def mode(self, value: LocalizationMode | str) -> None:
        ...
    @property
    def odom_alpha1(self) -> float:
        """
        rotation variance per squared rotation, rad² per rad²
        """
    @odom_alpha1.setter
    def odom_alpha1(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha2(self) -> float:
        """
        rotation variance per squared translation, rad² per m²
        """
    @odom_alpha2.setter
    def odom_alpha2(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha3(self) -> float:
        """
        translation variance per squared translation, m² per m²
        """
    @odom_alpha3.setter
    def odom_alpha3(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha4(self) -> float:
        """
        translation variance per squared rotation, m² per rad²
        """
    @odom_alpha4.setter
    def odom_alpha4(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_min_std_theta(self) -> float:
        """
        noise floor on the heading per step, radians (> 0)
        """
    @odom_min_std_theta.setter
    def odom_min_std_theta(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_min_std_xy(self) -> float:
        """
        noise floor on x and y per step, metres (> 0)
        """
    @odom_min_std_xy.setter
    def odom_min_std_xy(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def resolution(self) -> float:
        """
        grid cell size, metres (> 0)
        """
    @resolution.setter
    def resolution(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class MapperUpdate:
    """
    What one GridMapper.update estimated.
    """
    def __repr__(self) -> str:
        ...
    @property
    def corrected(self) -> bool:
        """
        a scan match corrected the pose this step
        """
    @property
    def covariance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        3x3 covariance of (x, y, theta), m^2 / m rad / rad^2 (a copy)
        """
    @property
    def has_covariance(self) -> bool:
        """
        False in ground_truth mode
        """
    @property
    def pose(self) -> Pose2D:
        """
        estimated pose after the step, world frame
        """
    @property
    def position_error(self) -> float:
        """
        distance to the true position, metres; NaN without a true pose
        """
class MapperEpisodeRecord:
    """
    Trajectory error of one episode.
    """
    def __repr__(self) -> str:
        ...
    @property
    def ate(self) -> float:
        """
        absolute trajectory error: RMSE of position, metres (NaN if none)
        """
    @property
    def evaluated_steps(self) -> int:
        """
        of which had a true pose
        """
    @property
    def final_position_error(self) -> float:
        """
        error at the last evaluated step, metres (NaN if none)
        """
    @property
    def steps(self) -> int:
        """
        update() calls in the episode
        """
class MapAccuracy:
    """
    Map accuracy against the true walls.
    """
    def __repr__(self) -> str:
        ...
    @property
    def accuracy(self) -> float:
        """
        correct / observed, in [0, 1]
        """
    @property
    def correct_cells(self) -> int:
        """
        of which correct
        """
    @property
    def free_cells(self) -> int:
        """
        classified free
        """
    @property
    def free_correct(self) -> int:
        """
        ... crossed by no wall
        """
    @property
    def observed_cells(self) -> int:
        """
        cells with p != 0.5
        """
    @property
    def occupied_cells(self) -> int:
        """
        classified occupied
        """
    @property
    def occupied_correct(self) -> int:
        """
        ... on a wall
        """
class CellCount:
    """
    Cells of the grid in a disc (GridMapper.count_cells).
    """
    def __repr__(self) -> str:
        ...
    @property
    def total(self) -> int:
        """
        cells whose centre lies in the disc
        """
    @property
    def unknown(self) -> int:
        """
        cells never observed (p exactly 0.5, or off the grid)
        """
class OccupancyGrid:
    """
    An occupancy grid as plain data: probability[row, col] covers x from origin_x + col*resolution, y from origin_y + row*resolution (row 0 is the lowest y, as in ROS nav_msgs/OccupancyGrid). 0.5 means never observed.
    """
    def __init__(self, probability: numpy.typing.ArrayLike, resolution: typing.SupportsFloat | typing.SupportsIndex, origin: numpy.typing.ArrayLike = (0.0, 0.0)) -> None:
        """
        From a (height, width) array of probabilities in [0, 1], a cell size in metres and the (x, y) of the lower-left corner of cell [0, 0].
        """
    def __repr__(self) -> str:
        ...
    @property
    def height(self) -> int:
        """
        rows (along y)
        """
    @property
    def origin(self) -> tuple[float, float]:
        """
        (origin_x, origin_y), metres
        """
    @property
    def origin_x(self) -> float:
        """
        metres
        """
    @property
    def origin_y(self) -> float:
        """
        metres
        """
    @property
    def probability(self) -> numpy.typing.NDArray[numpy.float32]:
        """
        (height, width) float32 array, a copy
        """
    @property
    def resolution(self) -> float:
        """
        cell size, metres
        """
    @property
    def width(self) -> int:
        """
        columns (along x)
        """
class GridMapper:
    """
    An occupancy grid built online from range scans, and the robot's pose in it (MRPT 2.5).
    
    Call reset_episode(start, scan) at every episode start (the robot knows where it is put;
    the map is kept), then update(scan, odometry, true_pose) after every step. The mcl mode
    localizes on a map saved earlier (prior_map, e.g. another mapper's occupancy_grid()); the
    others build their own. One mapper may be shared between Python threads: while ``update``
    runs (GIL released), any other call on it from another thread raises RuntimeError
    ("GridMapper: busy in update() on another thread"); it does not wait.
    """
    @staticmethod
    def from_bytes(data: bytes) -> GridMapper:
        """
        A mapper from to_bytes(); RuntimeError on a foreign, newer, truncated or corrupt buffer
        """
    def __getstate__(self) -> bytes:
        ...
    def __init__(self, params: GridMapperParams | None = None, seed: typing.SupportsInt | typing.SupportsIndex = 0, prior_map: OccupancyGrid | None = None) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: bytes) -> None:
        """
        Load a to_bytes() checkpoint into this object (unpickling calls it); RuntimeError on a wrong or corrupt state, which leaves the object unchanged.
        """
    def count_cells(self, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex, radius: typing.SupportsFloat | typing.SupportsIndex) -> CellCount:
        """
        The cells whose centre lies within radius metres of (x, y), and how many are still unknown (off the grid counts as unknown); reads only that window. ValueError for a non-finite point or a radius outside (0, 100].
        """
    def map_accuracy(self, walls: collections.abc.Sequence[Segment] | numpy.typing.ArrayLike, tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> MapAccuracy:
        """
        Accuracy against walls given as an (N, 4) array of segments x0, y0, x1, y1 (metres): the fraction of observed cells classified correctly. An occupied cell is correct within `tolerance` metres of a wall (0: one cell), a free cell when no wall crosses it.
        """
    def occupancy_grid(self) -> OccupancyGrid:
        """
        the grid as an OccupancyGrid (a copy)
        """
    def reset_episode(self, start: Pose2D | numpy.typing.ArrayLike, scan: RangeScan | numpy.typing.ArrayLike | None = None, *, angle_min: float | None = None, angle_increment: float | None = None, range_max: float | None = None) -> None:
        """
        Start an episode at the known pose `start` (Pose2D or (x, y, theta)); the map is kept. `scan`, the scan taken there, anchors the map (see update for its forms).
        """
    def save_ros_map(self, yaml_path: str | os.PathLike[str], starts: collections.abc.Sequence[Pose2D | numpy.typing.ArrayLike] | None = None, goal: numpy.typing.ArrayLike | None = None) -> None:
        """
        Write a ROS map_server map: the YAML and, beside it, a trinary PGM of the same stem (occupied p > 0.5: 0, free p < 0.5: 254, unknown: 205). `starts` ((x, y, theta) each) and `goal` ((x, y)), when given, become the YAML keys starts and goal that Maze.from_ros_map reads.
        """
    def to_bytes(self) -> bytes:
        """
        An exact checkpoint in the versioned binary format: a mapper from_bytes() of it continues bit for bit like this one (equal mappers give equal bytes).
        """
    def update(self, scan: RangeScan | numpy.typing.ArrayLike, odometry: Odometry | numpy.typing.ArrayLike, true_pose: Pose2D | numpy.typing.ArrayLike | None = None, *, angle_min: float | None = None, angle_increment: float | None = None, range_max: float | None = None) -> MapperUpdate:
        """
        One step: the robot moved by `odometry` (Odometry or (dx, dy, dtheta), robot frame of the previous pose), then took `scan`: an object with ranges, angle_min, angle_increment and range_max, or an array of ranges (metres) whose geometry defaults to the World's (n rays over 360 degrees from -pi, range_max 4 m). `true_pose` is used by ground_truth mode and for the error statistics only. Runs with the GIL released: meanwhile any other call on this mapper (from another thread) raises RuntimeError.
        """
    @property
    def ate(self) -> float:
        """
        the current episode's absolute trajectory error, metres
        """
    @property
    def covariance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        3x3 covariance of the estimate (a copy)
        """
    @property
    def episode_records(self) -> list[MapperEpisodeRecord]:
        """
        MapperEpisodeRecord of every episode so far, the current one last
        """
    @property
    def map(self) -> numpy.typing.NDArray[numpy.float32]:
        """
        occupancy probabilities, (height, width) float32, row 0 at the lowest y (a copy)
        """
    @property
    def origin(self) -> tuple[float, float]:
        """
        (x, y) of the lower-left corner of map[0, 0], metres
        """
    @property
    def params(self) -> GridMapperParams:
        """
        the parameters (a copy)
        """
    @property
    def pose(self) -> Pose2D:
        """
        current estimate, world frame
        """
    @property
    def resolution(self) -> float:
        """
        cell size, metres
        """
    @property
    def steps(self) -> int:
        """
        update() calls since construction
        """
class StateSpaceKind:
    """
    Which state identifier to build (make_state_space).
    
    Members:
    
      gtsom : GTSOM unit x anchored location (docs/design.md §4; the paper).
    
      grid : Fixed (x, y, heading) grid cells from the pose estimate alone (the baseline).
    """
    __members__: typing.ClassVar[dict[str, StateSpaceKind]]
    grid: typing.ClassVar[StateSpaceKind]
    gtsom: typing.ClassVar[StateSpaceKind]
    @typing.overload
    def __eq__(self, other: StateSpaceKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: StateSpaceKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class AnchorMode:
    """
    What a GTSOM state's anchor holds, and so what "within R" means.
    
    Members:
    
      position : Position (x, y) only: the paper's reading.
    
      position_heading : Position and heading: a state matches when its anchor is within R and its heading within heading_tolerance. The working reading of docs/notes.md §8 (the same readings facing either way across a corridor need opposite turns).
    """
    __members__: typing.ClassVar[dict[str, AnchorMode]]
    position: typing.ClassVar[AnchorMode]
    position_heading: typing.ClassVar[AnchorMode]
    @typing.overload
    def __eq__(self, other: AnchorMode) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: AnchorMode) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class InheritScope:
    """
    Which existing states a new GTSOM state may inherit its Q-values from (with inherit_values).
    
    Members:
    
      any_unit : The nearest state of any unit: pure spatial generalisation (docs/notes.md §8's prototype). Near a junction it can copy a value learnt facing a wall into a state facing open space.
    
      same_group : Only states of units in the winner's group (its connected component in the GTSOM graph): nearby and perceptually alike, so the copied values were learnt in the same kind of situation (the paper's groups put to use).
    
      same_unit : Only the winner's own states (same prototype, another place).
    
      same_unit_first : The winner's own nearest state within inherit_radius when it has one (the same situation one step away), else the group's nearest (same_group). A group links situations the robot passes through in a row, so its nearest state may face a wall where the new one faces open space; the winner's own state never does.
    """
    __members__: typing.ClassVar[dict[str, InheritScope]]
    any_unit: typing.ClassVar[InheritScope]
    same_group: typing.ClassVar[InheritScope]
    same_unit: typing.ClassVar[InheritScope]
    same_unit_first: typing.ClassVar[InheritScope]
    @typing.overload
    def __eq__(self, other: InheritScope) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: InheritScope) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class StateSpaceParams:
    """
    Parameters of state identification, for both kinds (each reads its own fields). Defaults are the paper's reading. Keyword-constructible and validated.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> StateSpaceParams:
        ...
    def __deepcopy__(self, memo: dict) -> StateSpaceParams:
        ...
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Keyword constructor: every field has a default; unknown keys and bad values raise.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: dict) -> None:
        ...
    def copy(self) -> StateSpaceParams:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (name -> value).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def anchor(self) -> AnchorMode:
        """
        What an anchor holds: (x, y) (the paper) or (x, y, theta).
        """
    @anchor.setter
    def anchor(self, value: AnchorMode) -> None:
        ...
    @property
    def cell_size(self) -> float:
        """
        Side of a square grid cell. Metres, > 0.
        """
    @cell_size.setter
    def cell_size(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def forget_after(self) -> int:
        """
        A GTSOM state not returned by identify() for more than this many calls is dropped, with its Q-values, by forget_idle at an episode's end (docs/notes/core.md §3). Agent steps, >= 0; 0 = never (the paper). Ignored by grid states.
        """
    @forget_after.setter
    def forget_after(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def frontier_optimism(self) -> bool:
        """
        With inherit_values: a new state at a frontier (StateObservation::frontier) inherits Q-values shifted so that the best action is at the initial value (docs/notes/core.md §3). Off in the paper.
        """
    @frontier_optimism.setter
    def frontier_optimism(self, value: bool) -> None:
        ...
    @property
    def heading_bins(self) -> int:
        """
        Number of heading bins (1 = position only). Bin 0 is centred on heading 0, bin k on k * 2 pi / heading_bins. >= 1.
        """
    @heading_bins.setter
    def heading_bins(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_tolerance(self) -> float:
        """
        With AnchorMode::position_heading: largest heading difference at which a state still matches (inclusive). Radians, in (0, pi]. Default pi/4: half of a 90-degree turn, so the four headings of the cross maze never share a state.
        """
    @heading_tolerance.setter
    def heading_tolerance(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inherit_radius(self) -> float:
        """
        With inherit_values: how far an existing state may be from the new state's anchor to be inherited from (inclusive; for grid cells, centre to centre). Metres, >= 0. docs/notes.md §8 measured R and 0.6 m.
        """
    @inherit_radius.setter
    def inherit_radius(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inherit_scope(self) -> InheritScope:
        """
        With inherit_values: whose states may be inherited from (see InheritScope).
        """
    @inherit_scope.setter
    def inherit_scope(self, value: InheritScope) -> None:
        ...
    @property
    def inherit_values(self) -> bool:
        """
        A new state inherits the Q-values of the nearest existing state (of any unit) within inherit_radius (and, with a heading anchor, within heading_tolerance). docs/notes.md §8: makes up for the network's instability. Off in the paper. Both kinds: a new grid cell inherits from the nearest visited cell of its heading bin (GridStateSpace::identify).
        """
    @inherit_values.setter
    def inherit_values(self, value: bool) -> None:
        ...
    @property
    def kind(self) -> StateSpaceKind:
        """
        Which identifier make_state_space builds.
        """
    @kind.setter
    def kind(self, value: StateSpaceKind) -> None:
        ...
    @property
    def origin_x(self) -> float:
        """
        The grid's cell boundaries lie at origin_x + i * cell_size. Metres, finite.
        """
    @origin_x.setter
    def origin_x(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def origin_y(self) -> float:
        """
        The grid's cell boundaries lie at origin_y + j * cell_size. Metres, finite.
        """
    @origin_y.setter
    def origin_y(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        R: a state of the winner whose anchor lies within this distance of the pose is the state (inclusive). Metres, > 0. The paper's "40", read as centimetres.
        """
    @radius.setter
    def radius(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def share_in_group(self) -> bool:
        """
        When the winner has no state within R of the pose, take the nearest state of another unit of its group within R instead of making one (docs/notes/core.md §3). Needs StateQuery::winner_group. Off in the paper (each unit its own states).
        """
    @share_in_group.setter
    def share_in_group(self, value: bool) -> None:
        ...
    @property
    def unit_prior(self) -> bool:
        """
        After Agent::set_maze moved the agent, a new GTSOM state with nothing to inherit starts from its unit's mean Q-values of the old place, best action shifted to the initial value (docs/notes/core.md §3). Off in the paper; ignored by grid states.
        """
    @unit_prior.setter
    def unit_prior(self, value: bool) -> None:
        ...
class StateQuery:
    """
    What the identifier is asked: winner unit, pose, winner's group.
    """
    def __init__(self, winner: typing.SupportsInt | typing.SupportsIndex = -1, pose: Pose2D = ..., winner_group: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = []) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def pose(self) -> Pose2D:
        """
        estimated pose (metres, radians)
        """
    @pose.setter
    def pose(self, value: Pose2D) -> None:
        ...
    @property
    def winner(self) -> int:
        """
        winning GTSOM unit id (grid: ignored)
        """
    @winner.setter
    def winner(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def winner_group(self) -> list[int]:
        """
        units of the winner's group, sorted (Gtsom.group_of); read only with inherit_scope same_group or share_in_group (a list copy: assign, don't append)
        """
    @winner_group.setter
    def winner_group(self, value: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]) -> None:
        ...
class StateObservation:
    """
    Which state, whether it is new, and what it inherits (or -1).
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, other: StateObservation) -> bool:
        ...
    def __init__(self, state: typing.SupportsInt | typing.SupportsIndex = -1, is_new: bool = False, inherit_from: typing.SupportsInt | typing.SupportsIndex = -1, frontier: bool = False) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def frontier(self) -> bool:
        """
        for a new state, with frontier_optimism: no state covered the pose (its inherited values start shifted, their best at the initial value)
        """
    @frontier.setter
    def frontier(self, value: bool) -> None:
        ...
    @property
    def inherit_from(self) -> int:
        """
        for a new state: the state whose Q-values it should copy, or -1
        """
    @inherit_from.setter
    def inherit_from(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def is_new(self) -> bool:
        """
        True when this call created it
        """
    @is_new.setter
    def is_new(self, value: bool) -> None:
        ...
    @property
    def state(self) -> int:
        """
        the current state id
        """
    @state.setter
    def state(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class StateInfo:
    """
    A stored state: id, owning unit (-1: grid), anchor.
    """
    def __repr__(self) -> str:
        ...
    @property
    def anchor(self) -> Pose2D:
        """
        the pose that created it (GTSOM) or the cell and heading-bin centre (grid)
        """
    @property
    def id(self) -> int:
        """
        state id
        """
    @property
    def unit(self) -> int:
        """
        owning GTSOM unit, or -1 for a grid state
        """
class StateSpace:
    """
    Turns (winner unit, estimated pose) into a discrete state id. Build one with
    ``make_state_space(params)`` or as GtsomStateSpace / GridStateSpace.
    
    State ids are stable and never reused. Every list or array returned is a copy. No call releases
    the GIL; like every native object, an identifier raises RuntimeError ("GtsomStateSpace: busy
    in <call> on another thread") rather than wait if a call finds it inside a GIL-free call on
    another thread.
    """
    @staticmethod
    def from_bytes(data: bytes) -> StateSpace:
        """
        an identifier (of either kind) from to_bytes(); RuntimeError on a wrong or corrupt buffer
        """
    def __contains__(self, state: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def __len__(self) -> int:
        ...
    def forget_idle(self) -> list[int]:
        """
        Drop the states identify() has not returned for more than params.forget_after calls; returns their ids, sorted (the Agent calls it at each episode's end). Empty when forget_after is 0, and always for the grid.
        """
    def has_state(self, state: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    @typing.overload
    def identify(self, query: StateQuery) -> StateObservation:
        """
        The state for a StateQuery; creates one when none matches. ValueError (nothing changed) on a non-finite pose or, for GTSOM states, a winner < 0.
        """
    @typing.overload
    def identify(self, winner: typing.SupportsInt | typing.SupportsIndex, pose: Pose2D, winner_group: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = []) -> StateObservation:
        """
        identify(StateQuery(winner, pose, winner_group))
        """
    def remove_unit(self, unit: typing.SupportsInt | typing.SupportsIndex) -> list[int]:
        """
        Drop the states a removed GTSOM unit owned; returns their ids (a list), to drop their Q-values too. IndexError (nothing changed) for a unit that owns no state; always empty for the grid.
        """
    def state_info(self, state: typing.SupportsInt | typing.SupportsIndex) -> StateInfo:
        """
        one live state; IndexError for an unknown id
        """
    def state_table(self) -> dict:
        """
        every live state as columns of numpy arrays (id, unit, x, y, theta), sorted by id; copies, for figures
        """
    def states(self) -> list[StateInfo]:
        """
        every live state, sorted by id (a list)
        """
    def to_bytes(self) -> bytes:
        """
        the whole identifier in the versioned binary format
        """
    @property
    def n_created(self) -> int:
        """
        states ever created (ids are never reused)
        """
    @property
    def n_states(self) -> int:
        """
        live states
        """
    @property
    def params(self) -> StateSpaceParams:
        """
        the parameters (a copy)
        """
class GtsomStateSpace(StateSpace):
    """
    GTSOM unit x anchored location (docs/design.md §4). The winner's nearest state within R (and, with
    AnchorMode.position_heading, within heading_tolerance) is the state, else a new one is
    anchored at the pose. Different units never share a state.
    """
    def __getstate__(self: StateSpace) -> bytes:
        ...
    def __init__(self, params: StateSpaceParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: bytes) -> None:
        """
        Load a to_bytes() checkpoint into this object (unpickling calls it); RuntimeError on a wrong or corrupt state, which leaves the object unchanged.
        """
    def states_of_unit(self, unit: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.int64]:
        """
        ids of a unit's states in creation order (empty if none); a copy
        """
    @property
    def n_units(self) -> int:
        """
        units that own a state
        """
class GridStateSpace(StateSpace):
    """
    Fixed (x, y, heading) grid cells from the pose estimate alone; the winner is ignored. Cells are
    numbered in the order first visited. The baseline that tests the planning level alone.
    """
    def __getstate__(self: StateSpace) -> bytes:
        ...
    def __init__(self, params: StateSpaceParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: bytes) -> None:
        """
        Load a to_bytes() checkpoint into this object (unpickling calls it); RuntimeError on a wrong or corrupt state, which leaves the object unchanged.
        """
    def cell_of(self, pose: Pose2D) -> tuple[int, int, int]:
        """
        the cell (i, j, heading_bin) of a pose
        """
class PlanningOrder:
    """
    Which modelled pairs Dyna-Q planning replays (planning_steps of them per real update).
    
    Members:
    
      random : Drawn uniformly at random (Dyna-Q, Sutton 1990).
    
      prioritized : The largest expected change first (prioritized sweeping, Moore & Atkeson 1993): a pair is queued when the value of the state its model predicts changed its target by more than QLearner::kSweepThreshold, so one visit to the goal reaches back along every observed transition that leads there, planning_steps updates per real update.
    """
    __members__: typing.ClassVar[dict[str, PlanningOrder]]
    prioritized: typing.ClassVar[PlanningOrder]
    random: typing.ClassVar[PlanningOrder]
    @typing.overload
    def __eq__(self, other: PlanningOrder) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: PlanningOrder) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class RewardMode:
    """
    Which return a held decision is updated with (docs/design.md §5 leaves it open).
    
    Members:
    
      sum : G = r_0 + ... + r_{k-1}, bootstrap discount^1: the rewards gathered since the last update count as one reward. The literal reading of docs/design.md §5 (the paper's formula).
    
      semi_markov : G = sum_{i<k} discount^i r_i, bootstrap discount^k: the discounted semi-Markov return of an option that lasted k steps. Consistent with the per-step discount.
    """
    __members__: typing.ClassVar[dict[str, RewardMode]]
    semi_markov: typing.ClassVar[RewardMode]
    sum: typing.ClassVar[RewardMode]
    @typing.overload
    def __eq__(self, other: RewardMode) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: RewardMode) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class QLearnerParams:
    """
    Parameters of the Q-learner; defaults are the paper's values (docs/design.md §3). Keyword-constructible and validated.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> QLearnerParams:
        ...
    def __deepcopy__(self, memo: dict) -> QLearnerParams:
        ...
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Keyword constructor: every field has a default; unknown keys and bad values raise.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: dict) -> None:
        ...
    def copy(self) -> QLearnerParams:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (name -> value).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def count_bonus(self) -> float:
        """
        beta of the count bonus beta / sqrt(n(s, a)) added to the return of every update (see docs/notes/core.md §2). Reward units, in [0, 1e100]; 0 = off.
        """
    @count_bonus.setter
    def count_bonus(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def discount(self) -> float:
        """
        Discount gamma_Q per primitive step, in [0, 1]. The paper: 0.95.
        """
    @discount.setter
    def discount(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def epsilon(self) -> float:
        """
        Probability of a uniformly random action at a decision, in [0, 1]. The paper: 0.05.
        """
    @epsilon.setter
    def epsilon(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial_value(self) -> float:
        """
        Q-value of every action of a new state that inherits nothing, |.| <= 1e100 (QLearner::kMaxAbsValue). docs/design.md §5: 0.
        """
    @initial_value.setter
    def initial_value(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def learning_rate(self) -> float:
        """
        Step size of the update, in (0, 1]. The paper: 0.9.
        """
    @learning_rate.setter
    def learning_rate(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_hold_steps(self) -> int:
        """
        A decision held this many steps in one state ends as if the state had changed (updated from that same state and decided anew; docs/notes/core.md §2). Primitive steps, >= 0; 0 = never (the paper).
        """
    @max_hold_steps.setter
    def max_hold_steps(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def n_actions(self) -> int:
        """
        Number of actions (the robot: 0 turn left, 1 turn right, 2 forward, per the World), in [1, QLearner::kMaxActions = 1024].
        """
    @n_actions.setter
    def n_actions(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def planning_bonus(self) -> float:
        """
        kappa of Dyna-Q+'s bonus kappa * sqrt(tau) in planning updates (docs/notes/core.md §2). Reward units per sqrt(update), in [0, 1e100]; 0 = off (Dyna-Q).
        """
    @planning_bonus.setter
    def planning_bonus(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def planning_order(self) -> PlanningOrder:
        """
        Which pairs planning replays (with planning_steps > 0).
        """
    @planning_order.setter
    def planning_order(self, value: PlanningOrder) -> None:
        ...
    @property
    def planning_steps(self) -> int:
        """
        Dyna-Q planning updates after every real update (docs/notes/core.md §2), in [0, QLearner::kMaxPlanningSteps]; 0 = off (the paper's learner).
        """
    @planning_steps.setter
    def planning_steps(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def random_action_margin(self) -> float:
        """
        An epsilon-random action skips the actions tried in the state whose value is more than this below the state's best (docs/notes/core.md §2). Reward units, in [0, 1e100]; 0 = off (the paper's uniform draw).
        """
    @random_action_margin.setter
    def random_action_margin(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reward_mode(self) -> RewardMode:
        """
        How the rewards of a held decision are turned into its return.
        """
    @reward_mode.setter
    def reward_mode(self, value: RewardMode) -> None:
        ...
    @property
    def trace_decay(self) -> float:
        """
        lambda of Watkins's Q(lambda) (docs/notes/core.md §2), in [0, 1]; config key q_learning.lambda (an alias). 0 = one-step Q-learning, the paper's learner, bit for bit.
        """
    @trace_decay.setter
    def trace_decay(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class QLearner:
    """
    Epsilon-greedy tabular Q-learning with held decisions over a state set that grows and shrinks.
    
    Drive it once per primitive step: ``a = q.act(observation)`` (adds a new state, keeps the held
    action while the state stays the same, else updates the state the decision was made in and
    decides anew), then ``q.observe_reward(r)``; at a goal or collision ``q.end_episode(True)``
    (bootstrap 0), at a time-out ``q.end_episode(False, state)``. ``q.remove_states(ids)`` when the
    state identifier drops states. Random draws come from the learner's own seeded generator.
    
    Every array returned is a copy. No call releases the GIL; like every native object, a learner
    raises RuntimeError ("QLearner: busy in <call> on another thread") rather than wait if a call
    finds it inside a GIL-free call on another thread.
    """
    TRACE_CUTOFF: typing.ClassVar[float] = 1e-06
    @staticmethod
    def from_bytes(data: bytes) -> QLearner:
        """
        a learner from to_bytes(); RuntimeError on a wrong or corrupt buffer
        """
    def __contains__(self, state: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def __getstate__(self) -> bytes:
        ...
    def __init__(self, params: QLearnerParams = ..., seed: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: bytes) -> None:
        """
        Load a to_bytes() checkpoint into this object (unpickling calls it); RuntimeError on a wrong or corrupt state, which leaves the object unchanged.
        """
    @typing.overload
    def act(self, observation: StateObservation) -> int:
        """
        add_state(obs.state, obs.inherit_from, obs.frontier) if obs.is_new, then act(obs.state)
        """
    @typing.overload
    def act(self, state: typing.SupportsInt | typing.SupportsIndex) -> int:
        """
        The action for the current state (held while the state stays the same; on a change the held decision is updated first). IndexError for an unknown state.
        """
    def add_state(self, state: typing.SupportsInt | typing.SupportsIndex, inherit_from: typing.SupportsInt | typing.SupportsIndex = -1, shifted: bool = False) -> None:
        """
        Create a state's Q-values: a copy of inherit_from's (shifted=True: shifted so that its best action is at initial_value), or initial_value. ValueError for a negative or existing id, IndexError for an unknown inherit_from.
        """
    def end_episode(self, terminal: bool, next_state: typing.SupportsInt | typing.SupportsIndex = -1) -> None:
        """
        terminal=True (goal, collision): update the held decision with bootstrap 0. terminal=False (time-out): bootstrap from next_state, or drop it if next_state is -1. Then clear the held decision.
        """
    def greedy_action(self, state: typing.SupportsInt | typing.SupportsIndex) -> int:
        """
        argmax_a Q(state, a), the lowest index on ties (no random draw)
        """
    def has_state(self, state: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def learn_outcome(self, state: typing.SupportsInt | typing.SupportsIndex, action: typing.SupportsInt | typing.SupportsIndex, return_value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        What an action would give, learnt without taking it: a terminal one-step update of (state, action) toward return_value, counted as an update of the pair; a decision held in state with this action ends first (the next act decides anew). IndexError for an unknown state or action, ValueError for a return not finite or beyond 1e100
        """
    def model(self, state: typing.SupportsInt | typing.SupportsIndex, action: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        """
        the planning model of (state, action): (return, bootstrap, next_state), the last real outcome of that decision (bootstrap = discount^m, 0 and next_state -1 when terminal), or None when there is none (planning off, never updated, or dropped since its next state was removed); IndexError for an unknown state or action
        """
    def observe_reward(self, reward: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        The reward of the primitive step just taken (finite). RuntimeError before the first act() of an episode.
        """
    def q_table(self) -> tuple[numpy.typing.NDArray[numpy.int64], numpy.typing.NDArray[numpy.float64]]:
        """
        (ids, values): the sorted state ids and their (n_states, n_actions) Q-values; copies
        """
    def q_values(self, state: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        Q-values of one state (a copy); IndexError for an unknown state
        """
    def remove_state(self, state: typing.SupportsInt | typing.SupportsIndex) -> bool:
        """
        Drop a state and its per-state data; False if unknown. A decision held in it is dropped without an update.
        """
    def remove_states(self, states: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]) -> int:
        """
        Drop several states (e.g. StateSpace.remove_unit's result); returns how many. All or nothing: ValueError for an id listed twice, IndexError for an unknown one, and then no state is removed.
        """
    def reset_episode(self) -> None:
        """
        Forget the held decision without an update; Q-values stay.
        """
    def sample_greedy_action(self, state: typing.SupportsInt | typing.SupportsIndex) -> int:
        """
        argmax_a Q(state, a), ties broken at random by the learner's generator (one draw; what greedy evaluation uses)
        """
    def set_q_values(self, state: typing.SupportsInt | typing.SupportsIndex, values: numpy.typing.ArrayLike) -> None:
        """
        Overwrite one state's Q-values (n_actions finite values).
        """
    def states(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        ids of every state with Q-values, sorted; a copy
        """
    def to_bytes(self) -> bytes:
        """
        the whole learner (generator state included), versioned
        """
    def traces(self, state: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        eligibility traces of one state, n_actions values in [0, 1] (a copy); IndexError for an unknown state
        """
    def update_counts(self, state: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.int64]:
        """
        updates made of each action of one state (the n of the count bonus; a copy)
        """
    def value(self, state: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        max_a Q(state, a)
        """
    @property
    def current_action(self) -> int:
        """
        the held action, or -1
        """
    @property
    def current_state(self) -> int:
        """
        state of the held decision, or -1
        """
    @property
    def n_active_traces(self) -> int:
        """
        number of states with a live (nonzero) trace
        """
    @property
    def n_decisions(self) -> int:
        """
        decisions made so far
        """
    @property
    def n_explorations(self) -> int:
        """
        decisions that took the random branch
        """
    @property
    def n_modelled(self) -> int:
        """
        number of (state, action) pairs with a planning model
        """
    @property
    def n_planning_updates(self) -> int:
        """
        Dyna-Q planning updates made so far
        """
    @property
    def n_states(self) -> int:
        ...
    @property
    def n_updates(self) -> int:
        """
        Q-updates made so far
        """
    @property
    def params(self) -> QLearnerParams:
        """
        the parameters (a copy)
        """
    @property
    def pending_return(self) -> float:
        """
        return accumulated so far for the held decision
        """
    @property
    def pending_steps(self) -> int:
        """
        primitive steps since the held decision was made
        """
    @property
    def seed(self) -> int:
        """
        the generator's seed
        """
class Segment:
    """
    A wall: the segment from a to b, metres (two-sided).
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, other: Segment) -> bool:
        ...
    def __init__(self, a: collections.abc.Sequence[float], b: collections.abc.Sequence[float]) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def a(self) -> tuple[float, float]:
        """
        one end (x, y), metres
        """
    @property
    def b(self) -> tuple[float, float]:
        """
        the other end (x, y), metres
        """
    @property
    def length(self) -> float:
        """
        metres
        """
class Goal:
    """
    The goal: reached when the robot's centre is within radius.
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, other: Goal) -> bool:
        ...
    def __init__(self, x: typing.SupportsFloat | typing.SupportsIndex = 0.0, y: typing.SupportsFloat | typing.SupportsIndex = 0.0, radius: typing.SupportsFloat | typing.SupportsIndex = 0.3) -> None:
        ...
    def __iter__(self) -> collections.abc.Iterator:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def radius(self) -> float:
        """
        recognition radius, metres
        """
    @radius.setter
    def radius(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x(self) -> float:
        """
        metres
        """
    @x.setter
    def x(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> float:
        """
        metres
        """
    @y.setter
    def y(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Bounds:
    """
    Bounding box of the walls, metres.
    """
    def __iter__(self) -> collections.abc.Iterator:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def max_x(self) -> float:
        ...
    @property
    def max_y(self) -> float:
        ...
    @property
    def min_x(self) -> float:
        ...
    @property
    def min_y(self) -> float:
        ...
class Maze:
    """
    Walls (segments), start poses and a goal, in metres in the world frame (x right, y up,
    headings counter-clockwise from +x). Immutable; every factory validates its input and raises
    ValueError naming what was wrong (the file, line and column for text, the key for a map file)
    before anything is returned. Navigability (each start fits the robot and reaches the goal
    through free space) is checked for ``robot_radius``; World checks again for its own.
    
    Factories: ``Maze.builtin(name)``, ``Maze.from_ascii(text_or_path)``,
    ``Maze.from_ros_map(yaml_path)``, ``Maze.from_occupancy(grid, resolution)``, ``Maze.cross()``.
    """
    @staticmethod
    def _drawn_names() -> list[str]:
        """
        Names of the mazes drawn in C++ (the packaged files excluded), sorted.
        """
    @staticmethod
    def builtin(name: str) -> Maze:
        """
        A built-in maze by name (``Maze.builtin_names()``): the paper's 'cross', the other mazes drawn in code and the packaged maze files ('faculty', the suite's ASCII mazes); the same maze as ``gtsom_nav.load_maze(name)``. ValueError for another name.
        """
    @staticmethod
    def builtin_names() -> list[str]:
        """
        Names of every built-in maze, sorted: those drawn in code and the packaged files (as ``gtsom-nav mazes`` lists them).
        """
    @staticmethod
    def cross(corridor_width: typing.SupportsFloat | typing.SupportsIndex = 1.0, arm_length: typing.SupportsFloat | typing.SupportsIndex = 4.0, end_offset: typing.SupportsFloat | typing.SupportsIndex = 3.5) -> Maze:
        """
        The cross of docs/design.md §6 with other sizes (metres).
        """
    @staticmethod
    def from_ascii(text_or_path: str | os.PathLike[str], cell_size: typing.SupportsFloat | typing.SupportsIndex = 1.0, goal_radius: typing.SupportsFloat | typing.SupportsIndex = 0.3, robot_radius: typing.SupportsFloat | typing.SupportsIndex = 0.15, name: str | None = None, source: str | None = None) -> Maze:
        """
        A maze drawn in text, one character per square cell of side ``cell_size`` metres:
        ``#`` wall; ``.`` or space free; ``G`` the goal (exactly one); ``S`` a start facing along its
        cell's open corridor; ``>`` ``^`` ``<`` ``v`` a start facing east, north, west, south.
        
        ``text_or_path``: a str containing a newline is the text; a str without one, or an
        os.PathLike, is a file to read (FileNotFoundError when missing). ``source`` (a file name, for
        text the caller has read) names the text in errors and makes any str the text itself.
        
        Frame: the first line is the top row; the grid's lower-left corner is (0, 0); cell (line r,
        column c) of an H-line grid has its centre at ((c + 0.5) s, (H - 1 - r + 0.5) s). Heading of
        ``S``: the direction with the longest straight run of free cells, ties to the first of east,
        north, west, south. Short lines are padded with free cells; outside the grid is open. Walls
        are the outline of the ``#`` cells merged into maximal straight segments. Errors (ValueError)
        name ``<file>:<line>:<column>``.
        """
    @staticmethod
    def from_occupancy(grid: numpy.typing.ArrayLike, resolution: typing.SupportsFloat | typing.SupportsIndex, origin: Pose2D | collections.abc.Sequence[float], starts: collections.abc.Sequence[Pose2D | collections.abc.Sequence[float]], goal: Goal | collections.abc.Sequence[float], source: str = '<map>', robot_radius: typing.SupportsFloat | typing.SupportsIndex = 0.15, name: str | None = None) -> Maze:
        """
        A maze from a 2-D occupancy array (rows, columns; row 0 is the TOP row, as in an image; truthy = wall) of cells resolution metres wide; origin (x, y, yaw) is the pose of the lower-left corner. Walls: the outline of the occupied cells, merged.
        """
    @staticmethod
    def from_ros_map(yaml_path: str | os.PathLike[str], starts: collections.abc.Sequence[collections.abc.Sequence[float]] | None = None, goal: collections.abc.Sequence[float] | None = None, robot_radius: float | None = None, goal_radius: float | None = None, unknown_is_wall: bool = False, name: str | None = None) -> Maze:
        """
        A Maze from a ROS map_server map (YAML + PGM/PNG): gtsom_nav.io.ros_map.maze_from_ros_map, which documents the arguments.
        """
    def __getstate__(self) -> tuple[numpy.typing.NDArray[numpy.float64], list, tuple[float, float, float], str]:
        ...
    def __init__(self, walls: collections.abc.Sequence[Segment] | numpy.typing.ArrayLike, starts: collections.abc.Sequence[Pose2D | collections.abc.Sequence[float]], goal: Goal | collections.abc.Sequence[float], name: str = 'custom', robot_radius: typing.SupportsFloat | typing.SupportsIndex = 0.15) -> None:
        """
        walls: Segments or an (N, 4) array of x1, y1, x2, y2; starts: Pose2D or (x, y, theta); goal: Goal or (x, y[, radius]). robot_radius = 0 checks only the geometry.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    def check_navigable(self, robot_radius: typing.SupportsFloat | typing.SupportsIndex, goal_radius: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Raise ValueError unless a robot of this radius fits at every start and can reach the goal radius from each.
        """
    def clearance(self, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        distance (metres) from a point to the nearest wall
        """
    def walls_array(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        the walls as an (N, 4) float64 array of x1, y1, x2, y2 (a copy)
        """
    @property
    def bounds(self) -> Bounds:
        """
        bounding box of the walls (a copy)
        """
    @property
    def content_hash(self) -> int:
        """
        64-bit hash of the walls, starts and goal, bit for bit (not the name): checkpoints identify their maze by it
        """
    @property
    def goal(self) -> Goal:
        """
        the Goal (a copy)
        """
    @property
    def name(self) -> str:
        ...
    @property
    def starts(self) -> list[Pose2D]:
        """
        start poses, a list of Pose2D (a copy)
        """
    @property
    def walls(self) -> list[Segment]:
        """
        the walls, a list of Segment (a copy); see walls_array() for numpy
        """
class RangeScan:
    """
    One sweep of range sensors (ROS LaserScan convention): ray i points at angle_min + i * angle_increment from the sensor's heading; a valid ray with no echo reads exactly range_max. `valid` (per ray, empty = all) flags real scanners' no returns: neither a wall nor free space. `sensor_pose` is the sensor on the robot (x forward, y left, theta).
    """
    def __init__(self, ranges: numpy.typing.ArrayLike, angle_min: typing.SupportsFloat | typing.SupportsIndex = 0.0, angle_increment: typing.SupportsFloat | typing.SupportsIndex = 0.0, range_max: typing.SupportsFloat | typing.SupportsIndex = 4.0, *, valid: numpy.typing.ArrayLike | None = None, sensor_pose: Pose2D | numpy.typing.ArrayLike | None = None) -> None:
        ...
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def angles(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        the angle of every ray relative to the heading, radians
        """
    @property
    def angle_increment(self) -> float:
        """
        radians
        """
    @angle_increment.setter
    def angle_increment(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angle_min(self) -> float:
        """
        radians, relative to the heading
        """
    @angle_min.setter
    def angle_min(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_max(self) -> float:
        """
        metres
        """
    @range_max.setter
    def range_max(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ranges(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        distances, metres (a float64 copy)
        """
    @ranges.setter
    def ranges(self, value: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def sensor_pose(self) -> Pose2D:
        """
        the sensor on the robot: x forward, y left (metres), theta (radians)
        """
    @sensor_pose.setter
    def sensor_pose(self, value: Pose2D | numpy.typing.ArrayLike) -> None:
        ...
    @property
    def valid(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        per ray, True = a return, False = no return (a bool copy; all True when every ray is valid). Set None for every ray valid.
        """
    @valid.setter
    def valid(self, value: numpy.typing.ArrayLike | None) -> None:
        ...
class Action:
    """
    The three actions of the paper (section 4).
    
    Members:
    
      turn_left : turn turn_angle counter-clockwise in place
    
      turn_right : turn turn_angle clockwise in place
    
      forward : drive forward_step along the heading
    """
    __members__: typing.ClassVar[dict[str, Action]]
    forward: typing.ClassVar[Action]
    turn_left: typing.ClassVar[Action]
    turn_right: typing.ClassVar[Action]
    @typing.overload
    def __eq__(self, other: Action) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Action) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Outcome:
    """
    How a step left the episode.
    
    Members:
    
      running : the episode goes on
    
      goal : the robot reached the goal: episode over
    
      collision : the robot touched a wall: episode over
    
      timeout : max_steps reached without goal or collision: episode over (truncated)
    """
    __members__: typing.ClassVar[dict[str, Outcome]]
    collision: typing.ClassVar[Outcome]
    goal: typing.ClassVar[Outcome]
    running: typing.ClassVar[Outcome]
    timeout: typing.ClassVar[Outcome]
    @typing.overload
    def __eq__(self, other: Outcome) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Outcome) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class WorldParams:
    """
    Every parameter of the maze world; defaults from docs/design.md §6. Keyword-constructible, validated (ValueError names the field).
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> WorldParams:
        ...
    def __deepcopy__(self, memo: dict) -> WorldParams:
        ...
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Keyword constructor: every field has a default; unknown keys and bad values raise.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: dict) -> None:
        ...
    def copy(self) -> WorldParams:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (name -> value).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def collision_reward(self) -> float:
        """
        Reward of the step that collides (finite).
        """
    @collision_reward.setter
    def collision_reward(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def forward_speed(self) -> float:
        """
        Speed of a forward move, metres per second, in [0.001, 1000]; sets Box2D's time step.
        """
    @forward_speed.setter
    def forward_speed(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def forward_step(self) -> float:
        """
        Distance of one Forward action, metres, in [0.0001, 100]. A macro-action: docs/notes.md §8.
        """
    @forward_step.setter
    def forward_step(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fov(self) -> float:
        """
        Field of view of the rays, radians, in (0, 2 pi]; centred on the heading.
        """
    @fov.setter
    def fov(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_radius(self) -> float:
        """
        Goal recognition radius, metres, in [0, 10000]; 0 uses the maze's goal radius (0.3 m for every built-in).
        """
    @goal_radius.setter
    def goal_radius(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_reward(self) -> float:
        """
        Reward of the step that reaches the goal (finite).
        """
    @goal_reward.setter
    def goal_reward(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_steps(self) -> int:
        """
        Steps per episode (>= 1); the step that reaches it ends the episode as Timeout.
        """
    @max_steps.setter
    def max_steps(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def move_reward(self) -> float:
        """
        Reward of a Forward action that neither collides nor reaches the goal (finite).
        """
    @move_reward.setter
    def move_reward(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def n_rays(self) -> int:
        """
        Number of rays (>= 1, <= 4096).
        """
    @n_rays.setter
    def n_rays(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha1(self) -> float:
        """
        Rotation noise from rotation, rad² per rad² (>= 0).
        """
    @odom_alpha1.setter
    def odom_alpha1(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha2(self) -> float:
        """
        Rotation noise from translation, rad² per m² (>= 0).
        """
    @odom_alpha2.setter
    def odom_alpha2(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha3(self) -> float:
        """
        Translation noise from translation, m² per m² (>= 0): 0.0004 is 2% (1 sigma).
        """
    @odom_alpha3.setter
    def odom_alpha3(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha4(self) -> float:
        """
        Translation noise from rotation, m² per rad² (>= 0).
        """
    @odom_alpha4.setter
    def odom_alpha4(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position_iterations(self) -> int:
        """
        Box2D position-constraint iterations per step, in [1, 1000].
        """
    @position_iterations.setter
    def position_iterations(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def range_max(self) -> float:
        """
        Sensor range, metres, in [0.001, 10000]. A ray with no echo reads exactly this.
        """
    @range_max.setter
    def range_max(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_noise_sigma(self) -> float:
        """
        Standard deviation of the Gaussian range noise, metres, in [0, 10000].
        """
    @range_noise_sigma.setter
    def range_noise_sigma(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def robot_mass(self) -> float:
        """
        Robot mass, kg, in [1e-6, 1e6]. Only matters in contacts: the base is velocity-controlled.
        """
    @robot_mass.setter
    def robot_mass(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def robot_radius(self) -> float:
        """
        Robot radius, metres, in [0.001, 100].
        """
    @robot_radius.setter
    def robot_radius(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def substeps(self) -> int:
        """
        Box2D steps per forward move, in [1, 10000]. forward_step / substeps must not exceed 2 m (Box2D's b2_maxTranslation per step). The default 2 moves 0.25 m per Box2D step: more than the robot's radius, which Box2D's continuous collision (time of impact against static walls) handles; each extra sub-step costs ~0.7 us, and the goal test runs after each one.
        """
    @substeps.setter
    def substeps(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_angle(self) -> float:
        """
        Heading change of one turn, radians, in (0, pi]. The paper: 90 degrees.
        """
    @turn_angle.setter
    def turn_angle(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_reward(self) -> float:
        """
        Reward of a turn (finite). docs/notes.md §8: free turns made the agent spin in place.
        """
    @turn_reward.setter
    def turn_reward(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def velocity_iterations(self) -> int:
        """
        Box2D velocity-constraint iterations per step, in [1, 1000].
        """
    @velocity_iterations.setter
    def velocity_iterations(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class WorldStep:
    """
    What one reset or step observed (a copy).
    """
    def __repr__(self) -> str:
        ...
    @property
    def episode_step(self) -> int:
        """
        steps since the reset
        """
    @property
    def odometry(self) -> Odometry:
        """
        noisy increment since the previous step, robot frame (0 at reset)
        """
    @property
    def outcome(self) -> Outcome:
        ...
    @property
    def ranges(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        range readings, metres (a float64 copy)
        """
    @property
    def reward(self) -> float:
        ...
    @property
    def scan(self) -> RangeScan:
        """
        the full RangeScan
        """
    @property
    def terminated(self) -> bool:
        """
        goal or collision
        """
    @property
    def true_pose(self) -> Pose2D:
        """
        ground truth, for evaluation only
        """
    @property
    def truncated(self) -> bool:
        """
        the step cap ended the episode
        """
class World:
    """
    The maze world: a circular robot among the walls of a Maze, simulated with Box2D 2.4.
    
    ``World(maze, params=WorldParams(), seed=0)`` builds it and leaves it as ``reset(seed)``
    does (ready to step). ``reset()`` begins an episode at a start drawn from the world's own
    generator; ``reset(seed)`` reseeds and rebuilds, giving the state of a fresh World with that
    seed. ``step(action)`` drives the robot and returns a WorldStep (ranges, odometry, reward,
    outcome, true pose). After a GOAL, COLLISION or TIMEOUT, ``step`` raises RuntimeError until
    the next ``reset``. Same seed and same actions: the same observations, bit for bit.
    ``rollout`` runs many steps with the GIL released. One world may be shared between Python
    threads: while ``rollout`` runs, any other call on the world from another thread raises
    RuntimeError ("World: busy in rollout() on another thread"); it does not wait.
    """
    def __init__(self, maze: Maze, params: WorldParams = ..., seed: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def cast_rays(self, pose: Pose2D | numpy.typing.ArrayLike) -> RangeScan:
        """
        Noise-free RangeScan from any pose (nothing moves, no random draw).
        """
    def reseed(self, seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        Reseed the generator (noise, start draws) and nothing else.
        """
    def reset(self, seed: typing.SupportsInt | typing.SupportsIndex | None = None) -> WorldStep:
        """
        Begin an episode; with a seed, reseed and rebuild first. Returns the WorldStep at the start (zero odometry, reward 0, RUNNING).
        """
    def reset_at(self, start_index: typing.SupportsInt | typing.SupportsIndex) -> WorldStep:
        """
        Begin an episode at maze.starts[start_index] (no start draw); IndexError for a bad index. Returns the WorldStep at the start.
        """
    def rollout(self, actions: numpy.typing.ArrayLike, auto_reset: bool = False) -> dict:
        """
        Run a 1-D array of actions in C++ with the GIL released. Returns a dict of arrays with one row per step taken: ranges (T, n_rays), odometry (T, 3), true_pose (T, 3), reward (T,), outcome (T,) as Outcome values. Stops early when an episode ends, unless auto_reset (then the next action follows a reset, not recorded). While it runs, any other call on this world (from another thread) raises RuntimeError.
        """
    def step(self, action: Action | typing.SupportsInt | typing.SupportsIndex) -> WorldStep:
        """
        Apply an Action (or 0, 1, 2). RuntimeError once the episode is over.
        """
    @property
    def episode_over(self) -> bool:
        ...
    @property
    def episodes(self) -> int:
        """
        episodes begun since construction or the last reset(seed)
        """
    @property
    def goal_radius(self) -> float:
        """
        the goal radius in force, metres
        """
    @property
    def last_step(self) -> WorldStep:
        """
        the latest WorldStep (a copy)
        """
    @property
    def maze(self) -> Maze:
        """
        the Maze (a copy)
        """
    @property
    def params(self) -> WorldParams:
        """
        the WorldParams (a copy; changing it changes nothing in the world)
        """
    @property
    def pose(self) -> Pose2D:
        """
        ground-truth pose (Pose2D), for evaluation only
        """
    @property
    def start_index(self) -> int:
        """
        the index into maze.starts the current episode began at (the last one's, between episodes): reset()'s draw or reset_at()'s
        """
    @property
    def true_pose(self) -> Pose2D:
        """
        same as pose
        """
class WorldBatch:
    """
    N independent Worlds of one maze, stepped together in one C++ call with the GIL released, on a
    small persistent pool of threads: the engine of gtsom_nav.envs.vector.MazeVectorEnv.
    
    ``WorldBatch(maze, num_worlds, params=WorldParams(), threads=0, seed=0)``: threads 0 picks
    min(cores, ceil(num_worlds / 4)). ``step(actions)`` steps world i with actions[i], except that a
    world whose episode ended on the previous step is reset instead (Gymnasium's NEXT_STEP autoreset;
    its action is ignored, its row reports the reset). ``reset(kinds, seeds)`` resets worlds by kind
    (0 keep, 1 reset, 2 reseed with seeds[i]). The results do not depend on the number of threads,
    bit for bit. While a call runs, any other call on the batch from another thread raises
    RuntimeError ("WorldBatch: busy in step() on another thread").
    """
    def __init__(self, maze: Maze, num_worlds: typing.SupportsInt | typing.SupportsIndex, params: WorldParams = ..., threads: typing.SupportsInt | typing.SupportsIndex = 0, seed: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def reset(self, kinds: typing.Any, seeds: typing.Any = None) -> tuple:
        """
        Reset world i as kinds[i] says: 0 keep, 1 reset (World.reset()), 2 reseed (World.reset(seeds[i])); seeds: uint64 (n,) or None. Returns (observation float32 (n, n_rays), reward float64 (n,), terminated bool (n,), truncated bool (n,), outcome int32 (n,) as Outcome values, episode_step int64 (n,), true_pose float64 (n, 3), odometry float64 (n, 3), ranges float64 (n, n_rays) in metres, is_success bool (n,)): fresh arrays, a kept world's row its latest observation.
        """
    def step(self, actions: typing.Any) -> tuple:
        """
        One step of every world (NEXT_STEP autoreset: a world whose episode ended on the previous step is reset instead). actions: integers (n,) in {0, 1, 2}; ValueError names the first bad one. Returns (observation float32 (n, n_rays), reward float64 (n,), terminated bool (n,), truncated bool (n,), outcome int32 (n,) as Outcome values, episode_step int64 (n,), true_pose float64 (n, 3), odometry float64 (n, 3), ranges float64 (n, n_rays) in metres, is_success bool (n,)): fresh arrays.
        """
    @property
    def maze(self) -> Maze:
        """
        the Maze (a copy)
        """
    @property
    def num_threads(self) -> int:
        """
        threads a call runs on, the caller's included
        """
    @property
    def num_worlds(self) -> int:
        """
        number of worlds
        """
    @property
    def params(self) -> WorldParams:
        """
        the WorldParams of every world (a copy)
        """
class ExplorationParams:
    """
    Learning-only exploration bonuses that need the map (the count bonus is QLearnerParams.count_bonus). Never part of a recorded reward.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> ExplorationParams:
        ...
    def __deepcopy__(self, memo: dict) -> ExplorationParams:
        ...
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Keyword constructor: every field has a default; unknown keys and bad values raise.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: dict) -> None:
        ...
    def copy(self) -> ExplorationParams:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (name -> value).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def frontier_bonus(self) -> float:
        """
        Reward per m² of the disc newly observed by a step; finite, >= 0; 0 = off (the paper). A forward step of 0.5 m into an unmapped corridor observes about 0.5 m² in a 1.5 m disc.
        """
    @frontier_bonus.setter
    def frontier_bonus(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def frontier_radius(self) -> float:
        """
        Radius of the disc around the robot, metres, in (0, 10].
        """
    @frontier_radius.setter
    def frontier_radius(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def predict_collisions(self) -> bool:
        """
        Before each decision, a forward step the scan shows blocked (collision_check.hpp: a return within the disc the step would sweep) is learnt as the collision it would be, without taking it (QLearner::learn_outcome with world.collision_reward): what one place taught about walls, the sensor tells in every other. false = off (the paper: the robot learns a wall by hitting it).
        """
    @predict_collisions.setter
    def predict_collisions(self, value: bool) -> None:
        ...
class GtsomInputParams:
    """
    What the GTSOM is fed: the raw scan (sectors = 0, the paper's) or the scan reduced to sectors (reduce_scans).
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> GtsomInputParams:
        ...
    def __deepcopy__(self, memo: dict) -> GtsomInputParams:
        ...
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Keyword constructor: every field has a default; unknown keys and bad values raise.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: dict) -> None:
        ...
    def copy(self) -> GtsomInputParams:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (name -> value).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def clip_range(self) -> float:
        """
        Clipping distance of the reduction, metres, in [0, 10000]; 0 = the world's range_max. Ignored when sectors = 0.
        """
    @clip_range.setter
    def clip_range(self, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sectors(self) -> int:
        """
        Sectors of the reduced scan, the network's input size, in [0, world.n_rays]; 0 = the raw scan (n_rays inputs, range / range_max).
        """
    @sectors.setter
    def sectors(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class AgentParams:
    """
    Every parameter of every level, and the run's seed. Each section is the bound params struct of its level.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> AgentParams:
        ...
    def __deepcopy__(self, memo: dict) -> AgentParams:
        ...
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Keyword constructor: every field has a default; unknown keys and bad values raise.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: dict) -> None:
        ...
    def copy(self) -> AgentParams:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (name -> value).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def exploration(self) -> ExplorationParams:
        """
        ExplorationParams: learning-only bonuses from the map
        """
    @exploration.setter
    def exploration(self, value: ExplorationParams) -> None:
        ...
    @property
    def gtsom(self) -> GtsomParams:
        """
        GtsomParams: the network
        """
    @gtsom.setter
    def gtsom(self, value: GtsomParams) -> None:
        ...
    @property
    def gtsom_input(self) -> GtsomInputParams:
        """
        GtsomInputParams: the raw or a reduced scan into the network
        """
    @gtsom_input.setter
    def gtsom_input(self, value: GtsomInputParams) -> None:
        ...
    @property
    def mapper(self) -> GridMapperParams:
        """
        GridMapperParams: map and localization
        """
    @mapper.setter
    def mapper(self, value: GridMapperParams) -> None:
        ...
    @property
    def q_learning(self) -> QLearnerParams:
        """
        QLearnerParams: planning
        """
    @q_learning.setter
    def q_learning(self, value: QLearnerParams) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        the run's seed (every component's generator is derived from it)
        """
    @seed.setter
    def seed(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def state_space(self) -> StateSpaceParams:
        """
        StateSpaceParams: state identification
        """
    @state_space.setter
    def state_space(self, value: StateSpaceParams) -> None:
        ...
    @property
    def world(self) -> WorldParams:
        """
        WorldParams: robot, sensors, noise, task
        """
    @world.setter
    def world(self, value: WorldParams) -> None:
        ...
class EpisodeRecord:
    """
    What one episode did (a row of episodes.csv).
    """
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (name -> value).
        """
    @property
    def ate(self) -> float:
        """
        mapper's absolute trajectory error, metres (RMSE)
        """
    @property
    def episode(self) -> int:
        """
        0-based index since the agent was built
        """
    @property
    def final_position_error(self) -> float:
        """
        mapper's position error at the last step, metres
        """
    @property
    def n_groups(self) -> int:
        """
        GTSOM groups (connected components) at the end
        """
    @property
    def n_states(self) -> int:
        """
        Markov states at the end
        """
    @property
    def n_units(self) -> int:
        """
        GTSOM units at the episode's end
        """
    @property
    def outcome(self) -> Outcome:
        """
        Goal, Collision or Timeout
        """
    @property
    def start_index(self) -> int:
        """
        Index into the maze's starts the episode began at (the world's start_index); -1 when it began on an observation made elsewhere (begin_episode with a scan and a start pose: a live robot's episode, which begins at no start of the maze).
        """
    @property
    def steps(self) -> int:
        """
        primitive steps (actions) taken
        """
    @property
    def total_reward(self) -> float:
        """
        sum of the step rewards
        """
class AgentStep:
    """
    What one Agent.step did.
    """
    def __repr__(self) -> str:
        ...
    @property
    def action(self) -> int:
        """
        action taken (0 left, 1 right, 2 forward); -1 at an episode start
        """
    @property
    def episode(self) -> int:
        """
        0-based episode index
        """
    @property
    def episode_step(self) -> int:
        ...
    @property
    def estimated_pose(self) -> Pose2D:
        """
        mapper's estimate
        """
    @property
    def exploration_bonus(self) -> float:
        """
        learning-only bonus the learner got on top of reward (frontier bonus); in no recorded reward
        """
    @property
    def new_state(self) -> bool:
        """
        whether that state was created now
        """
    @property
    def outcome(self) -> Outcome:
        ...
    @property
    def reward(self) -> float:
        ...
    @property
    def state(self) -> int:
        """
        Markov state after the step
        """
    @property
    def true_pose(self) -> Pose2D:
        """
        simulator's pose (evaluation only)
        """
    @property
    def winner(self) -> int:
        """
        GTSOM winner after the step
        """
class Agent:
    """
    The agent of the paper: a World, a Gtsom and a GridMapper, a state identifier and a QLearner,
    stepped together (World -> Gtsom + GridMapper -> StateSpace -> QLearner -> action).
    
    ``run(n)`` and ``run_episode()`` run in C++ with the GIL released. ``gtsom``, ``learner`` and
    ``state_space`` are snapshots (copies); ``world`` and ``mapper`` are live views that keep the
    agent alive, for inspection only.
    
    One agent may be shared between Python threads: while ``run``, ``run_episode`` or
    ``evaluate(agent)`` runs (GIL released), any other call on the agent, or on its live ``world``
    or ``mapper``, from another thread raises RuntimeError ("Agent: busy in run() on another
    thread", "World: busy in Agent.run() on another thread"); it does not wait. A call on the
    agent also raises while its world or mapper is busy in a call of its own.
    """
    @staticmethod
    def checkpoint_tag(data: bytes) -> str:
        """
        the tag stored in a checkpoint
        """
    @staticmethod
    def from_bytes(maze: Maze, params: AgentParams, data: bytes, tag: str = '') -> Agent:
        """
        an agent from to_bytes() for the same maze and params; RuntimeError on a wrong, corrupt or mismatched checkpoint
        """
    def __init__(self, maze: Maze, params: AgentParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @typing.overload
    def begin_episode(self) -> None:
        """
        start an episode at a random start
        """
    @typing.overload
    def begin_episode(self, start_index: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        start an episode at maze.starts[start_index] (IndexError for a bad index)
        """
    @typing.overload
    def begin_episode(self, scan: RangeScan, start_pose: Pose2D) -> None:
        """
        start an episode on an observation made outside the agent (a live robot): the scan at the start and the start pose the mapper is told; the agent's world is not touched. ValueError for a scan of another ray count than world.n_rays
        """
    def choose_action(self) -> int:
        """
        the action of the current state (0 left, 1 right, 2 forward), chosen as step() chooses it; once per step, then observe() what it did
        """
    def clear_trace(self) -> None:
        ...
    def observe(self, scan: RangeScan, odometry: Odometry, reward: typing.SupportsFloat | typing.SupportsIndex, outcome: Outcome, episode_step: typing.SupportsInt | typing.SupportsIndex, true_pose: Pose2D | None = None) -> AgentStep:
        """
        what the chosen action did, observed outside the agent: the scan and odometry increment after it, the task's reward and outcome (RUNNING, or how the episode ends), the episode's step count, and the true pose when known (the mapper's error figures). Returns the AgentStep, as step() does
        """
    def reseed_world(self, seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        reseed the world's generator (noise, start draws), between episodes
        """
    def run(self, n_episodes: typing.SupportsInt | typing.SupportsIndex) -> list[EpisodeRecord]:
        """
        n episodes, GIL released; returns their EpisodeRecords
        """
    def run_episode(self) -> EpisodeRecord:
        """
        a whole episode, GIL released; returns its EpisodeRecord
        """
    def set_maze(self, maze: Maze, new_place: bool = False) -> None:
        """
        keep what was learnt and change the world, between episodes. new_place False (a moved goal, a closed door): the map, states and Q-values stay. True (another building): the map starts empty and the states go with their Q-values; the network stays, and with state_space.unit_prior each unit's mean Q-values seed its new states. ValueError for a maze the robot does not fit (nothing changes)
        """
    def set_q_values(self, state: typing.SupportsInt | typing.SupportsIndex, values: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        """
        overwrite one state's Q-values in the agent's learner (a hand-made policy)
        """
    def step(self) -> AgentStep:
        """
        one primitive step of the running episode
        """
    def to_bytes(self, tag: str = '') -> bytes:
        """
        the whole agent as a versioned checkpoint (between episodes only); `tag` is stored and must match on load
        """
    def trace(self) -> dict:
        """
        the trace kept so far as columns: a dict of numpy arrays (copies), one row per observation (action -1 marks an episode start)
        """
    @property
    def gtsom(self) -> Gtsom:
        """
        the network (a snapshot: a copy that does not follow the agent)
        """
    @property
    def history(self) -> list[EpisodeRecord]:
        """
        records of every finished episode
        """
    @property
    def in_episode(self) -> bool:
        ...
    @property
    def learner(self) -> QLearner:
        """
        the Q-learner (a snapshot: a copy)
        """
    @property
    def learning(self) -> bool:
        """
        True (default): epsilon-greedy with Q-updates. False: greedy actions (ties broken at random by the learner's generator, QLearner.sample_greedy_action), no reward reaches the learner; the network and mapper still adapt. Not saved. Switch between episodes only
        """
    @learning.setter
    def learning(self, value: bool) -> None:
        ...
    @property
    def mapper(self) -> GridMapper:
        """
        the mapper, live (keeps the agent alive); inspect it, do not update it
        """
    @property
    def maze(self) -> Maze:
        """
        the maze (a copy)
        """
    @property
    def params(self) -> AgentParams:
        """
        the parameters (a copy)
        """
    @property
    def recording(self) -> bool:
        """
        keep a trace of every observation from now on (off by default)
        """
    @recording.setter
    def recording(self, value: bool) -> None:
        ...
    @property
    def state_space(self) -> StateSpace:
        """
        the state identifier (a snapshot: a copy)
        """
    @property
    def total_steps(self) -> int:
        ...
    @property
    def world(self) -> World:
        """
        the world, live (keeps the agent alive); inspect it, do not step it: stepping it behind the agent's back desynchronises the agent
        """
class EvaluationParams:
    """
    How a greedy evaluation runs.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> EvaluationParams:
        ...
    def __deepcopy__(self, memo: dict) -> EvaluationParams:
        ...
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> dict:
        ...
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Keyword constructor: every field has a default; unknown keys and bad values raise.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: dict) -> None:
        ...
    def copy(self) -> EvaluationParams:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (name -> value).
        """
    def validate(self) -> None:
        """
        Raise ValueError naming the first bad field.
        """
    @property
    def episodes_per_start(self) -> int:
        """
        Rounds over the maze's start poses: episodes per start, >= 1.
        """
    @episodes_per_start.setter
    def episodes_per_start(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def index(self) -> int:
        """
        The evaluation's index, part of its noise seed (evaluation_seed). By convention the number of learning episodes finished when it runs. >= 0.
        """
    @index.setter
    def index(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class EvaluationEpisode:
    """
    One greedy evaluation episode (a row of evaluation.csv).
    """
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The fields as a dict (name -> value).
        """
    @property
    def eval_episode(self) -> int:
        """
        0-based within the evaluation
        """
    @property
    def final_position_error(self) -> float:
        """
        mapper's position error at the last step, metres
        """
    @property
    def new_states(self) -> int:
        """
        states the copy created (its start included)
        """
    @property
    def noise_seed(self) -> int:
        """
        the seed of the copy's world generator
        """
    @property
    def outcome(self) -> Outcome:
        """
        Goal, Collision or Timeout
        """
    @property
    def start_index(self) -> int:
        """
        which start pose of the maze (Maze::starts)
        """
    @property
    def steps(self) -> int:
        """
        primitive steps taken
        """
    @property
    def total_reward(self) -> float:
        """
        sum of the step rewards
        """
def component_seed(run_seed: typing.SupportsInt | typing.SupportsIndex, component: typing.SupportsInt | typing.SupportsIndex) -> int:
    """
    The seed of one component's generator, derived from the run seed (SplitMix64).
    """
def evaluate(agent: Agent, params: EvaluationParams = ...) -> list[EvaluationEpisode]:
    """
    Greedy evaluation of the agent's current policy on copies of it: every start pose
    in turn, params.episodes_per_start rounds, epsilon 0 (ties broken at random: QLearner.sample_greedy_action), no Q-update; each
    episode on a fresh copy whose world noise comes from evaluation_seed(run seed, params.index,
    episode). The agent is not changed. RuntimeError mid-episode, ValueError for bad params.
    Runs with the GIL released; meanwhile any other call on the agent from another thread raises
    RuntimeError ("Agent: busy in evaluate() on another thread"), and so does this one while the
    agent is busy. Returns a list of EvaluationEpisode.
    """
def evaluation_seed(run_seed: typing.SupportsInt | typing.SupportsIndex, index: typing.SupportsInt | typing.SupportsIndex, eval_episode: typing.SupportsInt | typing.SupportsIndex) -> int:
    """
    The noise seed of evaluation episode eval_episode of evaluation index of a run (SplitMix64 mixes of the run seed, a fixed tag, the index and the episode).
    """
def forward_blocked(scan: RangeScan, radius: typing.SupportsFloat | typing.SupportsIndex, distance: typing.SupportsFloat | typing.SupportsIndex) -> bool:
    """
    whether a straight forward move of distance metres would bring the robot's disc of radius metres into a valid return of scan, the scan taken at the robot's pose (ExplorationParams.predict_collisions' test, collision_check.hpp). ValueError for a negative or non-finite radius or distance
    """
def make_state_space(params: StateSpaceParams) -> StateSpace:
    """
    Build the identifier params.kind names (GtsomStateSpace or GridStateSpace).
    """
def mrpt_icp_slam_trajectory(path: str | os.PathLike[str], ini_path: str | os.PathLike[str], scan_label: str = '') -> dict:
    """
    MRPT's own ICP-SLAM (CMetricMapBuilderICP) over a rawlog, configured from an icp-slam ini file (ICP_options from [MappingApplication], ICP_params from [ICP]): a dict with poses (one (x, y, theta) per scan) and seconds (the builder's time per scan).
    """
def ray_layout(n_rays: typing.SupportsInt | typing.SupportsIndex, fov: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float]:
    """
    (angle_min, angle_increment) of the rays of a sensor, radians.
    """
def read_rawlog_arrays(path: str | os.PathLike[str], scan_label: str = '') -> dict:
    """
    The 2D laser scans of an MRPT rawlog (through MRPT's CRawlog) as plain arrays: a dict with layout ('actions' or 'observations'), scan_label, entries (rawlog entry index per scan), stamps_ns (int64, ns since the Unix epoch), ranges (scans x rays, metres, counter-clockwise, NaN = no return), odometry (scans x 3, absolute x, y, theta), angle_min, angle_increment, range_max and sensor_pose (x, y, yaw). ValueError naming the file and the entry index on bad input. Use gtsom_nav.io.rawlog.read_rawlog.
    """
def reduce_scans(ranges: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], sectors: typing.SupportsInt | typing.SupportsIndex, clip: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
    """
    (N, sectors) GTSOM inputs in [0, 1] from (N, rays) ranges in metres (NaN: no return): ray i of R in sector floor(i * sectors / R), a sector's shortest valid range clipped at clip and divided by it, 1 for a sector without a valid return (scan_reduction.hpp). The agent's reduction (GtsomInputParams) and replay's. ValueError for sectors outside [1, 4096] or clip not a distance > 0.
    """
def replay_scans(params: GridMapperParams, ranges: numpy.typing.ArrayLike, angle_min: typing.SupportsFloat | typing.SupportsIndex, angle_increment: typing.SupportsFloat | typing.SupportsIndex, range_max: typing.SupportsFloat | typing.SupportsIndex, increments: numpy.typing.ArrayLike, *, sensor_pose: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [0.0, 0.0, 0.0], start: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [0.0, 0.0, 0.0]) -> dict:
    """
    Replays scans (scans x rays, NaN = no return, given 0 and valid = 0 as a RangeScan) through a fresh GridMapper(params): reset_episode(start, scan 0), then update(scan i, increments[i]) for every later scan. A dict with poses (one per scan) and seconds per scan. Use gtsom_nav.io.rawlog.replay.
    """
def simplemap_to_occupancy_grid(path: str | os.PathLike[str], resolution: typing.SupportsFloat | typing.SupportsIndex = 0.05) -> OccupancyGrid:
    """
    An MRPT simplemap (.simplemap or .simplemap.gz) inserted into an MRPT occupancy grid (the grid's ray-spacing work-around applied, no returns insert nothing), as an OccupancyGrid.
    """
def write_rawlog(path: str | os.PathLike[str], layout: str, scans: collections.abc.Sequence[RangeScan], stamps_ns: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], odometry: numpy.typing.ArrayLike, with_odometry: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = [], label: str = 'LASER') -> None:
    """
    Writes RangeScans as an MRPT rawlog in the 'actions' or 'observations' layout, with their stamps (ns since the Unix epoch) and absolute odometry poses (scans x 3); with_odometry[i] = 0 leaves scan i's odometry entry out. Scans may differ in geometry. Use gtsom_nav.io.rawlog.write_rawlog for a ScanLog.
    """
def write_simplemap(path: str | os.PathLike[str], scans: collections.abc.Sequence[RangeScan], poses: numpy.typing.ArrayLike) -> None:
    """
    Writes RangeScans at robot poses (scans x 3: x, y, theta) as an MRPT simplemap, for tests of simplemap_to_occupancy_grid.
    """
DEFAULT_GOAL_RADIUS: float = 0.3
DEFAULT_ROBOT_RADIUS: float = 0.15
MAX_GRID_CELLS: int = 16777216
NO_STATE: int = -1
__version__: str = '0.2.0'
