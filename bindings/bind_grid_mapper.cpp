// Python bindings of the GridMapper (grid_mapper.hpp). The occupancy map crosses to numpy as
// a copy; scans, poses and walls are accepted as plain Python/numpy data and checked here
// before any C++ state changes.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <sstream>

#include "bindings.hpp"
#include "busy.hpp"
#include "checkpoint_pickle.hpp"
#include "gtsom_nav/grid_mapper.hpp"
#include "gtsom_nav/world.hpp"
#include "hints.hpp"
#include "numpy_util.hpp"
#include "params_util.hpp"
#include "repr.hpp"
#include "walls.hpp"

namespace py = pybind11;

namespace gtsom_nav::bindings {

namespace {

// A Pose2D or (x, y, theta).
using PoseLike = Hinted<hint::Or<hint::Of<Pose2D>, hint::ArrayLike>>;
// RangeScan and Segment are bound after this file (bind_world, bind_maze): hint::Of would
// not resolve yet when these signatures are made, so they are named.
struct RangeScanName {
  static constexpr auto name = py::detail::const_name("gtsom_nav._core.RangeScan");
};
struct SegmentName {
  static constexpr auto name = py::detail::const_name("gtsom_nav._core.Segment");
};
using ScanLike = Hinted<hint::Or<RangeScanName, hint::ArrayLike>>;
using OdometryLike = Hinted<hint::Or<hint::Of<Odometry>, hint::ArrayLike>>;
using OptionalFloat = Hinted<hint::Optional<hint::Float>>;
using WallsLike = Hinted<hint::Or<hint::Sequence<SegmentName>, hint::ArrayLike>>;

// A Pose2D, or any sequence of three numbers (x, y, theta).
Pose2D to_pose(const py::handle& obj, const char* name) {
  if (py::isinstance<Pose2D>(obj)) return obj.cast<Pose2D>();
  auto a = as_real_array(obj, name, 1);
  if (a.size() != 3) {
    throw py::value_error(std::string(name) + ": expected a Pose2D or (x, y, theta), got " +
                          std::to_string(a.size()) + " values");
  }
  require_finite(a.data(), 3, name);
  return {a.data()[0], a.data()[1], a.data()[2]};
}

Odometry to_odometry(const py::handle& obj) {
  if (py::isinstance<Odometry>(obj)) return obj.cast<Odometry>();
  auto a = as_real_array(obj, "odometry", 1);
  if (a.size() != 3) {
    throw py::value_error("odometry: expected an Odometry or (dx, dy, dtheta), got " +
                          std::to_string(a.size()) + " values");
  }
  return {a.data()[0], a.data()[1], a.data()[2]};
}

// A scan: an object with ranges, angle_min, angle_increment, range_max (a RangeScan, a
// World step's scan), or a 1-D array of ranges with the geometry given by keywords, whose
// defaults are the World's: n rays over 360 degrees from -pi, 4 m range.
RangeScan to_scan(const py::handle& obj, const py::object& angle_min,
                  const py::object& angle_increment, const py::object& range_max) {
  RangeScan s;
  // A RangeScan keeps its validity flags and sensor pose.
  if (py::isinstance<RangeScan>(obj)) s = obj.cast<RangeScan>();
  py::object ranges = py::reinterpret_borrow<py::object>(obj);
  const bool structured = py::hasattr(obj, "ranges");
  if (structured) ranges = obj.attr("ranges");
  auto a = as_real_array(ranges, "scan.ranges", 1);
  s.ranges.assign(a.data(), a.data() + a.size());
  const double n = static_cast<double>(a.size());
  auto pick = [&](const py::object& kw, const char* attr, double fallback) {
    if (!kw.is_none()) return kw.cast<double>();
    if (structured) return obj.attr(attr).cast<double>();
    return fallback;
  };
  // The World's defaults, from WorldParams and ray_layout themselves.
  const WorldParams world;
  const RayLayout layout = ray_layout(static_cast<int>(n), world.fov);
  s.angle_min = pick(angle_min, "angle_min", layout.angle_min);
  s.angle_increment = pick(angle_increment, "angle_increment", layout.angle_increment);
  s.range_max = pick(range_max, "range_max", world.range_max);
  return s;  // the C++ side validates values (NaN, range, ray count) with named errors
}

py::array_t<float> grid_array(const OccupancyGrid& g) {
  py::array_t<float> out({static_cast<py::ssize_t>(g.height), static_cast<py::ssize_t>(g.width)});
  std::copy(g.probability.begin(), g.probability.end(), out.mutable_data());
  return out;
}

OccupancyGrid make_grid(const ArrayLike& probability, double resolution, const ArrayLike& origin) {
  auto a = as_real_array(probability, "probability", 2);
  OccupancyGrid g;
  g.resolution = resolution;
  auto o = as_real_array(origin, "origin", 1);
  if (o.size() < 2) throw py::value_error("origin: expected (x, y) in metres");
  g.origin_x = o.data()[0];
  g.origin_y = o.data()[1];
  g.height = static_cast<std::size_t>(a.shape(0));
  g.width = static_cast<std::size_t>(a.shape(1));
  g.probability.resize(g.width * g.height);
  for (std::size_t i = 0; i < g.probability.size(); ++i)
    g.probability[i] = static_cast<float>(a.data()[i]);
  g.validate();
  return g;
}

}  // namespace

void bind_grid_mapper(py::module_& m) {
  bind_enum<LocalizationMode>(m, "LocalizationMode",
                              {{"icp_slam", LocalizationMode::icp_slam},
                               {"scan_to_map", LocalizationMode::scan_to_map},
                               {"odometry", LocalizationMode::odometry},
                               {"ground_truth", LocalizationMode::ground_truth},
                               {"mcl", LocalizationMode::mcl}});

  py::class_<GridMapperParams> params(
      m, "GridMapperParams",
      "Parameters of a GridMapper; keyword-constructible and validated. `mode` takes a "
      "LocalizationMode or a member's name (e.g. 'scan_to_map').");
  params.def(py::init<>())
      .def_property(
          "mode", [](const GridMapperParams& p) { return p.mode; },
          py::cpp_function(
              [](GridMapperParams& p,
                 const Hinted<hint::Or<hint::Of<LocalizationMode>, hint::Str>>& v) {
                if (py::isinstance<py::str>(v)) {
                  p.mode = localization_mode_from_string(v.cast<std::string>());
                } else {
                  p.mode = v.cast<LocalizationMode>();
                }
              },
              py::arg("self"), py::arg("value")),
          "how poses are estimated (LocalizationMode or its name)");
  bind_fields(params, {"mode"});
  add_params_protocol(params);
  params.def_static("real_scanner", &real_scanner_params,
                    "The parameters for a real laser scanner and a real robot's odometry "
                    "(e.g. a SICK LMS: 361 rays over 180 degrees, 80 m): the defaults with a "
                    "real robot's odometry noise (odom_alpha1..4 = 0.01) and the ICP settings "
                    "of MRPT's icp-slam_demo_classic.ini. Tuned on MRPT's SENA log against "
                    "MRPT's ICP-SLAM (docs/design.md, \"Real scans\").");

  py::class_<MapperUpdate>(m, "MapperUpdate", "What one GridMapper.update estimated.")
      .def_readonly("pose", &MapperUpdate::pose, "estimated pose after the step, world frame")
      .def_readonly("covariance", &MapperUpdate::covariance,
                    "3x3 covariance of (x, y, theta), m^2 / m rad / rad^2 (a copy)")
      .def_readonly("has_covariance", &MapperUpdate::has_covariance, "False in ground_truth mode")
      .def_readonly("corrected", &MapperUpdate::corrected,
                    "a scan match corrected the pose this step")
      .def_readonly("position_error", &MapperUpdate::position_error,
                    "distance to the true position, metres; NaN without a true pose")
      .def("__repr__", [](const MapperUpdate& u) {
        std::ostringstream s;
        s.precision(6);
        s << "MapperUpdate(pose=" << repr_pose(u.pose) << ", corrected=" << u.corrected
          << ", position_error=" << u.position_error << ")";
        return s.str();
      });

  py::class_<MapperEpisodeRecord>(m, "MapperEpisodeRecord", "Trajectory error of one episode.")
      .def_readonly("steps", &MapperEpisodeRecord::steps, "update() calls in the episode")
      .def_readonly("evaluated_steps", &MapperEpisodeRecord::evaluated_steps,
                    "of which had a true pose")
      .def_readonly("ate", &MapperEpisodeRecord::ate,
                    "absolute trajectory error: RMSE of position, metres (NaN if none)")
      .def_readonly("final_position_error", &MapperEpisodeRecord::final_position_error,
                    "error at the last evaluated step, metres (NaN if none)")
      .def("__repr__", [](const MapperEpisodeRecord& e) {
        std::ostringstream s;
        s.precision(6);
        s << "MapperEpisodeRecord(steps=" << e.steps << ", evaluated_steps=" << e.evaluated_steps
          << ", ate=" << e.ate << ", final_position_error=" << e.final_position_error << ")";
        return s.str();
      });

  py::class_<MapAccuracy>(m, "MapAccuracy", "Map accuracy against the true walls.")
      .def_readonly("observed_cells", &MapAccuracy::observed_cells, "cells with p != 0.5")
      .def_readonly("correct_cells", &MapAccuracy::correct_cells, "of which correct")
      .def_readonly("occupied_cells", &MapAccuracy::occupied_cells, "classified occupied")
      .def_readonly("occupied_correct", &MapAccuracy::occupied_correct, "... on a wall")
      .def_readonly("free_cells", &MapAccuracy::free_cells, "classified free")
      .def_readonly("free_correct", &MapAccuracy::free_correct, "... crossed by no wall")
      .def_readonly("accuracy", &MapAccuracy::accuracy, "correct / observed, in [0, 1]")
      .def("__repr__", [](const MapAccuracy& a) {
        std::ostringstream s;
        s.precision(6);
        s << "MapAccuracy(accuracy=" << a.accuracy << ", observed_cells=" << a.observed_cells
          << ", occupied=" << a.occupied_correct << "/" << a.occupied_cells
          << ", free=" << a.free_correct << "/" << a.free_cells << ")";
        return s.str();
      });

  py::class_<CellCount>(m, "CellCount", "Cells of the grid in a disc (GridMapper.count_cells).")
      .def_readonly("unknown", &CellCount::unknown,
                    "cells never observed (p exactly 0.5, or off the grid)")
      .def_readonly("total", &CellCount::total, "cells whose centre lies in the disc")
      .def("__repr__", [](const CellCount& c) {
        return "CellCount(unknown=" + std::to_string(c.unknown) +
               ", total=" + std::to_string(c.total) + ")";
      });

  py::class_<OccupancyGrid>(
      m, "OccupancyGrid",
      "An occupancy grid as plain data: probability[row, col] covers x from origin_x + "
      "col*resolution, y from origin_y + row*resolution (row 0 is the lowest y, as in ROS "
      "nav_msgs/OccupancyGrid). 0.5 means never observed.")
      .def(py::init(&make_grid), py::arg("probability"), py::arg("resolution"),
           py::arg("origin") = py::make_tuple(0.0, 0.0),
           "From a (height, width) array of probabilities in [0, 1], a cell size in metres and "
           "the (x, y) of the lower-left corner of cell [0, 0].")
      .def_readonly("resolution", &OccupancyGrid::resolution, "cell size, metres")
      .def_readonly("origin_x", &OccupancyGrid::origin_x, "metres")
      .def_readonly("origin_y", &OccupancyGrid::origin_y, "metres")
      .def_readonly("width", &OccupancyGrid::width, "columns (along x)")
      .def_readonly("height", &OccupancyGrid::height, "rows (along y)")
      .def_property_readonly(
          "origin", [](const OccupancyGrid& g) { return py::make_tuple(g.origin_x, g.origin_y); },
          "(origin_x, origin_y), metres")
      .def_property_readonly("probability", &grid_array, "(height, width) float32 array, a copy")
      .def("__repr__", [](const OccupancyGrid& g) {
        std::ostringstream s;
        s.precision(6);
        s << "OccupancyGrid(width=" << g.width << ", height=" << g.height
          << ", resolution=" << g.resolution << ", origin=(" << g.origin_x << ", " << g.origin_y
          << "))";
        return s.str();
      });

  py::class_<GridMapper>(m, "GridMapper", R"doc(
An occupancy grid built online from range scans, and the robot's pose in it (MRPT 2.5).

Call reset_episode(start, scan) at every episode start (the robot knows where it is put;
the map is kept), then update(scan, odometry, true_pose) after every step. The mcl mode
localizes on a map saved earlier (prior_map, e.g. another mapper's occupancy_grid()); the
others build their own. One mapper may be shared between Python threads: while ``update``
runs (GIL released), any other call on it from another thread raises RuntimeError
("GridMapper: busy in update() on another thread"); it does not wait.
)doc")
      .def(py::init([](const Hinted<hint::Optional<hint::Of<GridMapperParams>>>& params,
                       std::uint64_t seed, std::optional<OccupancyGrid> prior_map) {
             GridMapperParams p =
                 params.is_none() ? GridMapperParams{} : params.cast<GridMapperParams>();
             return GridMapper(p, seed, std::move(prior_map));
           }),
           py::arg("params") = py::none(), py::arg("seed") = kDefaultSeed,
           py::arg("prior_map") = py::none())
      .def(
          "reset_episode",
          [](GridMapper& g, const PoseLike& start,
             const Hinted<hint::Optional<ScanLike::Hint>>& scan, const OptionalFloat& angle_min,
             const OptionalFloat& angle_increment, const OptionalFloat& range_max) {
            // The conversions may run Python code (another thread may start a call): check
            // idle after them, right before the mapper is touched.
            const Pose2D s = to_pose(start, "start");
            if (scan.is_none()) {
              idle(g).reset_episode(s);
            } else {
              const RangeScan rs = to_scan(scan, angle_min, angle_increment, range_max);
              idle(g).reset_episode(s, &rs);
            }
          },
          py::arg("start"), py::arg("scan") = py::none(), py::kw_only(),
          py::arg("angle_min") = py::none(), py::arg("angle_increment") = py::none(),
          py::arg("range_max") = py::none(),
          "Start an episode at the known pose `start` (Pose2D or (x, y, theta)); the map is "
          "kept. `scan`, the scan taken there, anchors the map (see update for its forms).")
      .def(
          "update",
          [](GridMapper& g, const ScanLike& scan, const OdometryLike& odometry,
             const Hinted<hint::Optional<PoseLike::Hint>>& true_pose,
             const OptionalFloat& angle_min, const OptionalFloat& angle_increment,
             const OptionalFloat& range_max) {
            const RangeScan rs = to_scan(scan, angle_min, angle_increment, range_max);
            const Odometry o = to_odometry(odometry);
            std::optional<Pose2D> truth;
            if (!true_pose.is_none()) truth = to_pose(true_pose, "true_pose");
            BusyGuard busy(&g, "GridMapper", "update()");
            py::gil_scoped_release release;
            return g.update(rs, o, truth ? &*truth : nullptr);
          },
          py::arg("scan"), py::arg("odometry"), py::arg("true_pose") = py::none(), py::kw_only(),
          py::arg("angle_min") = py::none(), py::arg("angle_increment") = py::none(),
          py::arg("range_max") = py::none(),
          "One step: the robot moved by `odometry` (Odometry or (dx, dy, dtheta), robot frame "
          "of the previous pose), then took `scan`: an object with ranges, angle_min, "
          "angle_increment and range_max, or an array of ranges (metres) whose geometry "
          "defaults to the World's (n rays over 360 degrees from -pi, range_max 4 m). "
          "`true_pose` is used by ground_truth mode and for the error statistics only. Runs with "
          "the GIL released: meanwhile any other call on this mapper (from another thread) "
          "raises RuntimeError.")
      .def_property_readonly("pose", guarded(&GridMapper::pose), "current estimate, world frame")
      .def_property_readonly("covariance", guarded(&GridMapper::covariance),
                             "3x3 covariance of the estimate (a copy)")
      .def_property_readonly(
          "episode_records",
          [](const GridMapper& g) {
            return std::vector<MapperEpisodeRecord>(idle(g).episode_records());
          },
          "MapperEpisodeRecord of every episode so far, the current one last")
      .def_property_readonly(
          "ate",
          [](const GridMapper& g) {
            const auto& e = idle(g).episode_records();
            return e.empty() ? std::nan("") : e.back().ate;
          },
          "the current episode's absolute trajectory error, metres")
      .def("occupancy_grid", guarded(&GridMapper::occupancy_grid),
           "the grid as an OccupancyGrid (a copy)")
      .def("count_cells", guarded(&GridMapper::count_cells), py::arg("x"), py::arg("y"),
           py::arg("radius"),
           "The cells whose centre lies within radius metres of (x, y), and how many are still "
           "unknown (off the grid counts as unknown); reads only that window. ValueError for a "
           "non-finite point or a radius outside (0, 100].")
      .def_property_readonly(
          "map", [](const GridMapper& g) { return grid_array(idle(g).occupancy_grid()); },
          "occupancy probabilities, (height, width) float32, row 0 at the lowest y (a copy)")
      .def_property_readonly(
          "origin",
          [](const GridMapper& g) {
            const auto o = idle(g).occupancy_grid();
            return py::make_tuple(o.origin_x, o.origin_y);
          },
          "(x, y) of the lower-left corner of map[0, 0], metres")
      .def_property_readonly(
          "resolution", [](const GridMapper& g) { return idle(g).occupancy_grid().resolution; },
          "cell size, metres")
      .def(
          "map_accuracy",
          [](const GridMapper& g, const WallsLike& walls, double tolerance) {
            const auto w = to_walls(walls);
            return idle(g).map_accuracy(w, tolerance);
          },
          py::arg("walls"), py::arg("tolerance") = kDefaultMapTolerance,
          "Accuracy against walls given as an (N, 4) array of segments x0, y0, x1, y1 "
          "(metres): the fraction of observed cells classified correctly. An occupied cell "
          "is correct within `tolerance` metres of a wall (0: one cell), a free cell when no "
          "wall crosses it.")
      .def(
          "save_ros_map",
          [](const GridMapper& g, const PathLike& yaml_path,
             const Hinted<hint::Optional<hint::Sequence<PoseLike::Hint>>>& starts,
             const Hinted<hint::Optional<hint::ArrayLike>>& goal) {
            std::vector<Pose2D> st;
            if (!starts.is_none()) {
              for (auto s : starts) st.push_back(to_pose(s, "starts[i]"));
            }
            std::optional<std::array<double, 2>> gl;
            if (!goal.is_none()) {
              auto a = as_real_array(goal, "goal", 1);
              if (a.size() < 2) throw py::value_error("goal: expected (x, y) in metres");
              gl = std::array<double, 2>{a.data()[0], a.data()[1]};
            }
            const std::string path = py::str(yaml_path).cast<std::string>();
            idle(g).save_ros_map(path, st, gl);
          },
          py::arg("yaml_path"), py::arg("starts") = py::none(), py::arg("goal") = py::none(),
          "Write a ROS map_server map: the YAML and, beside it, a trinary PGM of the same stem "
          "(occupied p > 0.5: 0, free p < 0.5: 254, unknown: 205). `starts` ((x, y, theta) "
          "each) and `goal` ((x, y)), when given, become the YAML keys starts and goal that "
          "Maze.from_ros_map reads.")
      .def_property_readonly(
          "params", [](const GridMapper& g) { return GridMapperParams(idle(g).params()); },
          "the parameters (a copy)")
      .def_property_readonly("steps", guarded(&GridMapper::steps),
                             "update() calls since construction")
      .def("to_bytes", &save_bytes<GridMapper>,
           "An exact checkpoint in the versioned binary format: a mapper from_bytes() of it "
           "continues bit for bit like this one (equal mappers give equal bytes).")
      .def_static("from_bytes", &load_bytes_of<&GridMapper::load>, py::arg("data"),
                  "A mapper from to_bytes(); RuntimeError on a foreign, newer, truncated or "
                  "corrupt buffer")
      .def("__getstate__", &save_bytes<GridMapper>)
      .def("__repr__", [](const GridMapper& g) {
        std::ostringstream s;
        s << "GridMapper(mode=" << to_string(idle(g).params().mode) << ", steps=" << g.steps()
          << ", episodes=" << g.episode_records().size() << ", pose=" << repr_pose(g.pose()) << ")";
        return s.str();
      });
  def_checkpoint_setstate<GridMapper>(m.attr("GridMapper"), &load_bytes_of<&GridMapper::load>);
}

}  // namespace gtsom_nav::bindings
