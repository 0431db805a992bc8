#pragma once
/// \file maze.hpp
/// The geometry of a task (docs/design.md §6): walls as line segments, start poses, and a goal, in
/// metres in the world frame (x right, y up, headings counter-clockwise from +x).
///
/// A Maze is immutable and always valid: every factory validates its input and throws
/// std::invalid_argument with a message naming what was wrong (the file, line and column for
/// text) before anything is returned. Navigability (every start can reach the goal) depends on
/// the robot's size, so factories take a robot radius; World checks again with its own.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "gtsom_nav/types.hpp"

namespace gtsom_nav {

/// Default robot radius, metres (docs/design.md §6). WorldParams::robot_radius starts from it.
inline constexpr double kDefaultRobotRadius = 0.15;
/// The name of a Maze built from its parts when none is given.
inline constexpr const char* kDefaultMazeName = "custom";
/// How Maze::from_occupancy names its map in errors when no source is given.
inline constexpr const char* kDefaultMapSource = "<map>";
/// Default goal recognition radius, metres (docs/design.md §6).
inline constexpr double kDefaultGoalRadius = 0.3;
/// Extra clearance, metres, that a robot needs beyond its radius to stay out of contact: Box2D
/// edges carry a skin of b2_polygonRadius (2 x linear slop = 1 cm) and report a contact as soon
/// as the robot's circle enters it.
inline constexpr double kContactSkin = 0.01;
/// Most cells a grid maze may have: an ASCII maze's lines x longest line (from_ascii) and an
/// occupancy image's pixels (from_occupancy, and the ROS map reader before it decodes the
/// image). 2^24: 4096 x 4096, a map_server map of 200 m at 5 cm. Larger inputs are refused
/// (std::invalid_argument naming the source and this limit) before anything is allocated.
inline constexpr std::int64_t kMaxGridCells = std::int64_t{1} << 24;
/// Default side of an ASCII maze's cell, metres (from_ascii).
inline constexpr double kDefaultCellSize = 1.0;
/// The cross of docs/design.md §6 by default (cross()): corridor width, arm length (centre to the
/// end wall) and the starts' and goal's distance from the centre, metres.
inline constexpr double kDefaultCorridorWidth = 1.0;
inline constexpr double kDefaultArmLength = 4.0;
inline constexpr double kDefaultEndOffset = 3.5;

/// The goal object: reached when the robot's centre comes within `radius` of (x, y).
struct Goal {
  double x = 0.0;                      ///< centre, metres
  double y = 0.0;                      ///< centre, metres
  double radius = kDefaultGoalRadius;  ///< recognition radius, metres (> 0)
};

/// Axis-aligned bounding box of a maze's walls, metres.
struct Bounds {
  double min_x = 0.0;  ///< metres
  double min_y = 0.0;  ///< metres
  double max_x = 0.0;  ///< metres
  double max_y = 0.0;  ///< metres
};

/// Walls, starts and a goal. Cheap to copy (a few vectors).
class Maze {
 public:
  /// Build from explicit geometry. Throws std::invalid_argument when there is no wall, a wall
  /// of zero length or with a non-finite end, no start, a non-finite start or goal, a goal
  /// radius <= 0, a start or goal outside the walls' bounds, a start closer than robot_radius
  /// (plus the contact skin) to a wall, or a goal not reachable from some start by a robot of
  /// that radius. Pass robot_radius = 0 to check only the plain geometry.
  /// \param robot_radius metres, >= 0.
  Maze(std::vector<Segment> walls, std::vector<Pose2D> starts, Goal goal,
       std::string name = kDefaultMazeName, double robot_radius = kDefaultRobotRadius);

  /// A built-in maze by name (see builtin_names()); throws std::invalid_argument for an
  /// unknown name, listing the known ones.
  static Maze builtin(const std::string& name);
  /// Names of the built-in mazes, sorted.
  static std::vector<std::string> builtin_names();

  /// Parse a maze drawn in text, one character per square cell of side cell_size metres:
  ///   `#` wall; `.` or space free; `G` the goal (exactly one, at the cell centre);
  ///   `S` a start facing along its cell's open corridor; `>` `^` `<` `v` a start facing
  ///   east, north, west, south. One or more starts.
  /// Heading of `S`: the direction (east, north, west, south) with the longest straight run of
  /// free cells from the start cell; ties go to the first in that order (counter-clockwise from
  /// east). Frame: the first line is the top row; the grid's lower-left corner is the origin
  /// (0, 0), x grows along a line, y grows upward, so cell (line r, column c) of an H-line grid
  /// has its centre at ((c + 0.5) * cell_size, (H - 1 - r + 0.5) * cell_size). Lines shorter
  /// than the longest are padded with free cells; blank lines before the first and after the
  /// last non-blank line are ignored; a trailing '\r' is dropped. Outside the grid is open (not
  /// walled): draw the border with '#'.
  /// Walls are the outline of the '#' cells, merged into maximal straight segments.
  /// \param source names the text in error messages ("<file>:<line>:<column>: ...").
  /// \param cell_size metres, > 0.  \param goal_radius metres, > 0.  \param robot_radius m.
  static Maze from_ascii(const std::string& text, double cell_size = kDefaultCellSize,
                         const std::string& source = "<text>",
                         double goal_radius = kDefaultGoalRadius,
                         double robot_radius = kDefaultRobotRadius, const std::string& name = "");
  /// from_ascii on the contents of a file; errors name the file. Throws std::invalid_argument
  /// when the file cannot be read.
  static Maze from_ascii_file(const std::string& path, double cell_size = kDefaultCellSize,
                              double goal_radius = kDefaultGoalRadius,
                              double robot_radius = kDefaultRobotRadius);

  /// Build from an occupancy image (the ROS map_server convention): `occupied` has
  /// width * height entries, row 0 is the TOP row of the image; nonzero = wall. Each cell is
  /// resolution metres wide; `origin` is the pose (x, y, yaw) of the lower-left corner of the
  /// image in the world frame. Walls are the outline of the occupied cells, merged into
  /// maximal straight segments; outside the image is open. Starts and goal are in the world
  /// frame and must lie inside the image. \param source names the map in error messages.
  static Maze from_occupancy(const std::vector<std::uint8_t>& occupied, int width, int height,
                             double resolution, const Pose2D& origin, std::vector<Pose2D> starts,
                             Goal goal, const std::string& source = kDefaultMapSource,
                             double robot_radius = kDefaultRobotRadius,
                             const std::string& name = "");

  /// The cross of docs/design.md §6: four corridors of width corridor_width meeting at (0, 0), each
  /// ending in a wall arm_length from the centre; the goal sits end_offset from the centre in
  /// the north arm (+y), and the east, west and south arm ends hold the starts, each facing the
  /// centre. The built-in "cross" is cross(1.0, 4.0, 3.5).
  /// \param corridor_width metres. \param arm_length metres. \param end_offset metres.
  static Maze cross(double corridor_width = kDefaultCorridorWidth,
                    double arm_length = kDefaultArmLength, double end_offset = kDefaultEndOffset);

  /// Every wall segment, metres.
  const std::vector<Segment>& walls() const { return walls_; }
  /// Start poses (metres, radians); an episode begins at one of them.
  const std::vector<Pose2D>& starts() const { return starts_; }
  /// The goal (metres).
  const Goal& goal() const { return goal_; }
  /// Bounding box of the walls, metres.
  const Bounds& bounds() const { return bounds_; }
  /// A short name ("cross", a file name, "custom").
  const std::string& name() const { return name_; }
  /// A 64-bit hash (FNV-1a) of what the robot lives in: every wall, start and the goal,
  /// bit for bit, in order; not the name. Checkpoints identify their maze by it, so a maze
  /// whose goal moved under the same name is told apart.
  std::uint64_t content_hash() const;

  /// Smallest distance, metres, from a point to any wall.
  double clearance(double x, double y) const;

  /// Throws std::invalid_argument unless a robot of this radius (metres, > 0) fits at every
  /// start (clearance >= radius + kContactSkin) and can reach, through free space, a point
  /// within goal_radius (metres, > 0) of the goal from every start. Checked by a flood fill
  /// on a grid of cells no larger than min(radius / 2, 5 cm).
  void check_navigable(double robot_radius, double goal_radius) const;

 private:
  Maze() = default;
  static Maze make_unchecked(std::vector<Segment> walls, std::vector<Pose2D> starts, Goal goal,
                             std::string name);
  void check_geometry(const std::string& source) const;

  std::vector<Segment> walls_;
  std::vector<Pose2D> starts_;
  Goal goal_;
  Bounds bounds_;
  std::string name_;
};

}  // namespace gtsom_nav
