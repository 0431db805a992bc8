// Python bindings of real robot data (rawlog.hpp): MRPT rawlogs and simplemaps as plain
// arrays, MRPT's ICP-SLAM reference, and a scan log replayed through a GridMapper. The Python
// entry points are gtsom_nav.io.rawlog's read_rawlog, simplemap_to_occupancy_grid and replay.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "gtsom_nav/rawlog.hpp"
#include "hints.hpp"
#include "numpy_util.hpp"

namespace py = pybind11;

namespace gtsom_nav::bindings {

namespace {

std::string path_str(const py::handle& p) {
  return py::str(py::module_::import("os").attr("fspath")(p)).cast<std::string>();
}

py::array_t<double> matrix(const std::vector<double>& v, std::size_t rows, std::size_t cols) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

py::dict trajectory_dict(const TimedTrajectory& t) {
  std::vector<double> flat;
  flat.reserve(3 * t.poses.size());
  for (const Pose2D& p : t.poses) flat.insert(flat.end(), {p.x, p.y, p.theta});
  py::dict d;
  d["poses"] = matrix(flat, t.poses.size(), 3);
  d["seconds"] = matrix(t.seconds, t.seconds.size(), 1).attr("reshape")(-1);
  return d;
}

}  // namespace

void bind_real_data(py::module_& m) {
  m.def(
      "read_rawlog_arrays",
      [](const PathLike& path, const std::string& scan_label) {
        RawlogScans s;
        const std::string p = path_str(path);
        {
          py::gil_scoped_release release;
          s = read_rawlog_scans(p, scan_label);
        }
        const std::size_t n = s.stamps_ns.size();
        py::dict d;
        d["layout"] = s.layout;
        d["scan_label"] = py::bytes(s.scan_label).attr("decode")("utf-8", "replace");
        d["entries"] = py::array_t<std::int64_t>(static_cast<py::ssize_t>(n));
        d["stamps_ns"] = py::array_t<std::int64_t>(static_cast<py::ssize_t>(n));
        auto entries = d["entries"].cast<py::array_t<std::int64_t>>();
        auto stamps = d["stamps_ns"].cast<py::array_t<std::int64_t>>();
        for (std::size_t i = 0; i < n; ++i) {
          entries.mutable_data()[i] = static_cast<std::int64_t>(s.entries[i]);
          stamps.mutable_data()[i] = s.stamps_ns[i];
        }
        d["ranges"] = matrix(s.ranges, n, s.n_rays);
        d["odometry"] = matrix(s.odometry, n, 3);
        d["angle_min"] = s.angle_min;
        d["angle_increment"] = s.angle_increment;
        d["range_max"] = s.range_max;
        d["sensor_pose"] = py::make_tuple(s.sensor_pose.x, s.sensor_pose.y, s.sensor_pose.theta);
        return d;
      },
      py::arg("path"), py::arg("scan_label") = "",
      "The 2D laser scans of an MRPT rawlog (through MRPT's CRawlog) as plain arrays: a dict "
      "with layout ('actions' or 'observations'), scan_label, entries (rawlog entry index per "
      "scan), stamps_ns (int64, ns since the Unix epoch), ranges (scans x rays, metres, "
      "counter-clockwise, NaN = no return), odometry (scans x 3, absolute x, y, theta), "
      "angle_min, angle_increment, range_max and sensor_pose (x, y, yaw). ValueError naming "
      "the file and the entry index on bad input. Use gtsom_nav.io.rawlog.read_rawlog.");

  m.def(
      "write_rawlog",
      [](const PathLike& path, const std::string& layout, const std::vector<RangeScan>& scans,
         const std::vector<std::int64_t>& stamps_ns, const ArrayLike& odometry,
         const std::vector<std::uint8_t>& with_odometry, const std::string& label) {
        auto o = as_real_array(odometry, "odometry", 2);
        if (o.shape(1) != 3) throw py::value_error("odometry: expected shape (scans, 3)");
        std::vector<Pose2D> poses(static_cast<std::size_t>(o.shape(0)));
        for (std::size_t i = 0; i < poses.size(); ++i)
          poses[i] = {o.data()[3 * i], o.data()[3 * i + 1], o.data()[3 * i + 2]};
        write_rawlog(path_str(path), layout, scans, stamps_ns, poses, with_odometry, label);
      },
      py::arg("path"), py::arg("layout"), py::arg("scans"), py::arg("stamps_ns"),
      py::arg("odometry"), py::arg("with_odometry") = std::vector<std::uint8_t>{},
      py::arg("label") = "LASER",
      "Writes RangeScans as an MRPT rawlog in the 'actions' or 'observations' layout, with "
      "their stamps (ns since the Unix epoch) and absolute odometry poses (scans x 3); "
      "with_odometry[i] = 0 leaves scan i's odometry entry out. Scans may differ in geometry. "
      "Use gtsom_nav.io.rawlog.write_rawlog for a ScanLog.");

  m.def(
      "write_simplemap",
      [](const PathLike& path, const std::vector<RangeScan>& scans, const ArrayLike& poses) {
        auto o = as_real_array(poses, "poses", 2);
        if (o.shape(1) != 3) throw py::value_error("poses: expected shape (scans, 3)");
        std::vector<Pose2D> p(static_cast<std::size_t>(o.shape(0)));
        for (std::size_t i = 0; i < p.size(); ++i)
          p[i] = {o.data()[3 * i], o.data()[3 * i + 1], o.data()[3 * i + 2]};
        write_simplemap(path_str(path), scans, p);
      },
      py::arg("path"), py::arg("scans"), py::arg("poses"),
      "Writes RangeScans at robot poses (scans x 3: x, y, theta) as an MRPT simplemap, for "
      "tests of simplemap_to_occupancy_grid.");

  m.def(
      "simplemap_to_occupancy_grid",
      [](const PathLike& path, double resolution) {
        const std::string p = path_str(path);
        py::gil_scoped_release release;
        return simplemap_to_occupancy_grid(p, resolution);
      },
      py::arg("path"), py::arg("resolution") = 0.05,
      "An MRPT simplemap (.simplemap or .simplemap.gz) inserted into an MRPT occupancy grid "
      "(the grid's ray-spacing work-around applied, no returns insert nothing), as an "
      "OccupancyGrid.");

  m.def(
      "mrpt_icp_slam_trajectory",
      [](const PathLike& path, const PathLike& ini_path, const std::string& scan_label) {
        const std::string p = path_str(path), ini = path_str(ini_path);
        TimedTrajectory t;
        {
          py::gil_scoped_release release;
          t = mrpt_icp_slam_trajectory(p, ini, scan_label);
        }
        return trajectory_dict(t);
      },
      py::arg("path"), py::arg("ini_path"), py::arg("scan_label") = "",
      "MRPT's own ICP-SLAM (CMetricMapBuilderICP) over a rawlog, configured from an icp-slam "
      "ini file (ICP_options from [MappingApplication], ICP_params from [ICP]): a dict with "
      "poses (one (x, y, theta) per scan) and seconds (the builder's time per scan).");

  m.def(
      "replay_scans",
      [](const GridMapperParams& params, const ArrayLike& ranges, double angle_min,
         double angle_increment, double range_max, const ArrayLike& increments,
         const std::vector<double>& sensor_pose, const std::vector<double>& start) {
        auto r = as_real_array(ranges, "ranges", 2);
        auto inc = as_real_array(increments, "increments", 2);
        if (inc.shape(1) != 3 || inc.shape(0) != r.shape(0))
          throw py::value_error("increments: expected one (dx, dy, dtheta) per scan, shape (" +
                                std::to_string(r.shape(0)) + ", 3)");
        if (sensor_pose.size() != 3 || start.size() != 3)
          throw py::value_error("sensor_pose and start: expected (x, y, theta)");
        require_finite(inc.data(), inc.size(), "increments");
        const auto n = static_cast<std::size_t>(r.shape(0));
        const auto rays = static_cast<std::size_t>(r.shape(1));
        std::vector<RangeScan> scans(n);
        std::vector<Odometry> odo(n);
        for (std::size_t i = 0; i < n; ++i) {
          RangeScan& s = scans[i];
          s.angle_min = angle_min;
          s.angle_increment = angle_increment;
          s.range_max = range_max;
          s.sensor_pose = {sensor_pose[0], sensor_pose[1], sensor_pose[2]};
          s.ranges.resize(rays);
          s.valid.resize(rays);
          bool all_valid = true;
          for (std::size_t k = 0; k < rays; ++k) {
            const double v = r.data()[i * rays + k];
            const bool ok = !std::isnan(v);
            s.ranges[k] = ok ? v : 0.0;  // a no return's range is ignored
            s.valid[k] = ok ? 1 : 0;
            all_valid = all_valid && ok;
          }
          if (all_valid) s.valid.clear();
          odo[i] = {inc.data()[3 * i], inc.data()[3 * i + 1], inc.data()[3 * i + 2]};
        }
        TimedTrajectory t;
        {
          py::gil_scoped_release release;
          t = replay_scans(params, scans, odo, Pose2D{start[0], start[1], start[2]});
        }
        return trajectory_dict(t);
      },
      py::arg("params"), py::arg("ranges"), py::arg("angle_min"), py::arg("angle_increment"),
      py::arg("range_max"), py::arg("increments"), py::kw_only(),
      py::arg("sensor_pose") = std::vector<double>{0.0, 0.0, 0.0},
      py::arg("start") = std::vector<double>{0.0, 0.0, 0.0},
      "Replays scans (scans x rays, NaN = no return, given 0 and valid = 0 as a RangeScan) "
      "through a fresh GridMapper(params): reset_episode(start, scan 0), then update(scan i, "
      "increments[i]) for every later scan. A dict with poses (one per scan) and seconds per "
      "scan. Use gtsom_nav.io.rawlog.replay.");
}

}  // namespace gtsom_nav::bindings
