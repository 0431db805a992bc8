#pragma once
/// \file types.hpp
/// The small structs through which the levels of gtsom-nav talk to each other:
/// World -> (Gtsom, GridMapper) -> StateSpace -> QLearner -> action.
/// Units are SI throughout: metres, radians, seconds.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace gtsom_nav {

/// The seed a component's generator gets when none is given (World, QLearner, GridMapper).
inline constexpr std::uint64_t kDefaultSeed = 0;

/// Largest |x| or |y| of any position the library takes (maze walls, starts, goal; poses and
/// odometry-integrated estimates; state-space queries), metres. Box2D and MRPT's occupancy
/// grid compute in single precision: at 1e5 m a float still resolves 8 mm, beyond it the
/// grid's cells stop lining up. Larger values are refused (std::invalid_argument).
inline constexpr double kMaxCoordinate = 1.0e5;

/// A pose in the plane, in the world (map) frame.
struct Pose2D {
  double x = 0.0;      ///< position, metres
  double y = 0.0;      ///< position, metres
  double theta = 0.0;  ///< heading, radians, counter-clockwise from +x, in (-pi, pi]
};

/// An odometry increment as the wheels report it: the motion since the previous
/// reading, expressed in the robot frame of the previous pose (x forward, y left).
struct Odometry {
  double dx = 0.0;      ///< forward displacement, metres
  double dy = 0.0;      ///< leftward displacement, metres
  double dtheta = 0.0;  ///< heading change, radians (counter-clockwise positive)
};

/// One sweep of the range sensors, in the ROS LaserScan convention: ray i points at
/// angle_min + i * angle_increment relative to the sensor's heading (counter-clockwise).
/// A valid ray that hits nothing within range_max reads exactly range_max ("no echo": free
/// space up to range_max, the simulator's convention). A ray whose `valid` flag is 0 is a
/// "no return" (docs/design.md, "Real scans"): neither a wall nor free space.
struct RangeScan {
  std::vector<double> ranges;    ///< one distance per ray, metres, in [0, range_max]
  double angle_min = 0.0;        ///< angle of ray 0 relative to the sensor's heading, radians
  double angle_increment = 0.0;  ///< angle between consecutive rays, radians
  double range_max = 4.0;        ///< sensor range, metres
  /// per ray: 1 = a return, 0 = no return (real scanners: inf, NaN, out of [range_min,
  /// range_max], MRPT's validity flag). Empty = every ray valid. A no return is neither a wall
  /// nor free space: the mapper inserts nothing along that ray and ICP ignores it. An invalid
  /// ray's range is ignored (it must still lie in [0, range_max]).
  std::vector<std::uint8_t> valid;
  /// the sensor on the robot: x forward, y left (metres), theta (radians); default zero (the
  /// simulator's sensors sit at the robot's centre).
  Pose2D sensor_pose;
};

/// A wall (of a Maze; the true walls of GridMapper::map_accuracy): the segment from a to b,
/// metres, world frame. Walls are two-sided (either side blocks).
struct Segment {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  ///< one end, metres
  Eigen::Vector2d b = Eigen::Vector2d::Zero();  ///< the other end, metres
};

/// Stable identifier of a GTSOM unit. Ids are never reused within one network.
using UnitId = std::int64_t;

}  // namespace gtsom_nav
