#pragma once
// grid_mapper/impl.hpp: GridMapper's private state (the pimpl) and the helpers its files
// share. Only the files of cpp/src/grid_mapper/ include it: they are the only translation
// units that include MRPT headers.
//
// Two MRPT behaviours, measured on this platform (docs/notes.md §9.4), shape the grid code:
//  - COccupancyGridMap2D spaces a scan's rays aperture/n apart while every other MRPT class
//    uses aperture/(n-1): the grid gets its own copy of each scan with a widened aperture and
//    a shifted sensor yaw, so that its rays land where the sensor's did (fill_scan).
//  - The grid's default maxDistanceInsertion (15 m) lets a no-echo ray clear cells through
//    walls: it is set to the sensor's range.
//
// Files: params.cpp (parameters, names, plain-data checks), grid.cpp (the grid, scans, the
// odometry motion model), scan_to_map.cpp, icp_slam.cpp, mcl.cpp (one per localization mode
// with state), mapper.cpp (GridMapper's steps), metrics_export.cpp (accuracy, counts, ROS
// export), checkpoint.cpp (save/load; what is stored and why: grid_mapper.hpp, Checkpoints).
#include <mrpt/bayes/CParticleFilter.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/slam/CICP.h>
#include <mrpt/slam/CMonteCarloLocalization2D.h>

#include <cstdint>
#include <istream>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <random>
#include <unordered_map>
#include <utility>
#include <vector>

#include "detail/angles.hpp"
#include "detail/binary_io.hpp"
#include "detail/require.hpp"
#include "gtsom_nav/grid_mapper.hpp"

namespace gtsom_nav::grid_mapper {

namespace io = detail::io;
using detail::kPi;
using detail::require;
using detail::wrap_angle;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// What the grid may add beyond the sensor's range when it grows, metres (MRPT resizes
/// with a margin; ICP may also move the pose from the odometry's prediction).
inline constexpr double kGrowthSlack = 2.0;

// ---- poses and the odometry motion model (grid.cpp) ----------------------------------------
Pose2D compose(const Pose2D& p, const Odometry& d);
inline mrpt::poses::CPose2D to_mrpt(const Pose2D& p) { return {p.x, p.y, p.theta}; }
inline Pose2D from_mrpt(const mrpt::poses::CPose2D& p) {
  return {p.x(), p.y(), wrap_angle(p.phi())};
}
bool finite_pose(const Pose2D& p);
/// The covariance of one odometry increment, in the frame of the previous pose, from the
/// rot1-trans-rot2 decomposition of the standard odometry motion model.
Eigen::Matrix3d increment_covariance(const Odometry& d, const GridMapperParams& n);

/// Sets `icp` from the mapper's ICP parameters, quiet, every scan point used (16 rays: every
/// point counts). Both scan-matching modes (scan_to_map, icp_slam) match with it.
void set_icp_options(mrpt::slam::CICP& icp, const GridMapperParams& params);
/// Covariance of p (+) d given cov(p) (world frame) and cov(d) (frame of p).
Eigen::Matrix3d propagate(const Pose2D& p, const Odometry& d, const Eigen::Matrix3d& cov_p,
                          const Eigen::Matrix3d& cov_d);

// ---- checkpoint pieces shared by the modes (checkpoint.cpp) -------------------------------
void write_points(std::ostream& os, const mrpt::maps::CPointsMap& m);
void read_points(std::istream& is, mrpt::maps::CPointsMap& m, const char* what);
void write_tpose(std::ostream& os, const mrpt::math::TPose2D& p);
mrpt::math::TPose2D read_tpose(std::istream& is, const char* what);

/// An occupancy grid whose exact state can be written and restored: the protected cells,
/// size and float bounds, set directly rather than through setSize (which re-rounds bounds).
/// Behaves as COccupancyGridMap2D in every other respect.
class Grid : public mrpt::maps::COccupancyGridMap2D {
 public:
  using COccupancyGridMap2D::COccupancyGridMap2D;
  void save_state(std::ostream& os) const;
  void load_state(std::istream& is, const char* what);
};

/// scan_to_map's reference: a points map (MRPT's CSimplePointsMap, what CICP matches against)
/// that finds each scan point's nearest reference point through a grid of buckets instead of
/// MRPT's k-d tree. MRPT rebuilds its tree over every point whenever a point is added, which
/// the reference does at almost every step: on a building that rebuild and the tree's search
/// were nine tenths of a step. Here a point enters its bucket in O(1), and a query visits the
/// buckets within its correspondence distance, nearest rings first. The answer is the same
/// nearest point (exact ties may pick another of the equals, and a point within float rounding
/// of the correspondence distance may fall on the other side of it), so CICP's iterations,
/// goodness and covariance are MRPT's own: the golden runs did not change.
/// Add points with add() or after clear()/load only through reindex(): the buckets must hold
/// every point.
class ReferencePoints : public mrpt::maps::CSimplePointsMap {
 public:
  /// `bucket` is the side of a bucket, metres (> 0).
  void set_bucket_size(double bucket);
  /// Adds a point to its bucket's list of recent points.
  void add(float x, float y);
  void reset();
  /// Rebuilds the buckets from the points, packed (after a checkpoint's points were read).
  void reindex();
  /// Packs every point (scan_to_map's periodic rebuild, reindex): each bucket's points then lie
  /// together in memory, the buckets row by row, so a query reads a few short runs instead of
  /// following a list through points scattered over the whole map. Points added later go to
  /// their bucket's recent list until the next pack. The answers do not depend on the layout
  /// (ties go to the smaller index).
  void pack();
  void determineMatching2D(const mrpt::maps::CMetricMap* other,
                           const mrpt::poses::CPose2D& other_pose,
                           mrpt::tfest::TMatchingPairList& correspondences,
                           const mrpt::maps::TMatchingParams& params,
                           mrpt::maps::TMatchingExtraResults& extra) const override;

 private:
  void index_point(std::uint32_t i);
  void grow_to(float x, float y);
  /// The nearest point to (qx, qy) closer than `limit` metres: its index and float squared
  /// distance; -1 when none.
  std::int64_t nearest(float qx, float qy, double limit, float& d2) const;

  double bucket_ = 0.2;
  double ox_ = 0.0, oy_ = 0.0;  // lower-left corner of bucket (0, 0), metres
  int nx_ = 0, ny_ = 0;
  std::vector<std::int32_t> head_;  // per bucket: the last recent point entered, or -1
  std::vector<std::int32_t> next_;  // per point: the previous point of its bucket, or -1
  // The packed points (reindex): bucket b's are packed_[start_[b] .. start_[b + 1]); empty
  // (start_ empty) until the first reindex and after a reset or a growth of the buckets.
  struct Packed {
    float x, y;
    std::int32_t index;  // in the points map
  };
  std::vector<std::int32_t> start_;
  std::vector<Packed> packed_;
  // The bounding box of the points as MRPT's boundingBox() computes it (maxima start at the
  // smallest positive float, minima at the largest), kept as points enter.
  float min_x_ = 0, max_x_ = 0, min_y_ = 0, max_y_ = 0;
  mutable std::vector<float> local_x_, local_y_;  // the scan at the pose: scratch space
};

/// scan_to_map's cell key (GridMapper::Impl::cell_key) -> index into its cell_hits, by tiles
/// of 8 x 8 cells: a tile is a hash lookup, the cell within it an array index, and the echoes
/// of one scan fall in a few tiles along the walls (consecutive rays hit neighbouring cells),
/// so a step reads a few tiles instead of a hash node per echo scattered over the whole map.
/// Any int64 key works (a key's two 32-bit halves are the tile's and the cell's coordinates).
class CellTable {
 public:
  /// The index stored for `key`, storing `fresh` first when there is none; second: whether
  /// it was stored now.
  std::pair<std::size_t, bool> find_or_insert(std::int64_t key, std::size_t fresh);
  void clear();

 private:
  static constexpr int kBits = 3;                             // 8 x 8 cells a tile
  std::unordered_map<std::uint64_t, std::uint32_t> tile_of_;  // tile key -> tile number
  std::vector<std::int32_t> slots_;  // tile t's cells: slots_[t * 64 ..], index or -1
  std::uint64_t last_key_ = 0;       // the tile of the previous call (a cache of one)
  std::int64_t last_tile_ = -1;
};

/// MRPT's particle filter draws from the process-wide generator. Each mapper reseeds it from
/// its own generator before every filter call, under this lock, so two mappers never see
/// each other's draws (the results depend only on each mapper's own seed and inputs).
std::mutex& mrpt_global_random_mutex();

/// icp_slam: ICP-SLAM in the manner of MRPT's CMetricMapBuilderICP, built from MRPT's public
/// API (CICP and a CSimplePointsMap of raw scan points) with every piece of state owned here,
/// so that a checkpoint stores it exactly and no MRPT private member is touched.
///
/// Per scan: the pose predicted from the last accepted match and the odometry since then is
/// matched by ICP against the points map, unless the robot moved less than the localization
/// and insertion distances since the last ICP (and some odometry arrived since); a match is
/// accepted when its goodness exceeds icp_min_goodness. The scan's points enter the map
/// (fused with close existing points) when the robot moved icp_insertion_lin_distance or
/// turned icp_insertion_ang_distance since the last insertion and the match (if one was
/// tried) was accepted, and always while the map is empty. The pose bookkeeping is that of
/// MRPT's CRobot2DPoseEstimator without velocities: the estimate is the last accepted pose
/// composed with the odometry travelled since it (absolute odometry readings, differenced).
struct IcpSlam {
  /// A displacement counter: distance and turn from the pose of the last reset.
  struct Dist {
    double lin = 0.0, ang = 0.0;
    mrpt::math::TPose2D last_update{0, 0, 0};
    void update_distances(const mrpt::poses::CPose2D& p);  // distance from last_update
    void update_pose(const mrpt::poses::CPose2D& p);       // restart from p
  };

  mrpt::maps::CSimplePointsMap points;  ///< the map: raw scan points, fused on insertion
  mrpt::slam::CICP icp;
  // Pose bookkeeping (absolute odometry as integrated here; the last accepted pose and the
  // odometry reading at that time; the clock ticks of both).
  mrpt::poses::CPose2D odometry;
  bool has_odometry = false, has_localization = false;
  std::int64_t odometry_tick = 0, localization_tick = 0;
  mrpt::poses::CPose2D last_localization, localization_odometry;
  Eigen::Matrix3d match_cov = Eigen::Matrix3d::Zero();  ///< covariance of the last match
  Dist since_icp;
  bool has_insertion = false;  ///< a scan was inserted (the insertion counter exists)
  Dist since_insertion;
  bool odometry_since_icp = false;

  void configure(const GridMapperParams& params);
  /// The current estimate: last localization (+) (odometry since it); (0, 0, 0) before any
  /// input (returns false then).
  bool latest_pose(mrpt::poses::CPose2D& out) const;
  /// A new absolute odometry reading at clock tick `tick`.
  void feed_odometry(const mrpt::poses::CPose2D& reading, std::int64_t tick);
  /// A scan (MRPT's convention, filled by fill_scan) at clock tick `tick`; returns whether a
  /// match was accepted.
  bool process_scan(const mrpt::obs::CObservation2DRangeScan& scan, std::int64_t tick,
                    const GridMapperParams& params);
  void save(std::ostream& os) const;
  void load(std::istream& is);
};

}  // namespace gtsom_nav::grid_mapper

namespace gtsom_nav {

struct GridMapper::Impl {
  using Grid = grid_mapper::Grid;

  GridMapperParams params;
  std::mt19937_64 rng;  // this mapper's own randomness (MCL)

  Grid grid;

  // Scan geometry, fixed by the first scan.
  bool have_geometry = false;
  std::size_t n_rays = 0;
  double angle_min = 0.0, angle_increment = 0.0, range_max = 0.0;
  bool reversed = false;  // angle_increment < 0: rays are stored in increasing angle order
  mrpt::obs::CObservation2DRangeScan grid_scan;  // reused: the grid copies what it needs

  bool started = false;
  Pose2D estimate;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  std::size_t total_steps = 0;

  // Episode statistics.
  std::vector<MapperEpisodeRecord> episodes;
  double sum_sq_error = 0.0;

  std::int64_t tick = 0;  // synthetic clock, strictly increasing per odometry reading

  // IcpSlam.
  std::unique_ptr<grid_mapper::IcpSlam> icp;

  // ScanToMap: the occupied cells of `grid` as points, keyed by global cell coordinates.
  grid_mapper::ReferencePoints reference;
  struct CellHits {
    std::int64_t key = 0;       // cell_key() of the cell
    double sx = 0.0, sy = 0.0;  // sum of echo positions in the cell, metres
    std::uint64_t n = 0;
    bool in_reference = false;
  };
  // In insertion order: the rebuild walks them in an order that a checkpoint can restore.
  std::vector<CellHits> cell_hits;
  grid_mapper::CellTable cell_index;  // key -> index in cell_hits
  mrpt::maps::CSimplePointsMap scan_points;
  mrpt::slam::CICP matcher;
  std::size_t steps_since_rebuild = 0;

  // Mcl.
  std::shared_ptr<Grid> prior;
  std::unique_ptr<mrpt::slam::CMonteCarloLocalization2D> mcl;
  mrpt::bayes::CParticleFilter pf;

  Impl(GridMapperParams p, std::uint64_t seed) : params(std::move(p)), rng(seed) {}

  mrpt::Clock::time_point time_of(std::int64_t t) const;
  mrpt::Clock::time_point next_time();

  // grid.cpp
  void configure_grid(const Pose2D& centre);
  /// Refuses a scan that is malformed or whose geometry differs from the first one's.
  /// Changes nothing: adopt_geometry() takes the first scan's geometry once every check of
  /// the call has passed.
  void check_scan(const RangeScan& s) const;
  void adopt_geometry(const RangeScan& s);
  /// Refuses (std::invalid_argument, `who` and `cause` in the message) a pose whose sensor
  /// range (metres) would grow the grid beyond params.max_map_size, or whose coordinates
  /// pass kMaxCoordinate; `fresh` when the grid is about to be allocated around `p`.
  /// Changes nothing.
  void check_reach(const Pose2D& p, double sensor_range, bool fresh, const char* who,
                   const char* cause) const;
  /// The range of the scans this mapper takes (the first scan's), or of `s` before any.
  double sensor_range(const RangeScan* s) const {
    return have_geometry ? range_max : (s != nullptr ? s->range_max : 0.0);
  }
  void fill_scan(const RangeScan& s, mrpt::obs::CObservation2DRangeScan& o, bool grid_fix) const;
  /// Ray i of `s` is a return (s.valid) with an echo within range (0 < r < range_max).
  bool ray_is_echo(const RangeScan& s, std::size_t i) const;
  /// Some ray of `s` is flagged a no return (s.valid[i] == 0).
  static bool has_no_return(const RangeScan& s);
  /// The echo of ray i of `s` (which must be ray_is_echo) in the robot frame, metres.
  Eigen::Vector2d echo_in_robot(const RangeScan& s, std::size_t i) const;
  void insert_into_grid(const RangeScan& s, const Pose2D& at);
  const mrpt::maps::COccupancyGridMap2D& current_map() const;

  // scan_to_map.cpp
  void configure_scan_to_map();
  std::int64_t cell_key(int cx, int cy) const;
  bool cell_occupied(int cx, int cy) const;
  CellHits& hits_of(std::int64_t key);
  void update_reference(const RangeScan& s, const Pose2D& at);
  bool scan_to_map_step(const RangeScan& s, Pose2D& pose, const Eigen::Matrix3d& predicted_cov,
                        Eigen::Matrix3d& match_cov);

  // icp_slam.cpp
  void configure_icp();
  std::pair<Pose2D, bool> icp_step(const RangeScan& s, const Odometry& d);
  void icp_scan_at_known_pose(const RangeScan& s);
  void icp_teleport(const Pose2D& target);

  // mcl.cpp
  void configure_mcl(const OccupancyGrid& map);
  void configure_mcl_filter();
  void reseed_mrpt_random();
  void mcl_reset(const Pose2D& s);
  Pose2D mcl_step(const RangeScan& s, const Odometry& d, Eigen::Matrix3d& out_cov);

  // mapper.cpp
  void finish_step(const Pose2D* true_pose, MapperUpdate& u);
};

}  // namespace gtsom_nav
