// What the map is worth and how it leaves: the grid as plain data, cell counts, accuracy
// against the true walls, and the ROS map_server export.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include "grid_mapper/impl.hpp"
#include "grid_mapper/occupancy_export.hpp"

namespace gtsom_nav {

using namespace grid_mapper;

OccupancyGrid GridMapper::occupancy_grid() const { return to_occupancy_grid(impl_->current_map()); }

CellCount GridMapper::count_cells(double x, double y, double radius) const {
  require(std::isfinite(x) && std::isfinite(y), "GridMapper.count_cells: the point must be finite");
  require(std::isfinite(radius) && radius > 0.0 && radius <= 100.0,
          "GridMapper.count_cells: radius must be in (0, 100] metres, got ", radius);
  const mrpt::maps::COccupancyGridMap2D& g = impl_->current_map();
  const double res = g.getResolution();
  const double x0 = g.getXMin(), y0 = g.getYMin();
  const auto size_x = static_cast<long>(g.getSizeX()), size_y = static_cast<long>(g.getSizeY());
  const auto& raw = g.getRawMap();
  // Lattice indices (relative to the grid's corner, possibly off the grid) of the disc's
  // bounding box.
  const long cx_lo = static_cast<long>(std::floor((x - radius - x0) / res));
  const long cx_hi = static_cast<long>(std::floor((x + radius - x0) / res));
  const long cy_lo = static_cast<long>(std::floor((y - radius - y0) / res));
  const long cy_hi = static_cast<long>(std::floor((y + radius - y0) / res));
  const double r2 = radius * radius;
  CellCount out;
  for (long cy = cy_lo; cy <= cy_hi; ++cy) {
    const double dy = y0 + (static_cast<double>(cy) + 0.5) * res - y;
    const bool row_on_grid = cy >= 0 && cy < size_y;
    for (long cx = cx_lo; cx <= cx_hi; ++cx) {
      const double dx = x0 + (static_cast<double>(cx) + 0.5) * res - x;
      if (dx * dx + dy * dy > r2) continue;
      ++out.total;
      const bool on_grid = row_on_grid && cx >= 0 && cx < size_x;
      // MRPT's log-odds cell 0 is probability 0.5: never observed.
      if (!on_grid || raw[static_cast<std::size_t>(cx + cy * size_x)] == 0) ++out.unknown;
    }
  }
  return out;
}

MapAccuracy GridMapper::map_accuracy(const std::vector<Segment>& walls, double tolerance) const {
  require(std::isfinite(tolerance) && tolerance >= 0.0,
          "GridMapper.map_accuracy: tolerance must be finite and >= 0");
  for (const auto& w : walls) {
    require(w.a.allFinite() && w.b.allFinite(),
            "GridMapper.map_accuracy: wall coordinates must be finite");
  }
  const mrpt::maps::COccupancyGridMap2D& g = impl_->current_map();
  const double res = g.getResolution();
  const double occ_tol = tolerance > 0.0 ? tolerance : res;
  const double free_tol = 0.5 * res * (1.0 - 1e-6);  // a wall on the boundary leaves it free
  const auto& raw = g.getRawMap();
  MapAccuracy a;
  const int nx = static_cast<int>(g.getSizeX()), ny = static_cast<int>(g.getSizeY());
  for (int cy = 0; cy < ny; ++cy) {
    for (int cx = 0; cx < nx; ++cx) {
      const auto l = raw[static_cast<std::size_t>(cx) + static_cast<std::size_t>(cy) * nx];
      if (l == 0) continue;  // log-odds 0: never observed (p = 0.5)
      // MRPT's log-odds are of being free: l < 0 is occupied.
      const double x = g.idx2x(cx), y = g.idx2y(cy);
      double d = std::numeric_limits<double>::infinity();
      for (const auto& w : walls) d = std::min(d, distance_to_segment(x, y, w));
      ++a.observed_cells;
      if (l < 0) {
        ++a.occupied_cells;
        if (d <= occ_tol) ++a.occupied_correct;
      } else {
        ++a.free_cells;
        if (d >= free_tol) ++a.free_correct;
      }
    }
  }
  a.correct_cells = a.occupied_correct + a.free_correct;
  a.accuracy = a.observed_cells > 0
                   ? static_cast<double>(a.correct_cells) / static_cast<double>(a.observed_cells)
                   : kNaN;
  return a;
}

void GridMapper::save_ros_map(const std::string& yaml_path, const std::vector<Pose2D>& starts,
                              const std::optional<std::array<double, 2>>& goal) const {
  require(!yaml_path.empty(), "GridMapper.save_ros_map: empty path");
  for (const auto& p : starts) {
    require(finite_pose(p), "GridMapper.save_ros_map: starts must be finite");
  }
  require(!goal || (std::isfinite((*goal)[0]) && std::isfinite((*goal)[1])),
          "GridMapper.save_ros_map: goal must be finite");
  const OccupancyGrid g = occupancy_grid();
  // The image sits beside the YAML, with the same stem.
  std::string stem = yaml_path;
  const auto slash = stem.find_last_of('/');
  const auto dot = stem.find_last_of('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) stem.resize(dot);
  const std::string pgm_path = stem + ".pgm";
  const std::string pgm_name = slash == std::string::npos ? pgm_path : pgm_path.substr(slash + 1);

  std::ofstream pgm(pgm_path, std::ios::binary);
  if (!pgm) throw std::runtime_error("GridMapper.save_ros_map: cannot write " + pgm_path);
  pgm << "P5\n# gtsom-nav GridMapper\n" << g.width << ' ' << g.height << "\n255\n";
  std::vector<unsigned char> row(g.width);
  for (std::size_t r = g.height; r-- > 0;) {  // an image's first row is the top (max y)
    for (std::size_t c = 0; c < g.width; ++c) {
      const float p = g.probability[r * g.width + c];
      row[c] = p > 0.5f ? 0 : (p < 0.5f ? 254 : 205);
    }
    pgm.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size()));
  }
  pgm.close();
  if (!pgm) throw std::runtime_error("GridMapper.save_ros_map: error writing " + pgm_path);

  std::ofstream yaml(yaml_path);
  if (!yaml) throw std::runtime_error("GridMapper.save_ros_map: cannot write " + yaml_path);
  yaml.precision(17);
  yaml << "image: " << pgm_name << "\n"
       << "mode: trinary\n"
       << "resolution: " << g.resolution << "\n"
       << "origin: [" << g.origin_x << ", " << g.origin_y << ", 0.0]\n"
       << "negate: 0\n"
       << "occupied_thresh: 0.65\n"
       << "free_thresh: 0.196\n";
  if (!starts.empty()) {
    yaml << "starts: [";
    for (std::size_t i = 0; i < starts.size(); ++i) {
      yaml << (i ? ", " : "") << "[" << starts[i].x << ", " << starts[i].y << ", "
           << starts[i].theta << "]";
    }
    yaml << "]\n";
  }
  if (goal) yaml << "goal: [" << (*goal)[0] << ", " << (*goal)[1] << "]\n";
  yaml.close();
  if (!yaml) throw std::runtime_error("GridMapper.save_ros_map: error writing " + yaml_path);
}

}  // namespace gtsom_nav
