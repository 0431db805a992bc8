"""
C++ core of gtsom-nav (GTSOM network, maze world, mapper, agent). Import `gtsom_nav`, not this module.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import os
import typing
__all__: list[str] = ['Action', 'Agent', 'AgentParams', 'AgentStep', 'AnchorMode', 'Bounds', 'CellCount', 'DEFAULT_GOAL_RADIUS', 'DEFAULT_ROBOT_RADIUS', 'EpisodeRecord', 'EpisodeStats', 'EvaluationEpisode', 'EvaluationParams', 'ExplorationParams', 'Goal', 'GridMapper', 'GridMapperParams', 'GridStateSpace', 'Gtsom', 'GtsomParams', 'GtsomStateSpace', 'GtsomStep', 'InheritScope', 'LocalizationMode', 'MapAccuracy', 'MapperUpdate', 'Maze', 'NO_STATE', 'OccupancyGrid', 'Odometry', 'Outcome', 'Pose2D', 'QLearner', 'QLearnerParams', 'RangeScan', 'RemovalGuard', 'RewardMode', 'Segment', 'StateIdentifier', 'StateInfo', 'StateObservation', 'StateQuery', 'StateSpaceKind', 'StateSpaceParams', 'StimulusMode', 'World', 'WorldParams', 'WorldStep', 'component_seed', 'evaluate', 'evaluation_seed', 'make_state_identifier', 'ray_layout']
class Pose2D:
    """
    A pose in the plane: x, y in metres, theta in radians.
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: Pose2D) -> bool:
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
    def theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x(self) -> float:
        """
        metres
        """
    @x.setter
    def x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> float:
        """
        metres
        """
    @y.setter
    def y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    def dtheta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dx(self) -> float:
        """
        forward displacement, metres
        """
    @dx.setter
    def dx(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dy(self) -> float:
        """
        leftward displacement, metres
        """
    @dy.setter
    def dy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class StimulusMode:
    """
    Which units receive a stimulus in the habituation update (eq. 2).
    
    Members:
    
      ALL_UNITS : every unit: S_i = exp(-||z - w_i||) (eq. 3 read literally; the paper's reading)
    
      WINNER_AND_NEIGHBOURS : as in GWR: the winner and its graph neighbours only; the rest get S = 0
    """
    ALL_UNITS: typing.ClassVar[StimulusMode]
    WINNER_AND_NEIGHBOURS: typing.ClassVar[StimulusMode]
    __members__: typing.ClassVar[dict[str, StimulusMode]]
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
    What keeps a fresh unit (h = 1) from being removed as unused at once.
    
    Members:
    
      NONE : no guard
    
      ONCE_HABITUATED : only units whose habituation once fell below habituation_threshold
    
      MIN_AGE : only units that have lived at least removal_min_age steps
    """
    MIN_AGE: typing.ClassVar[RemovalGuard]
    NONE: typing.ClassVar[RemovalGuard]
    ONCE_HABITUATED: typing.ClassVar[RemovalGuard]
    __members__: typing.ClassVar[dict[str, RemovalGuard]]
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
class GtsomParams:
    """
    Parameters of the GTSOM network; defaults are the paper's values (DESIGN.md §3). Keyword-constructible and validated.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> GtsomParams:
        ...
    def __deepcopy__(self, arg0: dict) -> GtsomParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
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
    def __setstate__(self, arg0: dict) -> None:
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
        a_T of eq. 6: insert when exp(-||z - w_v||) < a_T; in (0, 1]
        """
    @activity_threshold.setter
    def activity_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha(self) -> float:
        """
        integrator constant of eq. 1, in [0, 1)
        """
    @alpha.setter
    def alpha(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def beta(self) -> float:
        """
        differentiator constant of eq. 1, in [0, 1)
        """
    @beta.setter
    def beta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma(self) -> float:
        """
        habituation decay constant of eq. 2, >= 0
        """
    @gamma.setter
    def gamma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def habituation_threshold(self) -> float:
        """
        h_T of eq. 6: insert only when the winner's h_v < h_T; in (0, 1]
        """
    @habituation_threshold.setter
    def habituation_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kappa(self) -> float:
        """
        habituation recovery constant of eq. 2, >= 0
        """
    @kappa.setter
    def kappa(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_edge_age(self) -> int:
        """
        I_max: an edge older than this many steps is removed; >= 1
        """
    @max_edge_age.setter
    def max_edge_age(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_units(self) -> int:
        """
        hard cap on the number of units; 0 = no cap
        """
    @max_units.setter
    def max_units(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_winner_rate(self) -> float:
        """
        cap on the winner's rate e_v, in (0, 1]; 1 = no cap (the paper)
        """
    @max_winner_rate.setter
    def max_winner_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def neighbour_rate_divisor(self) -> float:
        """
        e_n = e_v / neighbour_rate_divisor (eq. 5); >= 1
        """
    @neighbour_rate_divisor.setter
    def neighbour_rate_divisor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def removal_guard(self) -> RemovalGuard:
        """
        what keeps a fresh unit from being removed as unused at once
        """
    @removal_guard.setter
    def removal_guard(self, arg0: RemovalGuard) -> None:
        ...
    @property
    def removal_habituation(self) -> float:
        """
        a unit whose habituation exceeds this is unused and removed; in (0, 1]
        """
    @removal_habituation.setter
    def removal_habituation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def removal_min_age(self) -> int:
        """
        with RemovalGuard.MIN_AGE: steps a unit lives before it may be removed
        """
    @removal_min_age.setter
    def removal_min_age(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stimulus(self) -> StimulusMode:
        """
        which units are stimulated in the habituation update
        """
    @stimulus.setter
    def stimulus(self, arg0: StimulusMode) -> None:
        ...
    @property
    def tau(self) -> float:
        """
        habituation rate of eq. 2, per step, in (0, 1]
        """
    @tau.setter
    def tau(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def temporal_memory(self) -> bool:
        """
        z = [x, y] (True) or z = x (False: a plain growing network)
        """
    @temporal_memory.setter
    def temporal_memory(self, arg0: bool) -> None:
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
    def __setstate__(self, arg0: bytes) -> None:
        ...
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
    def step(self, x: typing.Any) -> GtsomStep:
        """
        One step on a 1-D input of any real dtype (contiguous or not). Returns a GtsomStep. Raises (and changes nothing) on a wrong length, NaN/inf or a non-numeric array.
        """
    def step_many(self, X: typing.Any) -> numpy.typing.NDArray[numpy.int64]:
        """
        Run one step per row of a (T, input_dim) array in C++ (the GIL released); returns the T winner ids. The whole array is checked before the first step.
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
    How the GridMapper estimates the robot's pose.
    
    Members:
    
      ICP_SLAM : MRPT's CMetricMapBuilderICP (ICP against its map of raw scan points)
    
      SCAN_TO_MAP : MRPT's CICP against the occupied cells of the mapper's own grid (the default)
    
      ODOMETRY : dead reckoning: the honest baseline
    
      GROUND_TRUTH : the simulator's true pose: for ablations and reference maps only
    
      MCL : MRPT's particle filter on a map saved earlier (prior_map)
    """
    GROUND_TRUTH: typing.ClassVar[LocalizationMode]
    ICP_SLAM: typing.ClassVar[LocalizationMode]
    MCL: typing.ClassVar[LocalizationMode]
    ODOMETRY: typing.ClassVar[LocalizationMode]
    SCAN_TO_MAP: typing.ClassVar[LocalizationMode]
    __members__: typing.ClassVar[dict[str, LocalizationMode]]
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
    Parameters of a GridMapper; keyword-constructible and validated. `mode` takes a LocalizationMode or its name ('scan_to_map', 'icp_slam', 'odometry', 'ground_truth', 'mcl').
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> GridMapperParams:
        ...
    def __deepcopy__(self, arg0: dict) -> GridMapperParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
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
    def __setstate__(self, arg0: dict) -> None:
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
        occupancy written by one hit, in (0.5, 1)
        """
    @hit_probability.setter
    def hit_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_alpha(self) -> float:
        """
        threshold shrink factor, in (0, 1)
        """
    @icp_alpha.setter
    def icp_alpha(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_gate_floor_theta(self) -> float:
        """
        ... plus this, radians
        """
    @icp_gate_floor_theta.setter
    def icp_gate_floor_theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_gate_floor_xy(self) -> float:
        """
        ... plus this, metres
        """
    @icp_gate_floor_xy.setter
    def icp_gate_floor_xy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_gate_sigmas(self) -> float:
        """
        scan_to_map: refuse matches beyond this many predicted std devs ...
        """
    @icp_gate_sigmas.setter
    def icp_gate_sigmas(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_heading_retries(self) -> int:
        """
        scan_to_map: ICP retries from other headings when a match fails, <= 16
        """
    @icp_heading_retries.setter
    def icp_heading_retries(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_insertion_ang_distance(self) -> float:
        """
        icp_slam: ... or turning this much, radians
        """
    @icp_insertion_ang_distance.setter
    def icp_insertion_ang_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_insertion_lin_distance(self) -> float:
        """
        icp_slam: insert a scan after moving this far, metres
        """
    @icp_insertion_lin_distance.setter
    def icp_insertion_lin_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_localization_ang_distance(self) -> float:
        """
        icp_slam: ... or turning this much, radians
        """
    @icp_localization_ang_distance.setter
    def icp_localization_ang_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_localization_lin_distance(self) -> float:
        """
        icp_slam: ICP after moving this far, metres
        """
    @icp_localization_lin_distance.setter
    def icp_localization_lin_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_max_iterations(self) -> int:
        """
        ICP iterations per match, >= 1
        """
    @icp_max_iterations.setter
    def icp_max_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_min_goodness(self) -> float:
        """
        fraction of scan points that must match to accept, in [0, 1]
        """
    @icp_min_goodness.setter
    def icp_min_goodness(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_points_fuse_distance(self) -> float:
        """
        icp_slam: fuse new map points closer than this, metres
        """
    @icp_points_fuse_distance.setter
    def icp_points_fuse_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_reference_rebuild_interval(self) -> int:
        """
        scan_to_map: rebuild the points map every this many steps, >= 1
        """
    @icp_reference_rebuild_interval.setter
    def icp_reference_rebuild_interval(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_smallest_threshold_dist(self) -> float:
        """
        final correspondence distance, metres
        """
    @icp_smallest_threshold_dist.setter
    def icp_smallest_threshold_dist(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_threshold_ang(self) -> float:
        """
        initial correspondence angular distance, radians
        """
    @icp_threshold_ang.setter
    def icp_threshold_ang(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def icp_threshold_dist(self) -> float:
        """
        initial correspondence distance, metres
        """
    @icp_threshold_dist.setter
    def icp_threshold_dist(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial_half_extent(self) -> float:
        """
        half-size of the first allocation, metres (the grid grows)
        """
    @initial_half_extent.setter
    def initial_half_extent(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mcl_init_std_theta(self) -> float:
        """
        mcl: initial spread around a start pose, radians
        """
    @mcl_init_std_theta.setter
    def mcl_init_std_theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mcl_init_std_xy(self) -> float:
        """
        mcl: initial spread around a start pose, metres
        """
    @mcl_init_std_xy.setter
    def mcl_init_std_xy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mcl_particles(self) -> int:
        """
        mcl: particles (fixed sample size), >= 1
        """
    @mcl_particles.setter
    def mcl_particles(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mcl_sigma_hit(self) -> float:
        """
        mcl: likelihood-field std dev of a hit around a wall, metres
        """
    @mcl_sigma_hit.setter
    def mcl_sigma_hit(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mode(self) -> LocalizationMode:
        """
        how poses are estimated (LocalizationMode or its name)
        """
    @mode.setter
    def mode(self, arg1: typing.Any) -> None:
        ...
    @property
    def odom_alpha1(self) -> float:
        """
        odometry rotation variance per squared rotation, rad^2 per rad^2
        """
    @odom_alpha1.setter
    def odom_alpha1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha2(self) -> float:
        """
        odometry rotation variance per squared translation, rad^2 per m^2
        """
    @odom_alpha2.setter
    def odom_alpha2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha3(self) -> float:
        """
        odometry translation variance per squared translation, m^2 per m^2
        """
    @odom_alpha3.setter
    def odom_alpha3(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha4(self) -> float:
        """
        odometry translation variance per squared rotation, m^2 per rad^2
        """
    @odom_alpha4.setter
    def odom_alpha4(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_min_std_theta(self) -> float:
        """
        odometry noise floor per step, radians
        """
    @odom_min_std_theta.setter
    def odom_min_std_theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_min_std_xy(self) -> float:
        """
        odometry noise floor per step, metres
        """
    @odom_min_std_xy.setter
    def odom_min_std_xy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def resolution(self) -> float:
        """
        cell size, metres (> 0)
        """
    @resolution.setter
    def resolution(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
class EpisodeStats:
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
    def __init__(self, probability: typing.Any, resolution: typing.SupportsFloat | typing.SupportsIndex, origin: typing.Any = (0.0, 0.0)) -> None:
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
    others build their own. Not thread-safe: one mapper per thread.
    """
    @staticmethod
    def from_bytes(data: bytes) -> GridMapper:
        """
        A mapper from to_bytes(); RuntimeError on a foreign, newer, truncated or corrupt buffer
        """
    def __getstate__(self) -> bytes:
        ...
    def __init__(self, params: typing.Any = None, seed: typing.SupportsInt | typing.SupportsIndex = 0, prior_map: OccupancyGrid | None = None) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: bytes) -> None:
        ...
    def count_cells(self, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex, radius: typing.SupportsFloat | typing.SupportsIndex) -> CellCount:
        """
        The cells whose centre lies within radius metres of (x, y), and how many are still unknown (off the grid counts as unknown); reads only that window. ValueError for a non-finite point or a radius outside (0, 100].
        """
    def map_accuracy(self, walls: typing.Any, tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> MapAccuracy:
        """
        Accuracy against walls given as an (N, 4) array of segments x0, y0, x1, y1 (metres): the fraction of observed cells classified correctly. An occupied cell is correct within `tolerance` metres of a wall (0: one cell), a free cell when no wall crosses it.
        """
    def occupancy_grid(self) -> OccupancyGrid:
        """
        the grid as an OccupancyGrid (a copy)
        """
    def reset_episode(self, start: typing.Any, scan: typing.Any = None, *, angle_min: typing.Any = None, angle_increment: typing.Any = None, range_max: typing.Any = None) -> None:
        """
        Start an episode at the known pose `start` (Pose2D or (x, y, theta)); the map is kept. `scan`, the scan taken there, anchors the map (see update for its forms).
        """
    def save_ros_map(self, yaml_path: typing.Any, starts: typing.Any = None, goal: typing.Any = None) -> None:
        """
        Write a ROS map_server map: the YAML and, beside it, a trinary PGM of the same stem (occupied p > 0.5: 0, free p < 0.5: 254, unknown: 205). `starts` ((x, y, theta) each) and `goal` ((x, y)), when given, become the YAML keys starts and goal that Maze.from_ros_map reads.
        """
    def to_bytes(self) -> bytes:
        """
        An exact checkpoint in the versioned binary format: a mapper from_bytes() of it continues bit for bit like this one (equal mappers give equal bytes).
        """
    def update(self, scan: typing.Any, odometry: typing.Any, true_pose: typing.Any = None, *, angle_min: typing.Any = None, angle_increment: typing.Any = None, range_max: typing.Any = None) -> MapperUpdate:
        """
        One step: the robot moved by `odometry` (Odometry or (dx, dy, dtheta), robot frame of the previous pose), then took `scan`: an object with ranges, angle_min, angle_increment and range_max, or an array of ranges (metres) whose geometry defaults to the World's (n rays over 360 degrees from -pi, range_max 4 m). `true_pose` is used by ground_truth mode and for the error statistics only.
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
    def episode_stats(self) -> list[EpisodeStats]:
        """
        EpisodeStats of every episode so far, the current one last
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
    Which state identifier to build.
    
    Members:
    
      GTSOM : GTSOM unit x anchored location (DESIGN.md §4)
    
      GRID : fixed (x, y, heading) grid cells from the pose estimate alone (the baseline)
    """
    GRID: typing.ClassVar[StateSpaceKind]
    GTSOM: typing.ClassVar[StateSpaceKind]
    __members__: typing.ClassVar[dict[str, StateSpaceKind]]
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
    What a GTSOM state's anchor holds.
    
    Members:
    
      POSITION : (x, y) only: the paper's reading
    
      POSITION_HEADING : (x, y, theta): within R and within heading_tolerance (DESIGN.md §8)
    """
    POSITION: typing.ClassVar[AnchorMode]
    POSITION_HEADING: typing.ClassVar[AnchorMode]
    __members__: typing.ClassVar[dict[str, AnchorMode]]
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
    Which states a new GTSOM state may inherit its Q-values from.
    
    Members:
    
      ANY_UNIT : the nearest state of any unit: spatial generalisation (DESIGN.md §8)
    
      SAME_GROUP : only states of units in the winner's group (its connected component)
    
      SAME_UNIT : only the winner's own states
    """
    ANY_UNIT: typing.ClassVar[InheritScope]
    SAME_GROUP: typing.ClassVar[InheritScope]
    SAME_UNIT: typing.ClassVar[InheritScope]
    __members__: typing.ClassVar[dict[str, InheritScope]]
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
    def __deepcopy__(self, arg0: dict) -> StateSpaceParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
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
    def __setstate__(self, arg0: dict) -> None:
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
        what an anchor holds: POSITION (the paper) or POSITION_HEADING
        """
    @anchor.setter
    def anchor(self, arg0: AnchorMode) -> None:
        ...
    @property
    def cell_size(self) -> float:
        """
        grid: side of a square cell; metres, > 0
        """
    @cell_size.setter
    def cell_size(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_bins(self) -> int:
        """
        grid: number of heading bins, bin 0 centred on heading 0; >= 1
        """
    @heading_bins.setter
    def heading_bins(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_tolerance(self) -> float:
        """
        with POSITION_HEADING: largest heading difference that still matches; radians, in (0, pi]
        """
    @heading_tolerance.setter
    def heading_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inherit_radius(self) -> float:
        """
        how far the state inherited from may be; metres, >= 0
        """
    @inherit_radius.setter
    def inherit_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inherit_scope(self) -> InheritScope:
        """
        whose states may be inherited from: ANY_UNIT, SAME_GROUP or SAME_UNIT
        """
    @inherit_scope.setter
    def inherit_scope(self, arg0: InheritScope) -> None:
        ...
    @property
    def inherit_values(self) -> bool:
        """
        a new state inherits the Q-values of the nearest state within inherit_radius (DESIGN.md §8); off in the paper
        """
    @inherit_values.setter
    def inherit_values(self, arg0: bool) -> None:
        ...
    @property
    def kind(self) -> StateSpaceKind:
        """
        which identifier make_state_identifier builds
        """
    @kind.setter
    def kind(self, arg0: StateSpaceKind) -> None:
        ...
    @property
    def origin_x(self) -> float:
        """
        grid: cell boundaries at origin_x + i * cell_size; metres
        """
    @origin_x.setter
    def origin_x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def origin_y(self) -> float:
        """
        grid: cell boundaries at origin_y + j * cell_size; metres
        """
    @origin_y.setter
    def origin_y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        R: a state of the winner within this distance is the state; metres, > 0
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    def pose(self, arg0: Pose2D) -> None:
        ...
    @property
    def winner(self) -> int:
        """
        winning GTSOM unit id (grid: ignored)
        """
    @winner.setter
    def winner(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def winner_group(self) -> list[int]:
        """
        units of the winner's group, sorted (Gtsom.group_of); read only with inherit_scope SAME_GROUP (a list copy: assign, don't append)
        """
    @winner_group.setter
    def winner_group(self, arg0: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]) -> None:
        ...
class StateObservation:
    """
    Which state, whether it is new, and what it inherits (or -1).
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: StateObservation) -> bool:
        ...
    def __init__(self, state: typing.SupportsInt | typing.SupportsIndex = -1, is_new: bool = False, inherit_from: typing.SupportsInt | typing.SupportsIndex = -1) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def inherit_from(self) -> int:
        """
        for a new state: the state whose Q-values it should copy, or -1
        """
    @inherit_from.setter
    def inherit_from(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def is_new(self) -> bool:
        """
        True when this call created it
        """
    @is_new.setter
    def is_new(self, arg0: bool) -> None:
        ...
    @property
    def state(self) -> int:
        """
        the current state id
        """
    @state.setter
    def state(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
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
class StateIdentifier:
    """
    Turns (winner unit, estimated pose) into a discrete state id. Build one with
    ``make_state_identifier(params)`` or as GtsomStateSpace / GridStateSpace.
    
    State ids are stable and never reused. Every list or array returned is a copy.
    """
    @staticmethod
    def from_bytes(data: bytes) -> StateIdentifier:
        """
        an identifier (of either kind) from to_bytes(); RuntimeError on a wrong or corrupt buffer
        """
    def __contains__(self, state: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def __len__(self) -> int:
        ...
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
        Drop the states a removed GTSOM unit owned; returns their ids (a list), to drop their Q-values too. Empty for a unit that owns none, and always for the grid.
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
class GtsomStateSpace(StateIdentifier):
    """
    GTSOM unit x anchored location (DESIGN.md §4). The winner's nearest state within R (and, with
    AnchorMode.POSITION_HEADING, within heading_tolerance) is the state, else a new one is
    anchored at the pose. Different units never share a state.
    """
    def __getstate__(self: StateIdentifier) -> bytes:
        ...
    def __init__(self, params: StateSpaceParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: bytes) -> None:
        ...
    def states_of_unit(self, unit: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.int64]:
        """
        ids of a unit's states in creation order (empty if none); a copy
        """
    @property
    def n_units(self) -> int:
        """
        units that own a state
        """
class GridStateSpace(StateIdentifier):
    """
    Fixed (x, y, heading) grid cells from the pose estimate alone; the winner is ignored. Cells are
    numbered in the order first visited. The baseline that tests the planning level alone.
    """
    def __getstate__(self: StateIdentifier) -> bytes:
        ...
    def __init__(self, params: StateSpaceParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: bytes) -> None:
        ...
    def cell_of(self, pose: Pose2D) -> tuple[int, int, int]:
        """
        the cell (i, j, heading_bin) of a pose
        """
class RewardMode:
    """
    Which return a held decision is updated with.
    
    Members:
    
      SUM : G = sum of the rewards since the last update, bootstrap discount^1 (DESIGN.md §5 as written)
    
      SEMI_MARKOV : G = sum_i discount^i r_i over the k steps held, bootstrap discount^k (SMDP)
    """
    SEMI_MARKOV: typing.ClassVar[RewardMode]
    SUM: typing.ClassVar[RewardMode]
    __members__: typing.ClassVar[dict[str, RewardMode]]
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
    Parameters of the Q-learner; defaults are the paper's values (DESIGN.md §3). Keyword-constructible and validated.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> QLearnerParams:
        ...
    def __deepcopy__(self, arg0: dict) -> QLearnerParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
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
    def __setstate__(self, arg0: dict) -> None:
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
        beta of the learning-only count bonus beta / sqrt(n(s, a)) added to the return of every update, n counting the updates of (s, a); reward units, >= 0, 0 = off
        """
    @count_bonus.setter
    def count_bonus(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def discount(self) -> float:
        """
        gamma_Q per primitive step, in [0, 1]; the paper: 0.95
        """
    @discount.setter
    def discount(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def epsilon(self) -> float:
        """
        probability of a uniformly random action at a decision, in [0, 1]; the paper: 0.05
        """
    @epsilon.setter
    def epsilon(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial_value(self) -> float:
        """
        Q-value of every action of a new state that inherits nothing; finite
        """
    @initial_value.setter
    def initial_value(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def learning_rate(self) -> float:
        """
        step size of the update, in (0, 1]; the paper: 0.9
        """
    @learning_rate.setter
    def learning_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_hold_steps(self) -> int:
        """
        a decision held this many primitive steps in one state ends as if the state changed; >= 0, 0 = never (the paper)
        """
    @max_hold_steps.setter
    def max_hold_steps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def n_actions(self) -> int:
        """
        number of actions; >= 1
        """
    @n_actions.setter
    def n_actions(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reward_mode(self) -> RewardMode:
        """
        SUM (DESIGN.md §5 as written) or SEMI_MARKOV (discounted over the k steps a decision was held)
        """
    @reward_mode.setter
    def reward_mode(self, arg0: RewardMode) -> None:
        ...
    @property
    def trace_decay(self) -> float:
        """
        lambda of Watkins's Q(lambda) with replacing traces (config key q_learning.lambda), in [0, 1]; traces decay by discount^m * lambda per decision and are cut after an exploratory action; 0 = one-step Q-learning (the paper), bit for bit
        """
    @trace_decay.setter
    def trace_decay(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class QLearner:
    """
    Epsilon-greedy tabular Q-learning with held decisions over a state set that grows and shrinks.
    
    Drive it once per primitive step: ``a = q.act(observation)`` (adds a new state, keeps the held
    action while the state stays the same, else updates the state the decision was made in and
    decides anew), then ``q.observe_reward(r)``; at a goal or collision ``q.end_episode(True)``
    (bootstrap 0), at a time-out ``q.end_episode(False, state)``. ``q.remove_states(ids)`` when the
    state identifier drops states. Random draws come from the learner's own seeded generator.
    
    Every array returned is a copy.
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
    def __setstate__(self, arg0: bytes) -> None:
        ...
    @typing.overload
    def act(self, observation: StateObservation) -> int:
        """
        add_state(obs.state, obs.inherit_from) if obs.is_new, then act(obs.state)
        """
    @typing.overload
    def act(self, state: typing.SupportsInt | typing.SupportsIndex) -> int:
        """
        The action for the current state (held while the state stays the same; on a change the held decision is updated first). IndexError for an unknown state.
        """
    def add_state(self, state: typing.SupportsInt | typing.SupportsIndex, inherit_from: typing.SupportsInt | typing.SupportsIndex = -1) -> None:
        """
        Create a state's Q-values: a copy of inherit_from's, or initial_value. ValueError for a negative or existing id, IndexError for an unknown inherit_from.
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
        Drop several states (e.g. StateIdentifier.remove_unit's result); returns how many were present.
        """
    def reset_episode(self) -> None:
        """
        Forget the held decision without an update; Q-values stay.
        """
    def sample_greedy_action(self, state: typing.SupportsInt | typing.SupportsIndex) -> int:
        """
        argmax_a Q(state, a), ties broken at random by the learner's generator (one draw; what greedy evaluation uses)
        """
    def set_q_values(self, state: typing.SupportsInt | typing.SupportsIndex, values: typing.Any) -> None:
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
    def __eq__(self, arg0: Segment) -> bool:
        ...
    def __init__(self, a: typing.Any, b: typing.Any) -> None:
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
    def __eq__(self, arg0: Goal) -> bool:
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
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x(self) -> float:
        """
        metres
        """
    @x.setter
    def x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> float:
        """
        metres
        """
    @y.setter
    def y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    def builtin(name: str) -> Maze:
        """
        A built-in maze: 'corridor', 'cross' (the paper's), 'labyrinth', 't_maze'.
        """
    @staticmethod
    def builtin_names() -> list[str]:
        """
        Names of the built-in mazes, sorted.
        """
    @staticmethod
    def cross(corridor_width: typing.SupportsFloat | typing.SupportsIndex = 1.0, arm_length: typing.SupportsFloat | typing.SupportsIndex = 4.0, end_offset: typing.SupportsFloat | typing.SupportsIndex = 3.5) -> Maze:
        """
        The cross of DESIGN.md §6 with other sizes (metres).
        """
    @staticmethod
    def from_ascii(text_or_path: typing.Any, cell_size: typing.SupportsFloat | typing.SupportsIndex = 1.0, goal_radius: typing.SupportsFloat | typing.SupportsIndex = 0.3, robot_radius: typing.SupportsFloat | typing.SupportsIndex = 0.15, name: str | None = None, source: str | None = None) -> Maze:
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
    def from_occupancy(grid: typing.Any, resolution: typing.SupportsFloat | typing.SupportsIndex, origin: typing.Any, starts: typing.Any, goal: typing.Any, source: str = '<map>', robot_radius: typing.SupportsFloat | typing.SupportsIndex = 0.15, name: str | None = None) -> Maze:
        """
        A maze from a 2-D occupancy array (rows, columns; row 0 is the TOP row, as in an image; truthy = wall) of cells resolution metres wide; origin (x, y, yaw) is the pose of the lower-left corner. Walls: the outline of the occupied cells, merged.
        """
    @staticmethod
    def from_ros_map(yaml_path: str | os.PathLike, starts: typing.Sequence[typing.Sequence[float]] | None = None, goal: typing.Sequence[float] | None = None, robot_radius: float | None = None, goal_radius: float | None = None, unknown_is_wall: bool = False, name: str | None = None):
        """
        A Maze from a ROS map_server map (YAML + PGM/PNG); see this module's docstring.
        
            ``starts``: ``[(x, y, theta), ...]`` in metres and radians, world frame; ``goal``:
            ``(x, y)`` or ``(x, y, radius)``. When None they come from the YAML keys ``starts`` and
            ``goal``. ``goal_radius`` (metres) applies to a goal given without a radius (default
            0.3 m). ``robot_radius`` (default 0.15 m) is the robot the navigability check uses.
            
        """
    def __getstate__(self) -> tuple[numpy.typing.NDArray[numpy.float64], list, tuple[float, float, float], str]:
        ...
    def __init__(self, walls: typing.Any, starts: typing.Any, goal: typing.Any, name: str = 'custom', robot_radius: typing.SupportsFloat | typing.SupportsIndex = 0.15) -> None:
        """
        walls: Segments or an (N, 4) array of x1, y1, x2, y2; starts: Pose2D or (x, y, theta); goal: Goal or (x, y[, radius]). robot_radius = 0 checks only the geometry.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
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
    One sweep of range sensors (ROS LaserScan convention): ray i points at angle_min + i * angle_increment from the heading; a ray with no echo reads exactly range_max.
    """
    def __init__(self, ranges: typing.Any, angle_min: typing.SupportsFloat | typing.SupportsIndex = 0.0, angle_increment: typing.SupportsFloat | typing.SupportsIndex = 0.0, range_max: typing.SupportsFloat | typing.SupportsIndex = 4.0) -> None:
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
    def angle_increment(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angle_min(self) -> float:
        """
        radians, relative to the heading
        """
    @angle_min.setter
    def angle_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_max(self) -> float:
        """
        metres
        """
    @range_max.setter
    def range_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ranges(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        distances, metres (a float64 copy)
        """
    @ranges.setter
    def ranges(self, arg1: typing.Any) -> None:
        ...
class Action:
    """
    The paper's three actions.
    
    Members:
    
      TURN_LEFT : turn turn_angle counter-clockwise in place
    
      TURN_RIGHT : turn turn_angle clockwise in place
    
      FORWARD : drive forward_step along the heading
    """
    FORWARD: typing.ClassVar[Action]
    TURN_LEFT: typing.ClassVar[Action]
    TURN_RIGHT: typing.ClassVar[Action]
    __members__: typing.ClassVar[dict[str, Action]]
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
    
      RUNNING : the episode goes on
    
      GOAL : the robot reached the goal (terminated)
    
      COLLISION : the robot touched a wall (terminated)
    
      TIMEOUT : the step cap was reached (truncated)
    """
    COLLISION: typing.ClassVar[Outcome]
    GOAL: typing.ClassVar[Outcome]
    RUNNING: typing.ClassVar[Outcome]
    TIMEOUT: typing.ClassVar[Outcome]
    __members__: typing.ClassVar[dict[str, Outcome]]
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
    Every parameter of the maze world; defaults from DESIGN.md §6. Keyword-constructible, validated (ValueError names the field).
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> WorldParams:
        ...
    def __deepcopy__(self, arg0: dict) -> WorldParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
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
    def __setstate__(self, arg0: dict) -> None:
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
        reward of the colliding step (replaces the move reward)
        """
    @collision_reward.setter
    def collision_reward(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def forward_speed(self) -> float:
        """
        m/s, in [0.001, 1000]; sets Box2D's time step
        """
    @forward_speed.setter
    def forward_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def forward_step(self) -> float:
        """
        distance of one FORWARD, metres, in [0.0001, 100]
        """
    @forward_step.setter
    def forward_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fov(self) -> float:
        """
        field of view, radians, in (0, 2 pi]
        """
    @fov.setter
    def fov(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_radius(self) -> float:
        """
        goal recognition radius, metres; 0 = the maze's
        """
    @goal_radius.setter
    def goal_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_reward(self) -> float:
        """
        reward of the step reaching the goal (replaces the move reward)
        """
    @goal_reward.setter
    def goal_reward(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_steps(self) -> int:
        """
        steps per episode, >= 1; reaching it is a TIMEOUT
        """
    @max_steps.setter
    def max_steps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def move_reward(self) -> float:
        """
        reward of a FORWARD
        """
    @move_reward.setter
    def move_reward(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def n_rays(self) -> int:
        """
        number of range rays, in [1, 4096]
        """
    @n_rays.setter
    def n_rays(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha1(self) -> float:
        """
        odometry: rotation noise from rotation, rad^2/rad^2
        """
    @odom_alpha1.setter
    def odom_alpha1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha2(self) -> float:
        """
        odometry: rotation noise from translation, rad^2/m^2
        """
    @odom_alpha2.setter
    def odom_alpha2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha3(self) -> float:
        """
        odometry: translation noise from translation, m^2/m^2
        """
    @odom_alpha3.setter
    def odom_alpha3(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def odom_alpha4(self) -> float:
        """
        odometry: translation noise from rotation, m^2/rad^2
        """
    @odom_alpha4.setter
    def odom_alpha4(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position_iterations(self) -> int:
        """
        Box2D, in [1, 1000]
        """
    @position_iterations.setter
    def position_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def range_max(self) -> float:
        """
        sensor range, metres, in [0.001, 10000]; no echo reads exactly this
        """
    @range_max.setter
    def range_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_noise_sigma(self) -> float:
        """
        std of the Gaussian range noise, metres, in [0, 10000]
        """
    @range_noise_sigma.setter
    def range_noise_sigma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def robot_mass(self) -> float:
        """
        kg, in [1e-6, 1e6]
        """
    @robot_mass.setter
    def robot_mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def robot_radius(self) -> float:
        """
        metres, in [0.001, 100]
        """
    @robot_radius.setter
    def robot_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def substeps(self) -> int:
        """
        Box2D steps per forward move, in [1, 10000]; step / substeps <= 2 m
        """
    @substeps.setter
    def substeps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_angle(self) -> float:
        """
        radians, in (0, pi]
        """
    @turn_angle.setter
    def turn_angle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_reward(self) -> float:
        """
        reward of a turn
        """
    @turn_reward.setter
    def turn_reward(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def velocity_iterations(self) -> int:
        """
        Box2D, in [1, 1000]
        """
    @velocity_iterations.setter
    def velocity_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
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
    Not thread-safe; one World per thread. ``rollout`` runs many steps with the GIL released.
    """
    def __init__(self, maze: Maze, params: WorldParams = ..., seed: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def cast_rays(self, pose: typing.Any) -> RangeScan:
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
    def rollout(self, actions: typing.Any, auto_reset: bool = False) -> dict:
        """
        Run a 1-D array of actions in C++ with the GIL released. Returns a dict of arrays with one row per step taken: ranges (T, n_rays), odometry (T, 3), true_pose (T, 3), reward (T,), outcome (T,) as Outcome values. Stops early when an episode ends, unless auto_reset (then the next action follows a reset, not recorded). While it runs, any other call on this world (from another thread) raises RuntimeError.
        """
    def step(self, action: typing.Any) -> WorldStep:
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
    def true_pose(self) -> Pose2D:
        """
        same as pose
        """
class ExplorationParams:
    """
    Learning-only exploration bonuses that need the map (the count bonus is QLearnerParams.count_bonus). Never part of a recorded reward.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> ExplorationParams:
        ...
    def __deepcopy__(self, arg0: dict) -> ExplorationParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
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
    def __setstate__(self, arg0: dict) -> None:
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
        reward per m^2 of the cells within frontier_radius of the robot that a step's scan turned from unknown to known; finite, >= 0, 0 = off
        """
    @frontier_bonus.setter
    def frontier_bonus(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def frontier_radius(self) -> float:
        """
        radius of that disc around the pose before the step, metres, in (0, 10]
        """
    @frontier_radius.setter
    def frontier_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class AgentParams:
    """
    Every parameter of every level, and the run's seed. Each section is the bound params struct of its level.
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> AgentParams:
        ...
    def __deepcopy__(self, arg0: dict) -> AgentParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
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
    def __setstate__(self, arg0: dict) -> None:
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
    def exploration(self, arg0: ExplorationParams) -> None:
        ...
    @property
    def gtsom(self) -> GtsomParams:
        """
        GtsomParams: the network
        """
    @gtsom.setter
    def gtsom(self, arg0: GtsomParams) -> None:
        ...
    @property
    def mapper(self) -> GridMapperParams:
        """
        GridMapperParams: map and localization
        """
    @mapper.setter
    def mapper(self, arg0: GridMapperParams) -> None:
        ...
    @property
    def q_learning(self) -> QLearnerParams:
        """
        QLearnerParams: planning
        """
    @q_learning.setter
    def q_learning(self, arg0: QLearnerParams) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        the run's seed (every component's generator is derived from it)
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def state_space(self) -> StateSpaceParams:
        """
        StateSpaceParams: state identification
        """
    @state_space.setter
    def state_space(self, arg0: StateSpaceParams) -> None:
        ...
    @property
    def world(self) -> WorldParams:
        """
        WorldParams: robot, sensors, noise, task
        """
    @world.setter
    def world(self, arg0: WorldParams) -> None:
        ...
class EpisodeRecord:
    """
    What one episode did (a row of episodes.csv).
    """
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        ...
    @property
    def ate(self) -> float:
        """
        absolute trajectory error, metres (RMSE)
        """
    @property
    def episode(self) -> int:
        """
        0-based index
        """
    @property
    def final_position_error(self) -> float:
        """
        position error at the last step, metres
        """
    @property
    def n_groups(self) -> int:
        """
        GTSOM groups at the end
        """
    @property
    def n_states(self) -> int:
        """
        Markov states at the end
        """
    @property
    def n_units(self) -> int:
        """
        GTSOM units at the end
        """
    @property
    def outcome(self) -> Outcome:
        """
        Outcome.GOAL, COLLISION or TIMEOUT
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
    stepped together (World -> Gtsom + GridMapper -> StateIdentifier -> QLearner -> action).
    
    ``run(n)`` and ``run_episode()`` run in C++ with the GIL released. ``gtsom``, ``learner`` and
    ``state_space`` are snapshots (copies); ``world`` and ``mapper`` are live views that keep the
    agent alive, for inspection only.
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
    def clear_trace(self) -> None:
        ...
    def reseed_world(self, seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        reseed the world's generator (noise, start draws), between episodes
        """
    def run(self, n_episodes: typing.SupportsInt | typing.SupportsIndex) -> list[EpisodeRecord]:
        """
        n episodes; returns their EpisodeRecords
        """
    def run_episode(self) -> EpisodeRecord:
        """
        a whole episode; returns its EpisodeRecord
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
        True (default): epsilon-greedy with Q-updates. False: greedy actions (lowest index on ties), no reward reaches the learner; the network and mapper still adapt. Not saved. Switch between episodes only
        """
    @learning.setter
    def learning(self, arg1: bool) -> None:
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
    def recording(self, arg1: bool) -> None:
        ...
    @property
    def state_space(self) -> StateIdentifier:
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
    def __deepcopy__(self, arg0: dict) -> EvaluationParams:
        ...
    def __eq__(self, arg0: typing.Any) -> bool:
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
    def __setstate__(self, arg0: dict) -> None:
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
        rounds over the maze's start poses (episodes per start), >= 1
        """
    @episodes_per_start.setter
    def episodes_per_start(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def index(self) -> int:
        """
        the evaluation's index, part of its noise seed; by convention the learning episodes finished, >= 0
        """
    @index.setter
    def index(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class EvaluationEpisode:
    """
    One greedy evaluation episode (a row of evaluation.csv).
    """
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        ...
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
        states the evaluation copy created
        """
    @property
    def noise_seed(self) -> int:
        """
        the seed of the copy's world generator
        """
    @property
    def outcome(self) -> Outcome:
        """
        Outcome.GOAL, COLLISION or TIMEOUT
        """
    @property
    def start_index(self) -> int:
        """
        which start pose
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
    in turn, params.episodes_per_start rounds, epsilon 0 (lowest index on ties), no Q-update; each
    episode on a fresh copy whose world noise comes from evaluation_seed(run seed, params.index,
    episode). The agent is not changed. RuntimeError mid-episode, ValueError for bad params.
    Returns a list of EvaluationEpisode.
    """
def evaluation_seed(run_seed: typing.SupportsInt | typing.SupportsIndex, index: typing.SupportsInt | typing.SupportsIndex, eval_episode: typing.SupportsInt | typing.SupportsIndex) -> int:
    """
    The noise seed of evaluation episode eval_episode of evaluation index of a run (SplitMix64 mixes of the run seed, a fixed tag, the index and the episode).
    """
def make_state_identifier(params: StateSpaceParams) -> StateIdentifier:
    """
    Build the identifier params.kind names (GtsomStateSpace or GridStateSpace).
    """
def ray_layout(n_rays: typing.SupportsInt | typing.SupportsIndex, fov: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float]:
    """
    (angle_min, angle_increment) of the rays of a sensor, radians.
    """
DEFAULT_GOAL_RADIUS: float = 0.3
DEFAULT_ROBOT_RADIUS: float = 0.15
NO_STATE: int = -1
__version__: str = '0.1.0'
