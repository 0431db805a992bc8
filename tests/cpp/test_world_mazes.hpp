#pragma once
// Large mazes built deterministically from a seed, for the World's tests and bench_world:
// a perfect maze drawn in ASCII (41 m x 41 m, bench_world's) and a building floor from
// an occupancy image with ragged walls (thousands of wall segments, as a map of a real
// building has). Only the generator's raw 64-bit draws are used (no std::*_distribution), so
// the mazes are the same with every standard library.
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "gtsom_nav/maze.hpp"

namespace gtsom_nav::testing {

/// A maze of n x n cells of 1 m by randomized depth-first search, drawn as (2n+1) lines of
/// (2n+1) characters with 1 m cells (so walls and corridors are 1 m wide), plus `loops` extra
/// openings of interior walls; starts in three corners and the centre, the goal in the fourth
/// corner. n = 20 is the 41 m x 41 m maze.
inline Maze ascii_maze(int n, std::uint64_t seed, int loops = 0) {
  std::mt19937_64 rng(seed);
  const int side = 2 * n + 1;
  std::vector<std::string> g(side, std::string(side, '#'));
  std::vector<char> seen(n * n, 0);
  std::vector<std::pair<int, int>> stack = {{0, 0}};
  seen[0] = 1;
  g[1][1] = '.';
  const int dr[4] = {0, 1, 0, -1}, dc[4] = {1, 0, -1, 0};
  while (!stack.empty()) {
    const auto [r, c] = stack.back();
    int options[4], k = 0;
    for (int d = 0; d < 4; ++d) {
      const int rr = r + dr[d], cc = c + dc[d];
      if (rr >= 0 && rr < n && cc >= 0 && cc < n && !seen[rr * n + cc]) options[k++] = d;
    }
    if (k == 0) {
      stack.pop_back();
      continue;
    }
    const int d = options[rng() % k];
    const int rr = r + dr[d], cc = c + dc[d];
    g[2 * r + 1 + dr[d]][2 * c + 1 + dc[d]] = '.';
    g[2 * rr + 1][2 * cc + 1] = '.';
    seen[rr * n + cc] = 1;
    stack.push_back({rr, cc});
  }
  for (int i = 0; i < loops; ++i) {  // knock out interior walls between two cells
    const int r = 1 + int(rng() % (side - 2)), c = 1 + int(rng() % (side - 2));
    if ((r % 2 == 1) != (c % 2 == 1)) g[r][c] = '.';
  }
  g[1][1] = 'S';
  g[1][side - 2] = 'S';
  g[side - 2][1] = 'S';
  g[2 * (n / 2) + 1][2 * (n / 2) + 1] = 'S';
  g[side - 2][side - 2] = 'G';
  std::string text;
  for (const std::string& line : g) text += line + "\n";
  return Maze::from_ascii(text, 1.0, "ascii_maze", kDefaultGoalRadius, kDefaultRobotRadius,
                          "maze" + std::to_string(side));
}

/// A building floor of width_m x height_m metres from an occupancy image of 0.1 m cells:
/// rooms by recursive division (walls 0.2 m thick, one 1 m door in every dividing wall), then
/// ragged walls as a scanned map has them: every free cell next to a wall becomes occupied
/// with probability `rag`. Starts at the centres of the first four rooms, the goal at the
/// centre of the last one.
inline Maze building_map(double width_m, double height_m, std::uint64_t seed, double rag = 0.05) {
  std::mt19937_64 rng(seed);
  const double res = 0.1;
  const int w = int(width_m / res), h = int(height_m / res);
  std::vector<std::uint8_t> occ(std::size_t(w) * h, 0);  // row 0 = top row of the image
  auto at = [&](int x, int y) -> std::uint8_t& { return occ[std::size_t(h - 1 - y) * w + x]; };
  for (int x = 0; x < w; ++x) at(x, 0) = at(x, 1) = at(x, h - 1) = at(x, h - 2) = 1;
  for (int y = 0; y < h; ++y) at(0, y) = at(1, y) = at(w - 1, y) = at(w - 2, y) = 1;
  const int min_room = 35, door = 10;   // cells
  std::vector<std::vector<int>> rooms;  // x0, y0, x1, y1 (free, half-open)
  std::vector<std::vector<int>> todo = {{2, 2, w - 2, h - 2}};
  while (!todo.empty()) {
    const std::vector<int> r = todo.back();
    todo.pop_back();
    const int rw = r[2] - r[0], rh = r[3] - r[1];
    const bool split_x = rw >= rh;
    const int len = split_x ? rw : rh;
    if (len < 2 * min_room + 2) {
      rooms.push_back(r);
      continue;
    }
    const int span0 = split_x ? r[1] : r[0], span1 = split_x ? r[3] : r[2];
    // A dividing wall must butt against wall at both ends, not stand in an earlier door.
    auto closed = [&](int p) {
      for (int k = -1; k <= 2; ++k) {
        const bool a = split_x ? at(p + k, span0 - 1) : at(span0 - 1, p + k);
        const bool b = split_x ? at(p + k, span1) : at(span1, p + k);
        if (!a || !b) return false;
      }
      return true;
    };
    int at_ = -1;
    for (int tries = 0; tries < 100 && at_ < 0; ++tries) {
      const int p =
          (split_x ? r[0] : r[1]) + min_room + int(rng() % std::uint64_t(len - 2 * min_room - 1));
      if (closed(p)) at_ = p;
    }
    if (at_ < 0) {
      rooms.push_back(r);
      continue;
    }
    const int d0 = span0 + int(rng() % std::uint64_t(span1 - span0 - door));
    for (int t = span0; t < span1; ++t) {
      if (t >= d0 && t < d0 + door) continue;
      for (int k = 0; k < 2; ++k) {
        if (split_x)
          at(at_ + k, t) = 1;
        else
          at(t, at_ + k) = 1;
      }
    }
    if (split_x) {
      todo.push_back({r[0], r[1], at_, r[3]});
      todo.push_back({at_ + 2, r[1], r[2], r[3]});
    } else {
      todo.push_back({r[0], r[1], r[2], at_});
      todo.push_back({r[0], at_ + 2, r[2], r[3]});
    }
  }
  const std::vector<std::uint8_t> walls = occ;
  auto wall = [&](int x, int y) { return walls[std::size_t(h - 1 - y) * w + x] != 0; };
  const std::uint64_t threshold = std::uint64_t(rag * 18446744073709551615.0);
  for (int y = 1; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x)
      if (!wall(x, y) && (wall(x - 1, y) || wall(x + 1, y) || wall(x, y - 1) || wall(x, y + 1)) &&
          rng() < threshold)
        at(x, y) = 1;
  auto centre = [&](const std::vector<int>& r) {
    return Pose2D{res * 0.5 * (r[0] + r[2]), res * 0.5 * (r[1] + r[3]), 0.0};
  };
  std::vector<Pose2D> starts;
  for (std::size_t i = 0; i < 4 && i + 1 < rooms.size(); ++i) starts.push_back(centre(rooms[i]));
  const Pose2D g = centre(rooms.back());
  return Maze::from_occupancy(occ, w, h, res, Pose2D{}, starts, Goal{g.x, g.y, kDefaultGoalRadius},
                              "building_map", kDefaultRobotRadius, "building");
}

}  // namespace gtsom_nav::testing
