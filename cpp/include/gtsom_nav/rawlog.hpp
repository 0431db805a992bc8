#pragma once
/// \file rawlog.hpp
/// Real laser logs and maps from MRPT's files (docs/design.md, "Real scans"): the scans of a
/// rawlog as plain arrays (the Python reader gtsom_nav.io.rawlog.read_rawlog builds a ScanLog
/// from them), and a simplemap inserted into an occupancy grid.
///
/// No MRPT header is included here: only cpp/src/io/ pays their compile cost.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gtsom_nav/grid_mapper.hpp"
#include "gtsom_nav/types.hpp"

namespace gtsom_nav {

/// The laser scans of an MRPT rawlog, in the ROS LaserScan convention, with the robot's
/// odometry pose at each.
struct RawlogScans {
  /// "actions": sensory frames with CActionCollections between them (odometry integrated
  /// from the CActionRobotMovement2D increments, from (0, 0, 0)); "observations": bare
  /// observations (odometry the pose of the latest CObservationOdometry).
  std::string layout;
  std::string scan_label;               ///< the sensorLabel of the scans kept
  std::vector<std::size_t> entries;     ///< the rawlog entry index of each scan
  std::vector<std::int64_t> stamps_ns;  ///< per scan, nanoseconds since the Unix epoch
  std::size_t n_rays = 0;               ///< rays per scan
  /// scans x rays, row-major, metres, counter-clockwise from angle_min; NaN = no return
  /// (MRPT's validity flag cleared, not finite, negative or beyond range_max).
  std::vector<double> ranges;
  double angle_min = 0.0;        ///< -aperture / 2, radians (float32 value)
  double angle_increment = 0.0;  ///< aperture / (n_rays - 1), radians (float32 value)
  double range_max = 0.0;        ///< the scans' maxRange, metres
  std::vector<double> odometry;  ///< scans x 3, absolute (x, y, theta) in the odometry frame
  Pose2D sensor_pose;            ///< the scans' sensorPose on the robot (x, y, yaw)
};

/// Reads the 2D laser scans (CObservation2DRangeScan) of the rawlog at `path` (plain or
/// gzip) through MRPT's CRawlog, walking its entries by type (a log may start with a sensory
/// frame). `scan_label` selects the scans of one sensor; empty: the only one there is.
/// Throws std::invalid_argument, naming the file and the entry index, on: a file that cannot
/// be opened, is not a rawlog, or is truncated or corrupt (entry index and byte offset); an
/// entry of another kind; no scans (or none with `scan_label`); several scan labels and none
/// chosen; the ray count, aperture, direction, maxRange or sensor pose changing mid-log; a
/// scan without a timestamp or not after the previous one; odometry missing for a stretch
/// (a scan with no odometry entry since the previous scan; in the observations layout also
/// before the first scan), a sensor pose that is not planar.
RawlogScans read_rawlog_scans(const std::string& path, const std::string& scan_label = "");

/// Writes scans as an MRPT rawlog (plain, not gzip) that read_rawlog_scans reads back: in
/// the "actions" layout a sensory frame per scan with a CActionCollection (the odometry
/// increment from the previous scan's pose, as a CActionRobotMovement2D) before every scan
/// but the first; in the "observations" layout a CObservationOdometry (the absolute pose)
/// before each scan. Each scan becomes a CObservation2DRangeScan labelled `label`: aperture
/// |angle_increment| (n - 1), counter-clockwise, maxRange range_max, no returns (valid = 0)
/// flagged invalid, the sensor at sensor_pose turned by the layout's centre angle. Scans may
/// differ in geometry (the reader refuses that). `with_odometry[i] == 0` leaves scan i's
/// odometry entry out (empty: all in). `stamps_ns` and `odometry` hold one per scan. Throws
/// std::invalid_argument on mismatched sizes or an unknown layout, std::runtime_error when the
/// file cannot be written.
void write_rawlog(const std::string& path, const std::string& layout,
                  const std::vector<RangeScan>& scans, const std::vector<std::int64_t>& stamps_ns,
                  const std::vector<Pose2D>& odometry,
                  const std::vector<std::uint8_t>& with_odometry = {},
                  const std::string& label = "LASER");

/// Writes an MRPT simplemap (plain, not gzip): scan i at robot pose poses[i] (a Gaussian pose
/// PDF with zero covariance), each scan a CObservation2DRangeScan as write_rawlog writes it.
/// For tests of the simplemap reader; throws std::invalid_argument on mismatched sizes,
/// std::runtime_error when the file cannot be written.
void write_simplemap(const std::string& path, const std::vector<RangeScan>& scans,
                     const std::vector<Pose2D>& poses);

/// The (pose, scan) pairs of an MRPT simplemap (.simplemap or .simplemap.gz) inserted into an
/// MRPT occupancy grid of `resolution` metres, each scan at its pose (through the grid's
/// aperture/(n-1) spacing work-around, docs/notes.md §9.4), no returns inserting nothing and
/// insertion up to each scan's maxRange. Throws std::invalid_argument naming the file when it
/// cannot be read, holds no scan, or `resolution` is outside [0.01, 1] m, and, before any
/// grid is allocated, naming the pose when the scans' reach would take the map beyond
/// MAX_GRID_CELLS cells or kMaxCoordinate metres.
OccupancyGrid simplemap_to_occupancy_grid(const std::string& path, double resolution = 0.05);

/// One pose per scan, and the time each scan took, seconds (steady clock).
struct TimedTrajectory {
  std::vector<Pose2D> poses;
  std::vector<double> seconds;
};

/// MRPT's own ICP-SLAM (CMetricMapBuilderICP) over the rawlog at `path`, configured from the
/// ini file `ini_path` as MRPT's icp-slam application does (ICP_options from
/// [MappingApplication], ICP_params from [ICP]; e.g. MRPT's icp-slam_demo_classic.ini), fed
/// each (action, sensory frame) pair, or each observation, in the order of the log. Returns
/// the builder's pose estimate after each scan with `scan_label` (as read_rawlog_scans keeps
/// them) and the time the builder took for it. Throws std::invalid_argument naming the file
/// for what read_rawlog_scans refuses and for an ini file that cannot be read.
TimedTrajectory mrpt_icp_slam_trajectory(const std::string& path, const std::string& ini_path,
                                         const std::string& scan_label = "");

/// A scan log replayed through a GridMapper: reset_episode at `start` with scan 0, then one
/// update per later scan with its odometry increment (robot frame of the previous pose, as
/// ScanLog.odometry_increments gives them). `scans` share the geometry; `increments` has one
/// per scan (the first is ignored). Returns the estimate after each scan (scan 0: `start`) and
/// each step's time. Equivalent, bit for bit, to calling GridMapper.update per scan.
TimedTrajectory replay_scans(const GridMapperParams& params, const std::vector<RangeScan>& scans,
                             const std::vector<Odometry>& increments, const Pose2D& start = {});

}  // namespace gtsom_nav
