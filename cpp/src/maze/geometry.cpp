// Maze geometry: construction, validation, clearance and the navigability check.
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <utility>

#include "detail/binary_io.hpp"
#include "gtsom_nav/maze.hpp"
#include "maze/impl.hpp"

namespace gtsom_nav {

namespace {

double segment_distance(const Segment& s, double x, double y) {
  const Eigen::Vector2d p(x, y);
  const Eigen::Vector2d d = s.b - s.a;
  const double len2 = d.squaredNorm();
  double t = len2 > 0.0 ? (p - s.a).dot(d) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (s.a + t * d - p).norm();
}

}  // namespace

namespace maze_impl {

std::string too_many_walls(const std::string& source, std::size_t count, bool at_least) {
  return source + ": the maze has " + (at_least ? "more than " : "") + std::to_string(count) +
         " walls, more than the " + std::to_string(kMaxWalls) +
         " a maze may have (each costs the simulator memory; a map of noise, or a scan map "
         "without cleaning, outlines every speck: set unknown_is_wall / free_opening, or "
         "coarsen the image)";
}

std::vector<Segment> outline(const std::vector<std::uint8_t>& occ, int width, int height,
                             const std::string& source) {
  auto at = [&](int row, int col) {
    return row >= 0 && row < height && col >= 0 && col < width &&
           occ[static_cast<std::size_t>(row) * width + col] != 0;
  };
  std::vector<Segment> out;
  auto add = [&](const Segment& s) {
    if (out.size() >= kMaxWalls)
      throw std::invalid_argument(too_many_walls(source, kMaxWalls, true));
    out.push_back(s);
  };
  // Horizontal boundaries: the line above image row j lies at grid y = height - j.
  for (int j = 0; j <= height; ++j) {
    int run = -1;
    for (int c = 0; c <= width; ++c) {
      const bool edge = c < width && at(j - 1, c) != at(j, c);
      if (edge && run < 0) run = c;
      if (!edge && run >= 0) {
        const double y = height - j;
        add({{double(run), y}, {double(c), y}});
        run = -1;
      }
    }
  }
  // Vertical boundaries: the line left of column i lies at grid x = i.
  for (int i = 0; i <= width; ++i) {
    int run = -1;
    for (int r = 0; r <= height; ++r) {
      const bool edge = r < height && at(r, i - 1) != at(r, i);
      if (edge && run < 0) run = r;
      if (!edge && run >= 0) {
        add({{double(i), double(height - run)}, {double(i), double(height - r)}});
        run = -1;
      }
    }
  }
  return out;
}

NavResult check_nav(const Maze& m, double radius, double goal_radius) {
  NavResult res;
  const double need = radius + kContactSkin;
  for (std::size_t i = 0; i < m.starts().size(); ++i) {
    const double c = m.clearance(m.starts()[i].x, m.starts()[i].y);
    if (c < need) return {NavResult::StartBlocked, i, c};
  }
  // Grid over everything that matters, one cell of margin beyond the robot's reach.
  // A goal radius beyond the coordinate range reaches no farther than 2 kMaxCoordinate does
  // (everything lies within kMaxCoordinate): capped, so that the grid's extent stays finite.
  const Goal& g = m.goal();
  const double reach = std::min(goal_radius, 2.0 * kMaxCoordinate);
  double x0 = std::min({m.bounds().min_x, g.x - reach});
  double y0 = std::min({m.bounds().min_y, g.y - reach});
  double x1 = std::max({m.bounds().max_x, g.x + reach});
  double y1 = std::max({m.bounds().max_y, g.y + reach});
  double cell = std::min(radius / 2.0, 0.05);
  if (cell <= 0.0) cell = 0.05;
  x0 -= need + cell;
  y0 -= need + cell;
  x1 += need + cell;
  y1 += need + cell;
  // Keep the grid under ~4 M cells: coarser cells for huge maps.
  const double area = (x1 - x0) * (y1 - y0);
  cell = std::max(cell, std::sqrt(area / 4.0e6));
  const int nx = static_cast<int>(std::ceil((x1 - x0) / cell));
  const int ny = static_cast<int>(std::ceil((y1 - y0) / cell));
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(nx) * ny, 0);
  auto idx = [&](int i, int j) { return static_cast<std::size_t>(j) * nx + i; };
  auto cx = [&](int i) { return x0 + (i + 0.5) * cell; };
  auto cy = [&](int j) { return y0 + (j + 0.5) * cell; };
  for (const Segment& s : m.walls()) {
    const int i0 = std::max(0, int(std::floor((std::min(s.a.x(), s.b.x()) - need - x0) / cell)));
    const int i1 =
        std::min(nx - 1, int(std::ceil((std::max(s.a.x(), s.b.x()) + need - x0) / cell)));
    const int j0 = std::max(0, int(std::floor((std::min(s.a.y(), s.b.y()) - need - y0) / cell)));
    const int j1 =
        std::min(ny - 1, int(std::ceil((std::max(s.a.y(), s.b.y()) + need - y0) / cell)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (!blocked[idx(i, j)] && segment_distance(s, cx(i), cy(j)) < need) blocked[idx(i, j)] = 1;
  }
  // Flood fill from every free cell within the goal radius.
  std::vector<std::uint8_t> seen(blocked.size(), 0);
  std::deque<std::pair<int, int>> queue;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      if (!blocked[idx(i, j)] && std::hypot(cx(i) - g.x, cy(j) - g.y) <= goal_radius) {
        seen[idx(i, j)] = 1;
        queue.emplace_back(i, j);
      }
  if (queue.empty()) return {NavResult::GoalBlocked, 0, 0.0};
  while (!queue.empty()) {
    const auto [i, j] = queue.front();
    queue.pop_front();
    const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int a = i + di[k], b = j + dj[k];
      if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
      if (blocked[idx(a, b)] || seen[idx(a, b)]) continue;
      seen[idx(a, b)] = 1;
      queue.emplace_back(a, b);
    }
  }
  // A start is connected when a free cell of its 3 x 3 neighbourhood was reached (the start
  // itself may sit in a cell whose centre is a little too close to a wall).
  for (std::size_t s = 0; s < m.starts().size(); ++s) {
    const int si = int((m.starts()[s].x - x0) / cell), sj = int((m.starts()[s].y - y0) / cell);
    bool ok = false;
    for (int j = sj - 1; j <= sj + 1 && !ok; ++j)
      for (int i = si - 1; i <= si + 1 && !ok; ++i)
        ok = i >= 0 && j >= 0 && i < nx && j < ny && seen[idx(i, j)];
    if (!ok) return {NavResult::Unreachable, s, 0.0};
  }
  return res;
}

}  // namespace maze_impl

namespace {

using maze_impl::check_nav;
using maze_impl::finite;
using maze_impl::fmt;
using maze_impl::NavResult;
using maze_impl::point_str;

}  // namespace

// ---- construction and validation -------------------------------------------------------

Maze Maze::make_unchecked(std::vector<Segment> walls, std::vector<Pose2D> starts, Goal goal,
                          std::string name) {
  Maze m;
  m.walls_ = std::move(walls);
  m.starts_ = std::move(starts);
  m.goal_ = goal;
  m.name_ = std::move(name);
  if (!m.walls_.empty()) {
    Bounds b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const Segment& s : m.walls_) {
      for (const Eigen::Vector2d& p : {s.a, s.b}) {
        b.min_x = std::min(b.min_x, p.x());
        b.min_y = std::min(b.min_y, p.y());
        b.max_x = std::max(b.max_x, p.x());
        b.max_y = std::max(b.max_y, p.y());
      }
    }
    m.bounds_ = b;
  }
  return m;
}

void Maze::check_geometry(const std::string& source) const {
  const std::string p = source + ": ";
  if (walls_.empty()) throw std::invalid_argument(p + "the maze has no wall");
  if (walls_.size() > maze_impl::kMaxWalls)
    throw std::invalid_argument(maze_impl::too_many_walls(source, walls_.size(), false));
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    const Segment& s = walls_[i];
    if (!(finite(s.a.x()) && finite(s.a.y()) && finite(s.b.x()) && finite(s.b.y())))
      throw std::invalid_argument(p + "wall " + std::to_string(i) + " has a non-finite end");
    if (std::max({std::abs(s.a.x()), std::abs(s.a.y()), std::abs(s.b.x()), std::abs(s.b.y())}) >
        kMaxCoordinate)
      throw std::invalid_argument(p + "wall " + std::to_string(i) + " lies beyond " +
                                  fmt(kMaxCoordinate) +
                                  " m of the origin (Box2D is single "
                                  "precision)");
    if ((s.b - s.a).norm() < 1e-9)
      throw std::invalid_argument(p + "wall " + std::to_string(i) + " has zero length");
  }
  if (starts_.empty()) throw std::invalid_argument(p + "the maze has no start");
  const Bounds& b = bounds_;
  auto inside = [&](double x, double y) {
    return x >= b.min_x && x <= b.max_x && y >= b.min_y && y <= b.max_y;
  };
  for (std::size_t i = 0; i < starts_.size(); ++i) {
    const Pose2D& s = starts_[i];
    if (!(finite(s.x) && finite(s.y) && finite(s.theta)))
      throw std::invalid_argument(p + "start " + std::to_string(i) + " is not finite");
    if (!inside(s.x, s.y))
      throw std::invalid_argument(p + "start " + std::to_string(i) + " at " + point_str(s.x, s.y) +
                                  " is outside the walls' bounds");
  }
  if (!(finite(goal_.x) && finite(goal_.y) && finite(goal_.radius)))
    throw std::invalid_argument(p + "the goal is not finite");
  if (goal_.radius <= 0.0)
    throw std::invalid_argument(p + "goal radius must be > 0, got " + fmt(goal_.radius));
  if (!inside(goal_.x, goal_.y))
    throw std::invalid_argument(p + "goal at " + point_str(goal_.x, goal_.y) +
                                " is outside the walls' bounds");
  // A start already at the goal makes every episode from it end before its first step (a
  // goal_radius of 10 m in an 8 m maze was accepted).
  for (std::size_t i = 0; i < starts_.size(); ++i) {
    const Pose2D& s = starts_[i];
    if (std::hypot(s.x - goal_.x, s.y - goal_.y) <= goal_.radius)
      throw std::invalid_argument(p + "start " + std::to_string(i) + " at " + point_str(s.x, s.y) +
                                  " lies within the goal radius (" + fmt(goal_.radius) +
                                  " m) of the goal at " + point_str(goal_.x, goal_.y) +
                                  ": its episodes would end before they begin");
  }
}

Maze::Maze(std::vector<Segment> walls, std::vector<Pose2D> starts, Goal goal, std::string name,
           double robot_radius) {
  Maze m = make_unchecked(std::move(walls), std::move(starts), goal, std::move(name));
  m.check_geometry("Maze '" + m.name_ + "'");
  if (!(robot_radius >= 0.0 && finite(robot_radius)))
    throw std::invalid_argument("Maze: robot_radius must be finite and >= 0, got " +
                                fmt(robot_radius));
  if (robot_radius > 0.0) m.check_navigable(robot_radius, m.goal_.radius);
  *this = std::move(m);
}

std::uint64_t Maze::content_hash() const {
  std::uint64_t h = detail::io::fnv1a(nullptr, 0);
  auto add = [&h](double v) { h = detail::io::fnv1a(reinterpret_cast<const char*>(&v), 8, h); };
  auto add_count = [&h](std::uint64_t n) {
    h = detail::io::fnv1a(reinterpret_cast<const char*>(&n), 8, h);
  };
  add_count(walls_.size());
  for (const Segment& w : walls_) {
    for (double v : {w.a.x(), w.a.y(), w.b.x(), w.b.y()}) add(v);
  }
  add_count(starts_.size());
  for (const Pose2D& s : starts_) {
    for (double v : {s.x, s.y, s.theta}) add(v);
  }
  for (double v : {goal_.x, goal_.y, goal_.radius}) add(v);
  return h;
}

double Maze::clearance(double x, double y) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : walls_) best = std::min(best, segment_distance(s, x, y));
  return best;
}

void Maze::check_navigable(double robot_radius, double goal_radius) const {
  if (!(robot_radius > 0.0 && finite(robot_radius)))
    throw std::invalid_argument("check_navigable: robot_radius must be finite and > 0, got " +
                                fmt(robot_radius));
  if (!(goal_radius > 0.0 && finite(goal_radius)))
    throw std::invalid_argument("check_navigable: goal_radius must be finite and > 0, got " +
                                fmt(goal_radius));
  const NavResult r = check_nav(*this, robot_radius, goal_radius);
  const std::string p = "Maze '" + name_ + "': ";
  const std::string who = "a robot of radius " + fmt(robot_radius) + " m";
  switch (r.kind) {
    case NavResult::Ok:
      return;
    case NavResult::StartBlocked: {
      const Pose2D& s = starts_[r.start];
      throw std::invalid_argument(p + "start " + std::to_string(r.start) + " at " +
                                  point_str(s.x, s.y) + " is inside a wall or too close to one (" +
                                  fmt(r.clearance) + " m away; " + who + " needs " +
                                  fmt(robot_radius + kContactSkin) + " m)");
    }
    case NavResult::GoalBlocked:
      throw std::invalid_argument(p + "goal at " + point_str(goal_.x, goal_.y) +
                                  " is inside a wall: no room for " + who + " within " +
                                  fmt(goal_radius) + " m of it");
    case NavResult::Unreachable: {
      const Pose2D& s = starts_[r.start];
      throw std::invalid_argument(p + "goal at " + point_str(goal_.x, goal_.y) +
                                  " is unreachable from start " + std::to_string(r.start) + " at " +
                                  point_str(s.x, s.y) + " for " + who);
    }
  }
}

}  // namespace gtsom_nav
