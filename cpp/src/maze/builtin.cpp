// The built-in mazes: the paper's cross and the others Maze::builtin names.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "detail/angles.hpp"
#include "gtsom_nav/maze.hpp"
#include "maze/impl.hpp"

namespace gtsom_nav {

namespace {

using detail::kPi;
using maze_impl::fmt;

std::vector<Segment> polygon_walls(const std::vector<Eigen::Vector2d>& v) {
  std::vector<Segment> walls;
  for (std::size_t i = 0; i < v.size(); ++i) walls.push_back({v[i], v[(i + 1) % v.size()]});
  return walls;
}

// The larger built-in: 13 x 11 cells of 1 m, 1 m corridors with loops, four junctions, four
// dead ends (one holds a start), three starts.
constexpr const char* kLabyrinth = R"(
#############
#G....#.....#
#.###.#.#.###
#...#...#...#
###.#####.#.#
#.#.....#.#.#
#.#.###.#.#.#
#...#S#...#.#
#.###.#####.#
#S....#....S#
#############
)";

}  // namespace

Maze Maze::cross(double corridor_width, double arm_length, double end_offset) {
  if (!(corridor_width > 0.0 && finite(corridor_width)))
    throw std::invalid_argument("cross: corridor_width must be > 0, got " + fmt(corridor_width));
  const double h = corridor_width / 2.0, L = arm_length;
  if (!(L > h && finite(L)))
    throw std::invalid_argument("cross: arm_length must exceed corridor_width / 2, got " + fmt(L));
  if (!(end_offset > 0.0 && end_offset < L))
    throw std::invalid_argument("cross: end_offset must be in (0, arm_length), got " +
                                fmt(end_offset));
  std::vector<Eigen::Vector2d> v = {{-L, h}, {-h, h}, {-h, L}, {h, L},   {h, h},   {L, h},
                                    {L, -h}, {h, -h}, {h, -L}, {-h, -L}, {-h, -h}, {-L, -h}};
  const double d = end_offset;
  // Starts at the east, west and south arm ends, facing the centre; goal in the north arm.
  std::vector<Pose2D> starts = {{d, 0.0, kPi}, {-d, 0.0, 0.0}, {0.0, -d, kPi / 2}};
  return Maze(polygon_walls(v), std::move(starts), Goal{0.0, d, kDefaultGoalRadius}, "cross");
}

std::vector<std::string> Maze::builtin_names() {
  return {"corridor", "cross", "labyrinth", "t_maze"};
}

Maze Maze::builtin(const std::string& name) {
  if (name == "cross") return cross();
  if (name == "t_maze") {
    // Junction at (0, 0); the stem runs south to a wall 4 m away, the bar 4 m east and west.
    const double h = 0.5, L = 4.0;
    std::vector<Eigen::Vector2d> v = {{-L, h}, {L, h},   {L, -h},  {h, -h},
                                      {h, -L}, {-h, -L}, {-h, -h}, {-L, -h}};
    return Maze(polygon_walls(v), {{0.0, -3.5, kPi / 2}}, Goal{-3.5, 0.0, kDefaultGoalRadius},
                "t_maze");
  }
  if (name == "corridor") {
    // 8 m x 1 m, start at the west end facing east, goal at the east end.
    std::vector<Eigen::Vector2d> v = {{0.0, -0.5}, {8.0, -0.5}, {8.0, 0.5}, {0.0, 0.5}};
    return Maze(polygon_walls(v), {{0.5, 0.0, 0.0}}, Goal{7.5, 0.0, kDefaultGoalRadius},
                "corridor");
  }
  if (name == "labyrinth")
    return from_ascii(kLabyrinth, 1.0, "builtin:labyrinth", kDefaultGoalRadius, kDefaultRobotRadius,
                      "labyrinth");
  std::string known;
  for (const std::string& n : builtin_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown built-in maze '" + name + "'; known: " + known);
}

}  // namespace gtsom_nav
