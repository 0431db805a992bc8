#pragma once
/// \file grid_mapper.hpp
/// The grid-map level of docs/design.md §1 and §4: an occupancy grid built online from range
/// scans, and the robot's self-localization that the state identifier trusts.
///
/// The implementation runs on MRPT 2.5 (COccupancyGridMap2D, CICP, CSimplePointsMap,
/// CMonteCarloLocalization2D). No MRPT header is included here: the mapper is a pimpl, so
/// only cpp/src/grid_mapper/ pays their compile cost and users need no MRPT include paths.
///
/// Frames and units: SI (metres, radians); every pose is in the world (map) frame, the frame
/// of the maze's walls and start poses.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "gtsom_nav/types.hpp"

namespace gtsom_nav {

/// How the mapper estimates the robot's pose, i.e. at which pose each scan enters the grid.
enum class LocalizationMode : std::uint8_t {
  /// ICP-SLAM as in MRPT's CMetricMapBuilderICP (built here on CICP): each scan is matched by
  /// ICP against a points map of the raw scan points. With 16 rays that map is too sparse: in
  /// the cross maze it did no better than odometry (tools/bench/bench_mapper), hence not the
  /// default.
  icp_slam,
  /// Scan-to-map ICP (MRPT's CICP): each scan is matched, from the odometry prediction,
  /// against a dense points map made of the occupied cells of this mapper's own grid. Dense
  /// wall points make point-to-point ICP behave like point-to-line matching, which sparse
  /// 16-ray scans (what CMetricMapBuilderICP matches against) cannot. The default.
  scan_to_map,
  /// Dead reckoning: odometry increments composed, nothing corrects the drift. The honest
  /// baseline every other mode must beat.
  odometry,
  /// The simulator's true pose, given to update(). For ablations and for building reference
  /// maps only: a real robot has no such input.
  ground_truth,
  /// MRPT's particle filter (CMonteCarloLocalization2D) on a map saved by an earlier run
  /// (GridMapper's prior_map). The prior map is kept as is: no scan is inserted.
  mcl,
};

/// The snake_case name of a mode: "icp_slam", "scan_to_map", "odometry", "ground_truth",
/// "mcl".
std::string to_string(LocalizationMode mode);

/// Parses a mode name (as written by to_string). Throws std::invalid_argument naming the
/// unknown value and the accepted ones.
LocalizationMode localization_mode_from_string(const std::string& name);

/// Parameters of a GridMapper: one flat struct of plain values with defaults (so that every
/// field can be set from a config file), validated by validate(). Field prefixes group them:
/// icp_ (the icp_slam and scan_to_map matchers), odom_ (the odometry noise model), mcl_.
struct GridMapperParams {
  LocalizationMode mode = LocalizationMode::scan_to_map;  ///< how poses are estimated
  double resolution = 0.05;                               ///< grid cell size, metres (> 0)
  /// Half-size of the grid allocated at construction, metres, centred on the first start
  /// pose. The grid grows by itself when scans reach beyond it.
  double initial_half_extent = 5.0;
  /// Largest width and height the grid may grow to, metres: a bound on memory (at
  /// resolution 0.05 m, 400 m is 8000 x 8000 one-byte cells, 64 MB). A start pose or an
  /// odometry increment that would put the robot's sensor range beyond it is refused
  /// (std::invalid_argument naming the pose and this field). At least 2 initial_half_extent
  /// and at most 40000 cells of resolution.
  double max_map_size = 400.0;
  /// Probability written into a cell by one hit (MRPT's maxOccupancyUpdateCertainty), in
  /// (0.5, 1). A free pass moves the cell by the same log-odds amount toward 0.
  double hit_probability = 0.65;

  // ---- ICP (defaults measured with 16 rays in 1 m corridors, tools/bench/bench_mapper) ----
  /// A match is accepted when more than this fraction of the scan's points found a
  /// correspondence (MRPT's default 0.40 accepted bad matches with 16 rays). In [0, 1].
  double icp_min_goodness = 0.5;
  /// Maximum ICP iterations per match (>= 1).
  unsigned int icp_max_iterations = 40;
  /// ICP pairs one scan point in this many (MRPT's corresponding_points_decimation; the
  /// offset turns at each shrinking of the thresholds, so every point takes part over a
  /// match), in [1, 64]. A match's cost is proportional to the points paired: 1 suits the
  /// simulator's 16 rays; a scanner of one ray per degree needs far fewer (MRPT's own
  /// icp-slam_demo_classic.ini pairs one point in 5 of its 361).
  unsigned int icp_decimation = 1;
  /// Initial correspondence distance, metres; shrunk by icp_alpha down to
  /// icp_smallest_threshold_dist as ICP converges. MRPT's default 0.75 m let scan points in
  /// unmapped parts of a corridor pair with the mapped end of it and drag the pose along.
  double icp_threshold_dist = 0.2;
  /// Initial correspondence angular distance, radians (MRPT's default).
  double icp_threshold_ang = 0.15 * 3.141592653589793 / 180.0;
  /// Factor in (0, 1) by which the thresholds shrink when ICP has converged at one level.
  double icp_alpha = 0.5;
  /// Smallest correspondence distance, metres: the final match precision.
  double icp_smallest_threshold_dist = 0.05;
  /// scan_to_map: a match is refused when it moves the pose further from the odometry
  /// prediction than this many standard deviations of the predicted uncertainty plus the
  /// floors below. Guards against ICP sliding into a similar-looking place (the cross maze
  /// is 4-way symmetric) and widens by itself while matches fail.
  double icp_gate_sigmas = 3.0;
  /// ... plus this, metres.
  double icp_gate_floor_xy = 0.1;
  /// ... plus this, radians.
  double icp_gate_floor_theta = 0.1;
  /// icp_slam: scan-to-map ICP runs once the robot has moved this far since the last ICP,
  /// metres...
  double icp_localization_lin_distance = 0.05;
  /// ... or turned this much, radians.
  double icp_localization_ang_distance = 0.1;
  /// icp_slam: a scan enters the builder's points map once the robot has moved this far
  /// since the last insertion, metres...
  double icp_insertion_lin_distance = 0.5;
  /// ... or turned this much, radians.
  double icp_insertion_ang_distance = 0.5;
  /// icp_slam: new map points closer than this to an existing point are fused with it,
  /// metres. Keeps the builder's points map (and ICP's cost) bounded on revisits.
  double icp_points_fuse_distance = 0.05;
  /// scan_to_map: when the match from the prediction fails, ICP is retried from this many
  /// other headings (+1, -1, +2, -2, ... predicted standard deviations away, at least
  /// 0.02 rad each); the best accepted match wins. 0 disables the retries. <= 16.
  unsigned int icp_heading_retries = 4;
  /// scan_to_map: the points map of occupied cells grows as cells become occupied, and is
  /// rebuilt from the echoes of the cells still occupied every this many steps (>= 1).
  unsigned int icp_reference_rebuild_interval = 100;

  // ---- odometry noise model ----
  // The standard odometry motion model (Thrun, Burgard & Fox, "Probabilistic Robotics",
  // table 5.6), the World's own: an increment is a rotation rot1, a translation trans and a
  // rotation rot2 with variances a1 rot1² + a2 trans², a3 trans² + a4 (rot1² + rot2²),
  // a1 rot2² + a2 trans². Defaults are WorldParams' odom_alpha1..4. Used to propagate the
  // covariance between scan matches and as MCL's motion model.
  double odom_alpha1 = 0.0004;        ///< rotation variance per squared rotation, rad² per rad²
  double odom_alpha2 = 0.0004;        ///< rotation variance per squared translation, rad² per m²
  double odom_alpha3 = 0.0004;        ///< translation variance per squared translation, m² per m²
  double odom_alpha4 = 0.0001;        ///< translation variance per squared rotation, m² per rad²
  double odom_min_std_xy = 0.002;     ///< noise floor on x and y per step, metres (> 0)
  double odom_min_std_theta = 0.002;  ///< noise floor on the heading per step, radians (> 0)

  // ---- Monte Carlo localization (mode mcl) ----
  std::size_t mcl_particles = 300;  ///< particles per filter (fixed sample size), >= 1
  /// Initial spread of the particles around a start pose (the start is known), metres.
  double mcl_init_std_xy = 0.02;
  /// ... and radians.
  double mcl_init_std_theta = 0.02;
  /// Likelihood-field sensor model: standard deviation of a hit around a wall, metres.
  double mcl_sigma_hit = 0.1;

  /// Throws std::invalid_argument naming the first field out of range.
  void validate() const;

  /// The struct's name, for messages ("GridMapperParams.<field> must be ...").
  static constexpr const char* kName = "GridMapperParams";
  /// Calls f(name, &GridMapperParams::field) for every field, in one order: the checkpoint's
  /// layout, validate()'s messages and the Python properties follow it (every field listed: checked
  /// at compile time where the list is used).
  template <class F>
  static constexpr void for_each_field(F&& f) {
    f("mode", &GridMapperParams::mode);
    f("resolution", &GridMapperParams::resolution);
    f("initial_half_extent", &GridMapperParams::initial_half_extent);
    f("max_map_size", &GridMapperParams::max_map_size);
    f("hit_probability", &GridMapperParams::hit_probability);
    f("icp_min_goodness", &GridMapperParams::icp_min_goodness);
    f("icp_max_iterations", &GridMapperParams::icp_max_iterations);
    f("icp_threshold_dist", &GridMapperParams::icp_threshold_dist);
    f("icp_threshold_ang", &GridMapperParams::icp_threshold_ang);
    f("icp_alpha", &GridMapperParams::icp_alpha);
    f("icp_smallest_threshold_dist", &GridMapperParams::icp_smallest_threshold_dist);
    f("icp_gate_sigmas", &GridMapperParams::icp_gate_sigmas);
    f("icp_gate_floor_xy", &GridMapperParams::icp_gate_floor_xy);
    f("icp_gate_floor_theta", &GridMapperParams::icp_gate_floor_theta);
    f("icp_heading_retries", &GridMapperParams::icp_heading_retries);
    f("icp_localization_lin_distance", &GridMapperParams::icp_localization_lin_distance);
    f("icp_localization_ang_distance", &GridMapperParams::icp_localization_ang_distance);
    f("icp_insertion_lin_distance", &GridMapperParams::icp_insertion_lin_distance);
    f("icp_insertion_ang_distance", &GridMapperParams::icp_insertion_ang_distance);
    f("icp_points_fuse_distance", &GridMapperParams::icp_points_fuse_distance);
    f("icp_reference_rebuild_interval", &GridMapperParams::icp_reference_rebuild_interval);
    f("icp_decimation", &GridMapperParams::icp_decimation);
    f("odom_alpha1", &GridMapperParams::odom_alpha1);
    f("odom_alpha2", &GridMapperParams::odom_alpha2);
    f("odom_alpha3", &GridMapperParams::odom_alpha3);
    f("odom_alpha4", &GridMapperParams::odom_alpha4);
    f("odom_min_std_xy", &GridMapperParams::odom_min_std_xy);
    f("odom_min_std_theta", &GridMapperParams::odom_min_std_theta);
    f("mcl_particles", &GridMapperParams::mcl_particles);
    f("mcl_init_std_xy", &GridMapperParams::mcl_init_std_xy);
    f("mcl_init_std_theta", &GridMapperParams::mcl_init_std_theta);
    f("mcl_sigma_hit", &GridMapperParams::mcl_sigma_hit);
  }
};

/// The parameters for a real laser scanner on a real robot (docs/design.md, "Real scans"):
/// the defaults with a real robot's odometry noise (odom_alpha1..4 = 0.01) and the ICP
/// settings of MRPT's own icp-slam_demo_classic.ini for its SICK logs (icp_threshold_dist
/// 0.3 m, icp_alpha 0.8, icp_threshold_ang 5 deg, icp_max_iterations 80, icp_min_goodness
/// 0.4, icp_decimation 5; icp_slam: localization every 0.2 m / 5 deg, insertion every 1.2 m /
/// 45 deg). The
/// defaults' noise model is the simulator's; a real robot's odometry drifts far more (on
/// MRPT's SENA log 9.5 m over a 77 m loop), so scan_to_map's gate refused the corrections it
/// needed, and the defaults' 0.15 deg angular threshold keeps far points (80 m rays) from
/// pairing. Tuned on the SENA log against MRPT's ICP-SLAM; localization_demo.rawlog held out
/// (numbers: docs/design.md, tools/bench/bench_real_mapper.py). The geometry (ray count,
/// aperture, range) comes from the scans. Map bounds: a pose must keep its sensor range plus
/// 2 m inside max_map_size (400 m: with an 80 m scanner, a trajectory spanning up to ~236 m).
GridMapperParams real_scanner_params();

/// What update() returns: the pose estimate after this step.
struct MapperUpdate {
  Pose2D pose;  ///< estimated pose after the step, world frame (theta in (-pi, pi])
  /// Covariance of (x, y, theta) in metres² / m·rad / rad²; meaningful when has_covariance.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  /// False in ground_truth mode (no estimate, hence no uncertainty); true otherwise.
  bool has_covariance = false;
  /// True when a scan match corrected the pose this step: an accepted ICP match (icp_slam),
  /// every filter update (mcl). False for odometry and ground_truth.
  bool corrected = false;
  /// Distance from the estimated to the true position, metres, or NaN without a true pose.
  double position_error = 0.0;
};

/// The mapper's record of one episode (since the last reset_episode()): its trajectory error.
/// The mapper's counterpart of the Agent's EpisodeRecord.
struct MapperEpisodeRecord {
  std::size_t steps = 0;            ///< update() calls in the episode
  std::size_t evaluated_steps = 0;  ///< of which had a true pose
  /// Absolute trajectory error: RMSE of position against the true pose over the evaluated
  /// steps, metres; NaN when none was evaluated.
  double ate = 0.0;
  /// Position error at the episode's last evaluated step, metres; NaN when none.
  double final_position_error = 0.0;
};

/// GridMapper::map_accuracy's default tolerance, metres: 0 means one cell.
inline constexpr double kDefaultMapTolerance = 0.0;

/// Map accuracy against the true walls (see GridMapper::map_accuracy for the rule).
struct MapAccuracy {
  std::size_t observed_cells = 0;    ///< cells whose probability is not 0.5
  std::size_t correct_cells = 0;     ///< of which classified correctly
  std::size_t occupied_cells = 0;    ///< observed cells classified occupied (p > 0.5)
  std::size_t occupied_correct = 0;  ///< of which lie on a wall
  std::size_t free_cells = 0;        ///< observed cells classified free (p < 0.5)
  std::size_t free_correct = 0;      ///< of which no wall crosses
  double accuracy = 0.0;  ///< correct_cells / observed_cells, in [0, 1]; NaN if none observed
};

/// An occupancy grid as plain data. Cell (row r, column c) covers
/// x in [origin_x + c*resolution, origin_x + (c+1)*resolution), likewise y with r:
/// row 0 is the lowest y (the ROS nav_msgs/OccupancyGrid convention, not an image's).
struct OccupancyGrid {
  double resolution = 0.05;  ///< cell size, metres
  double origin_x = 0.0;     ///< x of the lower-left corner of cell (0, 0), metres
  double origin_y = 0.0;     ///< y of the lower-left corner of cell (0, 0), metres
  std::size_t width = 0;     ///< columns (along x)
  std::size_t height = 0;    ///< rows (along y)
  /// Occupancy probability per cell, row-major, height*width values in [0, 1];
  /// exactly 0.5 means never observed.
  std::vector<float> probability;

  /// Throws std::invalid_argument when sizes disagree or a value is outside [0, 1].
  void validate() const;
};

/// Cells of the grid in a disc (GridMapper::count_cells).
struct CellCount {
  std::size_t unknown = 0;  ///< cells never observed (probability exactly 0.5, or off the grid)
  std::size_t total = 0;    ///< cells whose centre lies in the disc
};

/// Distance from the point (x, y) to the segment, metres.
double distance_to_segment(double x, double y, const Segment& wall);

/// Builds an occupancy grid online and localizes the robot in it, one scan at a time.
///
/// Episodes: the robot is put back at a known start pose at each episode (the robot knows
/// where it is placed, as a person carrying it would tell it); reset_episode() tells the
/// mapper, which keeps its map. The first reset_episode() is required before update().
///
/// Each mapper owns all its MRPT objects and its random generator: two mappers share no
/// state. One mapper must not be used from two threads at once.
class GridMapper {
 public:
  /// A mapper with an empty map. `seed` seeds its randomness (used by the mcl mode only; the
  /// others are deterministic). `prior_map` is required by the mcl mode and refused by the
  /// others (so that it is never silently ignored).
  /// Throws std::invalid_argument on bad params or a missing/bad prior map.
  GridMapper(GridMapperParams params, std::uint64_t seed,
             std::optional<OccupancyGrid> prior_map = std::nullopt);
  ~GridMapper();
  GridMapper(GridMapper&&) noexcept;
  GridMapper& operator=(GridMapper&&) noexcept;
  GridMapper(const GridMapper&) = delete;
  GridMapper& operator=(const GridMapper&) = delete;

  /// Starts an episode at the known pose `start` (world frame): the estimate becomes `start`
  /// with zero uncertainty, the map is kept, and the episode's error statistics restart.
  /// `scan`, when given, is the scan taken at `start` (the World's reset() gives one): it
  /// enters the map at the exact start pose, which anchors the map in the world frame (the
  /// first episode's) and re-anchors the robot (later ones). mcl ignores it (its map is fixed).
  /// Throws std::invalid_argument on a non-finite pose or a bad scan (see update()).
  void reset_episode(const Pose2D& start, const RangeScan* scan = nullptr);

  /// One step: the robot moved by `odometry` (robot frame of the previous pose) and then took
  /// `scan`. Returns the new pose estimate, and inserts the scan into the grid at it.
  /// `true_pose`, when given, is the simulator's pose after the move: the ground_truth mode
  /// uses it as the estimate; every mode uses it for the error statistics only.
  /// Throws std::invalid_argument on a bad scan (wrong ray count or geometry against the
  /// first scan, NaN, negative or beyond-range readings), non-finite odometry, a missing
  /// true pose in ground_truth mode, and std::logic_error before the first reset_episode().
  MapperUpdate update(const RangeScan& scan, const Odometry& odometry,
                      const Pose2D* true_pose = nullptr);

  /// The current pose estimate, world frame.
  Pose2D pose() const;
  /// The covariance of the current estimate (see MapperUpdate::covariance).
  Eigen::Matrix3d covariance() const;

  /// Error statistics of every episode so far, the current one last.
  const std::vector<MapperEpisodeRecord>& episode_records() const;

  /// The grid as plain data (a copy).
  OccupancyGrid occupancy_grid() const;

  /// The cells whose centre lies within `radius` metres of (x, y) (world frame), and how many
  /// of them are still unknown; a cell beyond the allocated grid counts as unknown (it was
  /// never observed). Reads only the disc's bounding window of cells, O((radius /
  /// resolution)^2), not the whole map: cheap enough for every step (the Agent's frontier
  /// bonus). Cells are those of the grid's own lattice, which keeps its cells in place when it
  /// grows. Throws std::invalid_argument for a non-finite point or a radius outside
  /// (0, 100] metres.
  CellCount count_cells(double x, double y, double radius) const;

  /// Map accuracy against `walls`. Each observed cell is classified occupied (p > 0.5) or
  /// free (p < 0.5). An occupied cell is correct when a wall passes within `tolerance`
  /// metres of its centre (0 means one cell, `resolution`: a wall that runs along a cell
  /// boundary belongs to either neighbour); a free cell is correct when no wall passes
  /// within half a cell of its centre (the wall does not cross its interior).
  MapAccuracy map_accuracy(const std::vector<Segment>& walls,
                           double tolerance = kDefaultMapTolerance) const;

  /// Writes the grid as a ROS map_server map: `yaml_path` and, beside it, an 8-bit binary
  /// PGM with the same stem. Trinary: occupied (p > 0.5) 0, free (p < 0.5) 254, unknown
  /// 205; YAML negate 0, occupied_thresh 0.65, free_thresh 0.196, origin at the grid's
  /// lower-left corner. `starts` and `goal`, when given, are written as the extra keys
  /// `starts: [[x, y, theta], ...]` and `goal: [x, y]` that Maze.from_ros_map reads (world
  /// frame, metres, radians). Throws std::invalid_argument on non-finite starts or goal and
  /// std::runtime_error when a file cannot be written.
  void save_ros_map(const std::string& yaml_path, const std::vector<Pose2D>& starts = {},
                    const std::optional<std::array<double, 2>>& goal = std::nullopt) const;

  const GridMapperParams& params() const;  ///< the parameters, as validated
  std::size_t steps() const;               ///< update() calls since construction

  /// Writes an exact checkpoint: the tag "GRID_MAPPER", format version 2, then every piece
  /// of state that influences the future (parameters, grid cells, the mode's matcher or
  /// filter state, pose, covariance, episode statistics, counters, the generator's state),
  /// field by field, followed by a checksum. A mapper load()ed from it continues bit for bit
  /// like this one, and two mappers in the same state write the same bytes. See "Checkpoints"
  /// below for what is (and is not) stored. Throws std::runtime_error when the stream fails.
  void save(std::ostream& os) const;

  /// Reads a checkpoint written by save(), consuming exactly its bytes. Throws
  /// std::runtime_error, saying what was wrong, on a foreign tag, a version newer than this
  /// build reads, a truncated stream, a checksum mismatch or inconsistent contents; nothing
  /// half-built escapes.
  static GridMapper load(std::istream& is);

 private:
  struct Impl;
  explicit GridMapper(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// ---- Checkpoints (save/load): what is stored, and the MRPT facts behind it ----------------
//
// Layout: one checkpoint frame (cpp/src/detail/binary_io.hpp): tag "GRID_MAPPER", format
// version 2, the payload's length, the payload, and an FNV-1a 64 checksum of the whole frame
// (so a flipped bit anywhere is refused rather than loaded). load() reads the frame whole
// before it builds anything and consumes exactly its bytes, so checkpoints can be embedded in
// a larger stream (an Agent's). Older versions are refused.
// Sizes after a 2,000-step cross-maze run (9 episodes, default parameters): scan_to_map
// 103 kB, icp_slam 147 kB, odometry 144 kB, ground_truth 73 kB, mcl 119 kB (mostly grid
// cells, one byte each); save and load take about a millisecond.
//
// Every mode: parameters, the generator (std::mt19937_64's text form, exact), the scan
// geometry, pose, covariance, step counter, episode statistics, the synthetic clock of the
// observations' timestamps, and the occupancy grid: MRPT's raw log-odds cells with the exact
// size and float bounds, written back into the protected fields of a COccupancyGridMap2D
// subclass. (MRPT's own archive would do too: its reader rebuilds the bounds through
// setSize, which re-rounds them to the resolution, and 3,000 grids grown by scans
// round-tripped exactly through it here; writing the fields needs no such argument.)
//
// scan_to_map: the reference points map (every point's float x, y, z, in order: the order
// shapes the k-d tree) and the per-cell echo sums with the rebuild counter. The echo sums
// are kept in insertion order: the periodic rebuild walks them, and an unordered_map's
// iteration order would not survive a reload.
//
// icp_slam: the mode is the mapper's own ICP-SLAM (CICP and a points map of raw scan points,
// after MRPT's CMetricMapBuilderICP, on MRPT's public API only), so all its state is the
// mapper's: the points map (the points, in order), the pose bookkeeping (integrated odometry,
// the last accepted pose and the odometry reading at that time, their clock ticks), the last
// match's covariance, the displacement counters since the last ICP and the last insertion, and
// the "odometry since the last ICP" flag. Nothing depends on an MRPT release's private fields.
//
// mcl: the prior map (as the grid above), every particle's pose and log-weight. Its
// likelihood-field cache is not stored: it is filled lazily, cell by cell, from the cells
// alone. MRPT's process-wide generator needs no storing either: the mapper reseeds it from
// its own generator before every use. The filter's other members are options (rebuilt from
// the parameters) or scratch space that the standard-proposal, fixed-sample-size algorithm
// the mapper uses rewrites at every step.

}  // namespace gtsom_nav
