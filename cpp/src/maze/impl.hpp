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

/// The most walls a maze may have. Each wall costs the simulator about 1 KiB (its Box2D edge
/// fixture, broad-phase proxy and ray-cast grid entries; measured with World() on noise maps:
/// 32,398 walls 29 MB, 131,074 walls 127 MB), so 2^18 walls bound a World near 0.26 GB. The
/// largest real map here, faculty (a 100 m building at 5 cm), has 6,486 walls (40 times
/// fewer); a 4096 x 4096 image of noise has 8.4 million, which crashed the simulator.
inline constexpr std::size_t kMaxWalls = std::size_t{1} << 18;

/// The message refusing a maze of more than kMaxWalls walls (`count`: how many it has, or a
/// lower bound when counting stopped at the limit).
std::string too_many_walls(const std::string& source, std::size_t count, bool at_least);

// Outline of the occupied cells of a width x height grid (row 0 on top), merged into maximal
// straight runs, in grid coordinates (cells of side 1, lower-left corner at (0, 0)). More
// than kMaxWalls runs: std::invalid_argument naming `source`, before the rest is built.
std::vector<Segment> outline(const std::vector<std::uint8_t>& occ, int width, int height,
                             const std::string& source);

// Result of the navigability check, so that each factory can word its own message.
struct NavResult {
  enum Kind { Ok, StartBlocked, GoalBlocked, Unreachable } kind = Ok;
  std::size_t start = 0;   // offending start
  double clearance = 0.0;  // its clearance, for StartBlocked
};

/// Whether a robot of `radius` fits at every start of `m` and reaches its goal radius.
NavResult check_nav(const Maze& m, double radius, double goal_radius);

}  // namespace gtsom_nav::maze_impl
