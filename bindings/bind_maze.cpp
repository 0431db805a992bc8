// Python bindings of the maze geometry (maze.hpp). Maze.from_ros_map lives in Python
// (gtsom_nav.maze_io) and is attached to the class by the package's __init__.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <sstream>

#include "bindings.hpp"
#include "gtsom_nav/maze.hpp"
#include "hints.hpp"
#include "numpy_util.hpp"
#include "params_util.hpp"
#include "walls.hpp"

namespace py = pybind11;

namespace gtsom_nav::bindings {

namespace {

// A Pose2D or (x, y[, theta]).
using PoseHint = hint::Or<hint::Of<Pose2D>, hint::Numbers>;
using PoseLike = Hinted<PoseHint>;
using PosesLike = Hinted<hint::Sequence<PoseHint>>;
// A Goal or (x, y[, radius]).
using GoalHint = hint::Or<hint::Of<Goal>, hint::Numbers>;
using GoalLike = Hinted<GoalHint>;
using WallsLike = Hinted<hint::Or<hint::Sequence<hint::Of<Segment>>, hint::ArrayLike>>;

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// A sequence of numbers of a given length, with an error naming `what`.
std::vector<double> numbers(const py::handle& obj, std::size_t min_len, std::size_t max_len,
                            const std::string& what) {
  if (py::isinstance<py::str>(obj) || !py::isinstance<py::sequence>(obj))
    throw py::type_error(what + ": expected a sequence of numbers, got " +
                         std::string(py::str(py::type::handle_of(obj).attr("__name__"))));
  auto seq = py::reinterpret_borrow<py::sequence>(obj);
  if (seq.size() < min_len || seq.size() > max_len)
    throw py::value_error(what + ": expected " + std::to_string(min_len) +
                          (min_len == max_len ? "" : " to " + std::to_string(max_len)) +
                          " numbers, got " + std::to_string(seq.size()));
  std::vector<double> out;
  for (auto item : seq) {
    try {
      out.push_back(item.cast<double>());
    } catch (const py::cast_error&) {
      throw py::type_error(what + ": " + std::string(py::repr(item)) + " is not a number");
    }
  }
  return out;
}

Pose2D to_pose(const py::handle& obj, const std::string& what) {
  if (py::isinstance<Pose2D>(obj)) return obj.cast<Pose2D>();
  const auto v = numbers(obj, 2, 3, what + " (x, y[, theta])");
  return {v[0], v[1], v.size() > 2 ? v[2] : 0.0};
}

std::vector<Pose2D> to_poses(const py::handle& obj, const std::string& what) {
  if (py::isinstance<py::str>(obj) || !py::isinstance<py::sequence>(obj))
    throw py::type_error(what + ": expected a sequence of poses (x, y, theta)");
  std::vector<Pose2D> out;
  std::size_t i = 0;
  for (auto item : py::reinterpret_borrow<py::sequence>(obj))
    out.push_back(to_pose(item, what + "[" + std::to_string(i++) + "]"));
  return out;
}

Goal to_goal(const py::handle& obj, double default_radius) {
  if (py::isinstance<Goal>(obj)) return obj.cast<Goal>();
  const auto v = numbers(obj, 2, 3, "goal (x, y[, radius])");
  return {v[0], v[1], v.size() > 2 ? v[2] : default_radius};
}

py::array_t<double> walls_array(const Maze& m) {
  py::array_t<double> out({static_cast<py::ssize_t>(m.walls().size()), py::ssize_t(4)});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < m.walls().size(); ++i) {
    const Segment& s = m.walls()[i];
    w(i, 0) = s.a.x();
    w(i, 1) = s.a.y();
    w(i, 2) = s.b.x();
    w(i, 3) = s.b.y();
  }
  return out;
}

Maze from_ascii_any(const PathLike& text_or_path, double cell_size, double goal_radius,
                    double robot_radius, const std::optional<std::string>& name,
                    const std::optional<std::string>& source) {
  py::object os = py::module_::import("os");
  const bool pathlike = py::isinstance(text_or_path, os.attr("PathLike"));
  if (!pathlike && !py::isinstance<py::str>(text_or_path))
    throw py::type_error("from_ascii: expected the maze text (str with newlines) or a path, got " +
                         std::string(py::str(py::type::handle_of(text_or_path).attr("__name__"))));
  const std::string s = py::str(os.attr("fspath")(text_or_path));
  // A given source says the str is the text (read by the caller), newline or not.
  if (pathlike || (!source && s.find('\n') == std::string::npos)) {
    if (!py::bool_(os.attr("path").attr("isfile")(s))) {
      py::object err = py::module_::import("builtins").attr("FileNotFoundError");
      PyErr_SetObject(err.ptr(), py::make_tuple(2,
                                                "maze file not found (a text without a "
                                                "newline is read as a path)",
                                                s)
                                     .ptr());
      throw py::error_already_set();
    }
    Maze m = Maze::from_ascii_file(s, cell_size, goal_radius, robot_radius);
    if (name) return Maze(m.walls(), m.starts(), m.goal(), *name, 0.0);
    return m;
  }
  return Maze::from_ascii(s, cell_size, source ? *source : std::string("<text>"), goal_radius,
                          robot_radius, name ? *name : std::string("ascii"));
}

}  // namespace

void bind_maze(py::module_& m) {
  py::class_<Segment>(m, "Segment", "A wall: the segment from a to b, metres (two-sided).")
      .def(py::init([](const Hinted<hint::Numbers>& a, const Hinted<hint::Numbers>& b) {
             const auto pa = numbers(a, 2, 2, "a (x, y)"), pb = numbers(b, 2, 2, "b (x, y)");
             return Segment{{pa[0], pa[1]}, {pb[0], pb[1]}};
           }),
           py::arg("a"), py::arg("b"))
      .def_property_readonly(
          "a", [](const Segment& s) { return py::make_tuple(s.a.x(), s.a.y()); },
          "one end (x, y), metres")
      .def_property_readonly(
          "b", [](const Segment& s) { return py::make_tuple(s.b.x(), s.b.y()); },
          "the other end (x, y), metres")
      .def_property_readonly(
          "length", [](const Segment& s) { return (s.b - s.a).norm(); }, "metres")
      .def(
          "__eq__", [](const Segment& x, const Segment& y) { return x.a == y.a && x.b == y.b; },
          py::arg("other"))
      .def("__repr__", [](const Segment& s) {
        return "Segment(a=(" + num(s.a.x()) + ", " + num(s.a.y()) + "), b=(" + num(s.b.x()) + ", " +
               num(s.b.y()) + "))";
      });

  py::class_<Goal>(m, "Goal", "The goal: reached when the robot's centre is within radius.")
      .def(py::init([](double x, double y, double radius) { return Goal{x, y, radius}; }),
           py::arg("x") = Goal{}.x, py::arg("y") = Goal{}.y, py::arg("radius") = Goal{}.radius)
      .def_property("x", field_getter(&Goal::x), field_setter(&Goal::x), "metres")
      .def_property("y", field_getter(&Goal::y), field_setter(&Goal::y), "metres")
      .def_property("radius", field_getter(&Goal::radius), field_setter(&Goal::radius),
                    "recognition radius, metres")
      .def("__iter__", [](const Goal& g) { return py::iter(py::make_tuple(g.x, g.y, g.radius)); })
      .def(
          "__eq__",
          [](const Goal& a, const Goal& b) {
            return a.x == b.x && a.y == b.y && a.radius == b.radius;
          },
          py::arg("other"))
      .def("__repr__", [](const Goal& g) {
        return "Goal(x=" + num(g.x) + ", y=" + num(g.y) + ", radius=" + num(g.radius) + ")";
      });

  py::class_<Bounds>(m, "Bounds", "Bounding box of the walls, metres.")
      .def_readonly("min_x", &Bounds::min_x)
      .def_readonly("min_y", &Bounds::min_y)
      .def_readonly("max_x", &Bounds::max_x)
      .def_readonly("max_y", &Bounds::max_y)
      .def("__iter__",
           [](const Bounds& b) {
             return py::iter(py::make_tuple(b.min_x, b.min_y, b.max_x, b.max_y));
           })
      .def("__repr__", [](const Bounds& b) {
        return "Bounds(min_x=" + num(b.min_x) + ", min_y=" + num(b.min_y) +
               ", max_x=" + num(b.max_x) + ", max_y=" + num(b.max_y) + ")";
      });

  m.attr("DEFAULT_ROBOT_RADIUS") = kDefaultRobotRadius;
  m.attr("DEFAULT_GOAL_RADIUS") = kDefaultGoalRadius;
  // The most cells of an ASCII maze or pixels of an occupancy map (kMaxGridCells).
  m.attr("MAX_GRID_CELLS") = kMaxGridCells;

  py::class_<Maze>(m, "Maze", R"doc(
Walls (segments), start poses and a goal, in metres in the world frame (x right, y up,
headings counter-clockwise from +x). Immutable; every factory validates its input and raises
ValueError naming what was wrong (the file, line and column for text, the key for a map file)
before anything is returned. Navigability (each start fits the robot and reaches the goal
through free space) is checked for ``robot_radius``; World checks again for its own.

Factories: ``Maze.builtin(name)``, ``Maze.from_ascii(text_or_path)``,
``Maze.from_ros_map(yaml_path)``, ``Maze.from_occupancy(grid, resolution)``, ``Maze.cross()``.
)doc")
      .def(py::init([](const WallsLike& walls, const PosesLike& starts, const GoalLike& goal,
                       const std::string& name, double robot_radius) {
             return Maze(to_walls(walls), to_poses(starts, "starts"),
                         to_goal(goal, kDefaultGoalRadius), name, robot_radius);
           }),
           py::arg("walls"), py::arg("starts"), py::arg("goal"), py::arg("name") = kDefaultMazeName,
           py::arg("robot_radius") = kDefaultRobotRadius,
           "walls: Segments or an (N, 4) array of x1, y1, x2, y2; starts: Pose2D or (x, y, "
           "theta); goal: Goal or (x, y[, radius]). robot_radius = 0 checks only the geometry.")
      // One list of built-ins for Python: the mazes drawn in C++ and the packaged maze files
      // (gtsom_nav.io.mazes reads those), so that Maze.builtin, load_maze and `gtsom-nav
      // mazes` take the same names.
      .def_static(
          "builtin",
          [](const std::string& name) -> Maze {
            const std::vector<std::string> drawn = Maze::builtin_names();
            if (std::find(drawn.begin(), drawn.end(), name) != drawn.end())
              return Maze::builtin(name);
            const py::module_ mazes = py::module_::import("gtsom_nav.io.mazes");
            if (mazes.attr("PACKAGED_MAZES").contains(py::str(name)))
              return mazes.attr("load_packaged_maze")(name).cast<Maze>();
            std::string known;
            for (const py::handle n : mazes.attr("builtin_names")())
              known += (known.empty() ? "" : ", ") + n.cast<std::string>();
            throw py::value_error("unknown built-in maze '" + name + "'; known: " + known);
          },
          py::arg("name"),
          "A built-in maze by name (``Maze.builtin_names()``): the paper's 'cross', the other "
          "mazes drawn in code and the packaged maze files ('faculty', the suite's ASCII mazes); "
          "the same maze as ``gtsom_nav.load_maze(name)``. ValueError for another name.")
      .def_static(
          "builtin_names",
          []() {
            return py::module_::import("gtsom_nav.io.mazes")
                .attr("builtin_names")()
                .cast<std::vector<std::string>>();
          },
          "Names of every built-in maze, sorted: those drawn in code and the packaged files (as "
          "``gtsom-nav mazes`` lists them).")
      .def_static("_drawn_names", &Maze::builtin_names,
                  "Names of the mazes drawn in C++ (the packaged files excluded), sorted.")
      .def_static("from_ascii", &from_ascii_any, py::arg("text_or_path"),
                  py::arg("cell_size") = kDefaultCellSize,
                  py::arg("goal_radius") = kDefaultGoalRadius,
                  py::arg("robot_radius") = kDefaultRobotRadius, py::arg("name") = py::none(),
                  py::arg("source") = py::none(),
                  R"doc(
A maze drawn in text, one character per square cell of side ``cell_size`` metres:
``#`` wall; ``.`` or space free; ``G`` the goal (exactly one); ``S`` a start facing along its
cell's open corridor; ``>`` ``^`` ``<`` ``v`` a start facing east, north, west, south.

``text_or_path``: a str containing a newline is the text; a str without one, or an
os.PathLike, is a file to read (FileNotFoundError when missing). ``source`` (a file name, for
text the caller has read) names the text in errors and makes any str the text itself.

Frame: the first line is the top row; the grid's lower-left corner is (0, 0); cell (line r,
column c) of an H-line grid has its centre at ((c + 0.5) s, (H - 1 - r + 0.5) s). Heading of
``S``: the direction with the longest straight run of free cells, ties to the first of east,
north, west, south. Short lines are padded with free cells; outside the grid is open. Walls
are the outline of the ``#`` cells merged into maximal straight segments. Errors (ValueError)
name ``<file>:<line>:<column>``.
)doc")
      .def_static(
          "from_occupancy",
          [](const ArrayLike& grid, double resolution, const PoseLike& origin,
             const PosesLike& starts, const GoalLike& goal, const std::string& source,
             double robot_radius, const std::optional<std::string>& name) {
            py::array arr = py::array::ensure(grid);
            if (!arr) throw py::type_error("grid: expected a 2-D array");
            if (arr.ndim() != 2)
              throw py::value_error("grid: expected a 2-D array (rows, columns), got " +
                                    std::to_string(arr.ndim()) + "-D");
            auto b = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(
                py::array(arr.attr("astype")("bool")));
            const int h = static_cast<int>(b.shape(0)), w = static_cast<int>(b.shape(1));
            std::vector<std::uint8_t> occ(b.data(), b.data() + b.size());
            return Maze::from_occupancy(
                occ, w, h, resolution, to_pose(origin, "origin"), to_poses(starts, "starts"),
                to_goal(goal, kDefaultGoalRadius), source, robot_radius, name ? *name : source);
          },
          py::arg("grid"), py::arg("resolution"), py::arg("origin"), py::arg("starts"),
          py::arg("goal"), py::arg("source") = kDefaultMapSource,
          py::arg("robot_radius") = kDefaultRobotRadius, py::arg("name") = py::none(),
          "A maze from a 2-D occupancy array (rows, columns; row 0 is the TOP row, as in an "
          "image; truthy = wall) of cells resolution metres wide; origin (x, y, yaw) is the pose "
          "of the lower-left corner. Walls: the outline of the occupied cells, merged.")
      .def_static(
          "from_ros_map",
          // The map_server reader is Python (PyYAML + Pillow): forward to it, so that the C++
          // class carries the constructor users look for without patching it from Python.
          [](const PathLike& yaml_path,
             const Hinted<hint::Optional<hint::Sequence<hint::Numbers>>>& starts,
             const Hinted<hint::Optional<hint::Numbers>>& goal,
             const Hinted<hint::Optional<hint::Float>>& robot_radius,
             const Hinted<hint::Optional<hint::Float>>& goal_radius, bool unknown_is_wall,
             const Hinted<hint::Optional<hint::Str>>& name) {
            return Hinted<hint::Of<Maze>>(py::module_::import("gtsom_nav.io.ros_map")
                                              .attr("maze_from_ros_map")(yaml_path, starts, goal,
                                                                         robot_radius, goal_radius,
                                                                         unknown_is_wall, name));
          },
          py::arg("yaml_path"), py::arg("starts") = py::none(), py::arg("goal") = py::none(),
          py::arg("robot_radius") = py::none(), py::arg("goal_radius") = py::none(),
          py::arg("unknown_is_wall") = false, py::arg("name") = py::none(),
          "A Maze from a ROS map_server map (YAML + PGM/PNG): "
          "gtsom_nav.io.ros_map.maze_from_ros_map, which documents the arguments.")
      .def_static("cross", &Maze::cross, py::arg("corridor_width") = kDefaultCorridorWidth,
                  py::arg("arm_length") = kDefaultArmLength,
                  py::arg("end_offset") = kDefaultEndOffset,
                  "The cross of docs/design.md §6 with other sizes (metres).")
      .def_property_readonly(
          "walls", [](const Maze& mz) { return mz.walls(); },
          "the walls, a list of Segment (a copy); see walls_array() for numpy")
      .def("walls_array", &walls_array,
           "the walls as an (N, 4) float64 array of x1, y1, x2, y2 (a copy)")
      .def_property_readonly(
          "starts", [](const Maze& mz) { return mz.starts(); },
          "start poses, a list of Pose2D (a copy)")
      // Copies: a reference would let Python move the goal of a validated, immutable maze.
      .def_property_readonly(
          "goal", [](const Maze& mz) { return mz.goal(); }, "the Goal (a copy)")
      .def_property_readonly(
          "bounds", [](const Maze& mz) { return mz.bounds(); },
          "bounding box of the walls (a copy)")
      .def_property_readonly("name", &Maze::name)
      .def_property_readonly("content_hash", &Maze::content_hash,
                             "64-bit hash of the walls, starts and goal, bit for bit (not the "
                             "name): checkpoints identify their maze by it")
      .def("clearance", &Maze::clearance, py::arg("x"), py::arg("y"),
           "distance (metres) from a point to the nearest wall")
      .def("check_navigable", &Maze::check_navigable, py::arg("robot_radius"),
           py::arg("goal_radius"),
           "Raise ValueError unless a robot of this radius fits at every start and can reach "
           "the goal radius from each.")
      .def(py::pickle(
               [](const Maze& mz) {
                 py::list starts;
                 for (const Pose2D& s : mz.starts())
                   starts.append(py::make_tuple(s.x, s.y, s.theta));
                 const Goal& g = mz.goal();
                 return py::make_tuple(walls_array(mz), starts, py::make_tuple(g.x, g.y, g.radius),
                                       mz.name());
               },
               [](const py::tuple& t) {
                 if (t.size() != 4) throw py::value_error("Maze: bad pickle state");
                 return Maze(to_walls(t[0]), to_poses(t[1], "starts"),
                             to_goal(t[2], kDefaultGoalRadius), t[3].cast<std::string>(), 0.0);
               }),
           py::arg("state"))
      .def("__repr__", [](const Maze& mz) {
        const Bounds& b = mz.bounds();
        return "Maze(name='" + mz.name() + "', walls=" + std::to_string(mz.walls().size()) +
               ", starts=" + std::to_string(mz.starts().size()) + ", goal=(" + num(mz.goal().x) +
               ", " + num(mz.goal().y) + "), bounds=(" + num(b.min_x) + ", " + num(b.min_y) + ", " +
               num(b.max_x) + ", " + num(b.max_y) + "))";
      });
}

}  // namespace gtsom_nav::bindings
