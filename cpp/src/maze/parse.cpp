// The text (ASCII) and occupancy-grid (ROS map_server) factories of Maze.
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
#include "gtsom_nav/maze.hpp"
#include "maze/impl.hpp"

namespace gtsom_nav {

namespace {

using detail::kPi;
using maze_impl::check_nav;
using maze_impl::finite;
using maze_impl::fmt;
using maze_impl::NavResult;
using maze_impl::outline;
using maze_impl::point_str;

double heading_of(int dir) {
  return dir == 0 ? 0.0 : dir == 1 ? kPi / 2 : dir == 2 ? kPi : -kPi / 2;
}

}  // namespace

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
  // Split into lines at LF, CRLF or a lone CR (old Mac files), keeping the 1-based line number
  // of each; a UTF-8 byte-order mark at the start is skipped (as the ROS YAML reader does).
  std::vector<std::string> lines;
  {
    std::size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    std::string cur;
    for (; i < text.size(); ++i) {
      const char ch = text[i];
      if (ch == '\n' || ch == '\r') {
        lines.push_back(cur);
        cur.clear();
        if (ch == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      } else {
        cur.push_back(ch);
      }
    }
    if (!cur.empty()) lines.push_back(cur);
  }
  auto blank = [](const std::string& l) { return l.find_first_not_of(' ') == std::string::npos; };
  std::size_t first = 0, last = lines.size();
  while (first < last && blank(lines[first])) ++first;
  while (last > first && blank(lines[last - 1])) --last;
  if (first == last) throw std::invalid_argument(src + ": empty maze (no line with a cell)");
  std::size_t longest = 0;
  for (std::size_t i = first; i < last; ++i) longest = std::max(longest, lines[i].size());
  // A short text can span a huge grid (one long line, many empty ones): refused before the
  // grid is allocated.
  if (static_cast<double>(longest) * static_cast<double>(last - first) >
      static_cast<double>(kMaxGridCells))
    throw std::invalid_argument(
        src + ": the maze is " + std::to_string(longest) + " x " + std::to_string(last - first) +
        " cells, more than MAX_GRID_CELLS (" + std::to_string(kMaxGridCells) + ")");
  const int height = static_cast<int>(last - first);
  const int width = static_cast<int>(longest);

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
  std::vector<Segment> walls = outline(wall, width, height, src);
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
  if (std::int64_t{width} * height > kMaxGridCells)
    throw std::invalid_argument(src + ": the map is " + std::to_string(width) + " x " +
                                std::to_string(height) + " pixels, more than MAX_GRID_CELLS (" +
                                std::to_string(kMaxGridCells) + ")");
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
  std::vector<Segment> walls = outline(occupied, width, height, src);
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
