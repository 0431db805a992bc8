// Maze geometry: factories, validation and the navigability check.
#include "gtsom_nav/maze.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <deque>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "detail/angles.hpp"

namespace gtsom_nav {

namespace {

using detail::kPi;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string point_str(double x, double y) { return "(" + fmt(x) + ", " + fmt(y) + ")"; }

bool finite(double v) { return std::isfinite(v); }

double segment_distance(const Segment& s, double x, double y) {
  const Eigen::Vector2d p(x, y);
  const Eigen::Vector2d d = s.b - s.a;
  const double len2 = d.squaredNorm();
  double t = len2 > 0.0 ? (p - s.a).dot(d) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (s.a + t * d - p).norm();
}

std::vector<Segment> polygon_walls(const std::vector<Eigen::Vector2d>& v) {
  std::vector<Segment> walls;
  for (std::size_t i = 0; i < v.size(); ++i) walls.push_back({v[i], v[(i + 1) % v.size()]});
  return walls;
}

// Outline of the occupied cells of a width x height grid (row 0 on top), merged into maximal
// straight runs, in grid coordinates (cells of side 1, lower-left corner at (0, 0)).
std::vector<Segment> outline(const std::vector<std::uint8_t>& occ, int width, int height) {
  auto at = [&](int row, int col) {
    return row >= 0 && row < height && col >= 0 && col < width &&
           occ[static_cast<std::size_t>(row) * width + col] != 0;
  };
  std::vector<Segment> out;
  // Horizontal boundaries: the line above image row j lies at grid y = height - j.
  for (int j = 0; j <= height; ++j) {
    int run = -1;
    for (int c = 0; c <= width; ++c) {
      const bool edge = c < width && at(j - 1, c) != at(j, c);
      if (edge && run < 0) run = c;
      if (!edge && run >= 0) {
        const double y = height - j;
        out.push_back({{double(run), y}, {double(c), y}});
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
        out.push_back({{double(i), double(height - run)}, {double(i), double(height - r)}});
        run = -1;
      }
    }
  }
  return out;
}

// Result of the navigability check, so that each factory can word its own message.
struct NavResult {
  enum Kind { Ok, StartBlocked, GoalBlocked, Unreachable } kind = Ok;
  std::size_t start = 0;   // offending start
  double clearance = 0.0;  // its clearance, for StartBlocked
};

NavResult check_nav(const Maze& m, double radius, double goal_radius) {
  NavResult res;
  const double need = radius + kContactSkin;
  for (std::size_t i = 0; i < m.starts().size(); ++i) {
    const double c = m.clearance(m.starts()[i].x, m.starts()[i].y);
    if (c < need) return {NavResult::StartBlocked, i, c};
  }
  // Grid over everything that matters, one cell of margin beyond the robot's reach.
  const Goal& g = m.goal();
  double x0 = std::min({m.bounds().min_x, g.x - goal_radius});
  double y0 = std::min({m.bounds().min_y, g.y - goal_radius});
  double x1 = std::max({m.bounds().max_x, g.x + goal_radius});
  double y1 = std::max({m.bounds().max_y, g.y + goal_radius});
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

double heading_of(int dir) {
  return dir == 0 ? 0.0 : dir == 1 ? kPi / 2 : dir == 2 ? kPi : -kPi / 2;
}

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

// ---- built-ins ----------------------------------------------------------------------------

namespace {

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

// ---- text mazes -----------------------------------------------------------------------------

Maze Maze::from_ascii(const std::string& text, double cell_size, const std::string& source,
                      double goal_radius, double robot_radius, const std::string& name) {
  const std::string& src = source;
  if (!(cell_size > 0.0 && finite(cell_size)))
    throw std::invalid_argument(src + ": cell_size must be finite and > 0, got " + fmt(cell_size));
  if (!(goal_radius > 0.0 && finite(goal_radius)))
    throw std::invalid_argument(src + ": goal_radius must be finite and > 0, got " +
                                fmt(goal_radius));
  if (!(robot_radius >= 0.0 && finite(robot_radius)))
    throw std::invalid_argument(src + ": robot_radius must be finite and >= 0, got " +
                                fmt(robot_radius));
  // Split into lines, keeping the 1-based line number of each.
  std::vector<std::string> lines;
  {
    std::string cur;
    for (char ch : text) {
      if (ch == '\n') {
        if (!cur.empty() && cur.back() == '\r') cur.pop_back();
        lines.push_back(cur);
        cur.clear();
      } else {
        cur.push_back(ch);
      }
    }
    if (!cur.empty() && cur.back() == '\r') cur.pop_back();
    if (!cur.empty()) lines.push_back(cur);
  }
  auto blank = [](const std::string& l) { return l.find_first_not_of(' ') == std::string::npos; };
  std::size_t first = 0, last = lines.size();
  while (first < last && blank(lines[first])) ++first;
  while (last > first && blank(lines[last - 1])) --last;
  if (first == last) throw std::invalid_argument(src + ": empty maze (no line with a cell)");
  const int height = static_cast<int>(last - first);
  int width = 0;
  for (std::size_t i = first; i < last; ++i) width = std::max(width, int(lines[i].size()));

  auto where = [&](int row, int col) {
    return src + ":" + std::to_string(first + row + 1) + ":" + std::to_string(col + 1);
  };
  auto linecol = [&](int row, int col) {
    return "line " + std::to_string(first + row + 1) + ", column " + std::to_string(col + 1);
  };
  std::vector<std::uint8_t> wall(static_cast<std::size_t>(width) * height, 0);
  struct Cell {
    int row, col, dir;
  };  // dir: 0 E, 1 N, 2 W, 3 S, -1 automatic
  std::vector<Cell> start_cells;
  int goal_row = -1, goal_col = -1;
  bool any_wall = false;
  for (int r = 0; r < height; ++r) {
    const std::string& l = lines[first + r];
    for (int c = 0; c < int(l.size()); ++c) {
      const char ch = l[c];
      switch (ch) {
        case '#':
          wall[std::size_t(r) * width + c] = 1;
          any_wall = true;
          break;
        case '.':
        case ' ':
          break;
        case 'S':
          start_cells.push_back({r, c, -1});
          break;
        case '>':
          start_cells.push_back({r, c, 0});
          break;
        case '^':
          start_cells.push_back({r, c, 1});
          break;
        case '<':
          start_cells.push_back({r, c, 2});
          break;
        case 'v':
          start_cells.push_back({r, c, 3});
          break;
        case 'G':
          if (goal_row >= 0)
            throw std::invalid_argument(where(r, c) + ": a second goal 'G' (the first is at " +
                                        linecol(goal_row, goal_col) + "); exactly one is allowed");
          goal_row = r;
          goal_col = c;
          break;
        default: {
          std::ostringstream s;
          if (std::isprint(static_cast<unsigned char>(ch)))
            s << "'" << ch << "'";
          else
            s << "byte 0x" << std::hex << (static_cast<unsigned>(static_cast<unsigned char>(ch)));
          throw std::invalid_argument(where(r, c) + ": unknown character " + s.str() +
                                      " (expected '#', '.', ' ', 'S', '>', '^', '<', 'v' or 'G')");
        }
      }
    }
  }
  if (!any_wall) throw std::invalid_argument(src + ": no wall ('#') in the maze");
  if (start_cells.empty())
    throw std::invalid_argument(src + ": no start ('S', '>', '^', '<' or 'v') in the maze");
  if (goal_row < 0) throw std::invalid_argument(src + ": no goal ('G') in the maze");

  auto centre = [&](int row, int col) {
    return Eigen::Vector2d((col + 0.5) * cell_size, (height - 1 - row + 0.5) * cell_size);
  };
  auto is_free = [&](int row, int col) {
    return row >= 0 && row < height && col >= 0 && col < width &&
           !wall[std::size_t(row) * width + col];
  };
  std::vector<Pose2D> starts;
  for (const Cell& sc : start_cells) {
    int dir = sc.dir;
    if (dir < 0) {
      // Longest straight free run; ties to the first of E, N, W, S.
      const int dr[4] = {0, -1, 0, 1}, dc[4] = {1, 0, -1, 0};
      int best = -1;
      for (int k = 0; k < 4; ++k) {
        int run = 0;
        while (is_free(sc.row + dr[k] * (run + 1), sc.col + dc[k] * (run + 1))) ++run;
        if (run > best) {
          best = run;
          dir = k;
        }
      }
    }
    const Eigen::Vector2d p = centre(sc.row, sc.col);
    starts.push_back({p.x(), p.y(), heading_of(dir)});
  }
  const Eigen::Vector2d gp = centre(goal_row, goal_col);
  std::vector<Segment> walls = outline(wall, width, height);
  for (Segment& s : walls) {
    s.a *= cell_size;
    s.b *= cell_size;
  }
  Maze m = make_unchecked(std::move(walls), std::move(starts), Goal{gp.x(), gp.y(), goal_radius},
                          name.empty() ? src : name);
  m.check_geometry(src);
  if (robot_radius > 0.0) {
    const NavResult r = check_nav(m, robot_radius, goal_radius);
    const std::string who = "a robot of radius " + fmt(robot_radius) + " m";
    if (r.kind == NavResult::StartBlocked) {
      const Cell& sc = start_cells[r.start];
      throw std::invalid_argument(where(sc.row, sc.col) + ": start does not fit " + who +
                                  " (clearance " + fmt(r.clearance) + " m; cell_size " +
                                  fmt(cell_size) + " m)");
    }
    if (r.kind == NavResult::GoalBlocked)
      throw std::invalid_argument(where(goal_row, goal_col) + ": goal has no room for " + who +
                                  " within " + fmt(goal_radius) + " m");
    if (r.kind == NavResult::Unreachable) {
      const Cell& sc = start_cells[r.start];
      throw std::invalid_argument(where(goal_row, goal_col) +
                                  ": goal is unreachable from the start at " +
                                  linecol(sc.row, sc.col) + " for " + who);
    }
  }
  return m;
}

Maze Maze::from_ascii_file(const std::string& path, double cell_size, double goal_radius,
                           double robot_radius) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the maze file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw std::invalid_argument(path + ": cannot read the maze file");
  std::string stem = path.substr(path.find_last_of("/\\") + 1);
  stem = stem.substr(0, stem.find_last_of('.'));
  return from_ascii(ss.str(), cell_size, path, goal_radius, robot_radius, stem);
}

// ---- occupancy images (ROS map_server) ---------------------------------------------------

Maze Maze::from_occupancy(const std::vector<std::uint8_t>& occupied, int width, int height,
                          double resolution, const Pose2D& origin, std::vector<Pose2D> starts,
                          Goal goal, const std::string& source, double robot_radius,
                          const std::string& name) {
  const std::string& src = source;
  if (width <= 0 || height <= 0)
    throw std::invalid_argument(src + ": image size must be positive, got " +
                                std::to_string(width) + " x " + std::to_string(height));
  if (occupied.size() != static_cast<std::size_t>(width) * height)
    throw std::invalid_argument(src + ": occupancy has " + std::to_string(occupied.size()) +
                                " cells, expected " + std::to_string(width) + " x " +
                                std::to_string(height));
  if (!(resolution > 0.0 && finite(resolution)))
    throw std::invalid_argument(src + ": resolution must be finite and > 0, got " +
                                fmt(resolution));
  if (!(finite(origin.x) && finite(origin.y) && finite(origin.theta)))
    throw std::invalid_argument(src + ": origin must be finite");
  if (!(robot_radius >= 0.0 && finite(robot_radius)))
    throw std::invalid_argument(src + ": robot_radius must be finite and >= 0, got " +
                                fmt(robot_radius));
  if (starts.empty()) throw std::invalid_argument(src + ": no start given");
  const double c = std::cos(origin.theta), s = std::sin(origin.theta);
  auto to_world = [&](const Eigen::Vector2d& g) {
    const Eigen::Vector2d l = g * resolution;
    return Eigen::Vector2d(origin.x + c * l.x() - s * l.y(), origin.y + s * l.x() + c * l.y());
  };
  // World point -> image (row, col), or false when outside the image.
  auto to_cell = [&](double x, double y, int& row, int& col) {
    const double lx = c * (x - origin.x) + s * (y - origin.y);
    const double ly = -s * (x - origin.x) + c * (y - origin.y);
    const double gx = lx / resolution, gy = ly / resolution;
    if (!(gx >= 0.0 && gy >= 0.0 && gx < width && gy < height)) return false;
    col = static_cast<int>(gx);
    row = height - 1 - static_cast<int>(gy);
    return true;
  };
  for (std::size_t i = 0; i < starts.size(); ++i) {
    int row, col;
    const Pose2D& p = starts[i];
    if (!(finite(p.x) && finite(p.y) && finite(p.theta)))
      throw std::invalid_argument(src + ": start " + std::to_string(i) + " is not finite");
    if (!to_cell(p.x, p.y, row, col))
      throw std::invalid_argument(src + ": start " + std::to_string(i) + " at " +
                                  point_str(p.x, p.y) + " is outside the map");
    if (occupied[std::size_t(row) * width + col])
      throw std::invalid_argument(src + ": start " + std::to_string(i) + " at " +
                                  point_str(p.x, p.y) + " is inside a wall (pixel row " +
                                  std::to_string(row) + ", column " + std::to_string(col) + ")");
  }
  {
    int row, col;
    if (!(finite(goal.x) && finite(goal.y)))
      throw std::invalid_argument(src + ": the goal is not finite");
    if (!to_cell(goal.x, goal.y, row, col))
      throw std::invalid_argument(src + ": goal at " + point_str(goal.x, goal.y) +
                                  " is outside the map");
    if (occupied[std::size_t(row) * width + col])
      throw std::invalid_argument(src + ": goal at " + point_str(goal.x, goal.y) +
                                  " is inside a wall (pixel row " + std::to_string(row) +
                                  ", column " + std::to_string(col) + ")");
  }
  std::vector<Segment> walls = outline(occupied, width, height);
  if (walls.empty()) throw std::invalid_argument(src + ": the map has no occupied cell");
  for (Segment& w : walls) {
    w.a = to_world(w.a);
    w.b = to_world(w.b);
  }
  for (const Segment& w : walls)
    if (std::max({std::abs(w.a.x()), std::abs(w.a.y()), std::abs(w.b.x()), std::abs(w.b.y())}) >
        kMaxCoordinate)
      throw std::invalid_argument(src + ": the map reaches beyond " + fmt(kMaxCoordinate) +
                                  " m of the origin (Box2D is single precision)");
  Maze m = make_unchecked(std::move(walls), std::move(starts), goal, name.empty() ? src : name);
  // Starts and goal were checked against the image; the walls' bounds may be smaller than the
  // image (an open border), so the bounds check is not repeated here.
  if (!(goal.radius > 0.0 && finite(goal.radius)))
    throw std::invalid_argument(src + ": goal radius must be > 0, got " + fmt(goal.radius));
  if (robot_radius > 0.0) {
    try {
      m.check_navigable(robot_radius, goal.radius);
    } catch (const std::invalid_argument& e) {
      // Re-word with the map's name first.
      std::string what = e.what();
      const std::string prefix = "Maze '" + m.name_ + "': ";
      if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
      throw std::invalid_argument(src + ": " + what);
    }
  }
  return m;
}

}  // namespace gtsom_nav
