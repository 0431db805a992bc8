#pragma once
// maze/impl.hpp: the helpers the files of cpp/src/maze/ share. Files: geometry.cpp
// (construction, validation, clearance and the navigability check), builtin.cpp (the built-in
// mazes), parse.cpp (the text and occupancy-grid factories).
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "gtsom_nav/maze.hpp"

namespace gtsom_nav::maze_impl {

inline std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

inline std::string point_str(double x, double y) { return "(" + fmt(x) + ", " + fmt(y) + ")"; }

inline bool finite(double v) { return std::isfinite(v); }

// Outline of the occupied cells of a width x height grid (row 0 on top), merged into maximal
// straight runs, in grid coordinates (cells of side 1, lower-left corner at (0, 0)).
std::vector<Segment> outline(const std::vector<std::uint8_t>& occ, int width, int height);

// Result of the navigability check, so that each factory can word its own message.
struct NavResult {
  enum Kind { Ok, StartBlocked, GoalBlocked, Unreachable } kind = Ok;
  std::size_t start = 0;   // offending start
  double clearance = 0.0;  // its clearance, for StartBlocked
};

/// Whether a robot of `radius` fits at every start of `m` and reaches its goal radius.
NavResult check_nav(const Maze& m, double radius, double goal_radius);

}  // namespace gtsom_nav::maze_impl
