// GridMapper's parameters, mode names and the plain-data checks (no MRPT needed).
#include <algorithm>
#include <cmath>
#include <string>

#include "detail/angles.hpp"
#include "detail/fields.hpp"
#include "detail/require.hpp"
#include "gtsom_nav/grid_mapper.hpp"

namespace gtsom_nav {

namespace {

using P = GridMapperParams;
using detail::check;

template <class T>
void positive(T P::* f, double v) {
  check(f, std::isfinite(v) && v > 0.0, "must be a finite value > 0, got ", v);
}
template <class T>
void non_negative(T P::* f, double v) {
  check(f, std::isfinite(v) && v >= 0.0, "must be a finite value >= 0, got ", v);
}

}  // namespace

std::string to_string(LocalizationMode mode) {
  switch (mode) {
    case LocalizationMode::icp_slam:
      return "icp_slam";
    case LocalizationMode::scan_to_map:
      return "scan_to_map";
    case LocalizationMode::odometry:
      return "odometry";
    case LocalizationMode::ground_truth:
      return "ground_truth";
    case LocalizationMode::mcl:
      return "mcl";
  }
  detail::fail("mode: invalid LocalizationMode value ", static_cast<int>(mode));
}

LocalizationMode localization_mode_from_string(const std::string& name) {
  for (auto m :
       {LocalizationMode::icp_slam, LocalizationMode::scan_to_map, LocalizationMode::odometry,
        LocalizationMode::ground_truth, LocalizationMode::mcl}) {
    if (to_string(m) == name) return m;
  }
  detail::fail("localization mode: unknown value '", name,
               "'; expected one of icp_slam, scan_to_map, odometry, ground_truth, mcl");
}

GridMapperParams real_scanner_params() {
  GridMapperParams p;
  p.odom_alpha1 = p.odom_alpha2 = p.odom_alpha3 = p.odom_alpha4 = 0.01;
  // MRPT's icp-slam_demo_classic.ini, [ICP] and [MappingApplication].
  p.icp_threshold_dist = 0.3;
  p.icp_alpha = 0.8;
  constexpr double deg = detail::kPi / 180.0;
  p.icp_threshold_ang = 5.0 * deg;
  p.icp_max_iterations = 80;
  p.icp_min_goodness = 0.4;
  p.icp_localization_lin_distance = 0.2;
  p.icp_localization_ang_distance = 5.0 * deg;
  p.icp_insertion_lin_distance = 1.2;
  p.icp_insertion_ang_distance = 45.0 * deg;
  // corresponding_points_decimation = 5: one point in 5 of the 361 paired (on the SENA log
  // 2.3 ms a scan against 8.8 with every point, and the RMS from MRPT's trajectory 0.111 m
  // against 0.136 m: docs/performance.md).
  p.icp_decimation = 5;
  return p;
}

void GridMapperParams::validate() const {
  try {
    (void)to_string(mode);  // throws on a value outside the enum
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("GridMapperParams.") + e.what());
  }
  positive(&P::resolution, resolution);
  check(&P::resolution, resolution <= 1.0, "must be <= 1 m, got ", resolution);
  positive(&P::initial_half_extent, initial_half_extent);
  check(&P::initial_half_extent, initial_half_extent / resolution <= 20000.0,
        "is more than 20000 cells of resolution");
  check(&P::max_map_size, std::isfinite(max_map_size) && max_map_size >= 2.0 * initial_half_extent,
        "must be finite and >= 2 initial_half_extent (", 2.0 * initial_half_extent, " m), got ",
        max_map_size);
  check(&P::max_map_size, max_map_size / resolution <= 40000.0,
        "is more than 40000 cells of resolution (", max_map_size / resolution, ")");
  check(&P::hit_probability,
        std::isfinite(hit_probability) && hit_probability > 0.5 && hit_probability < 1.0,
        "must be in (0.5, 1), got ", hit_probability);
  check(&P::icp_min_goodness,
        std::isfinite(icp_min_goodness) && icp_min_goodness >= 0.0 && icp_min_goodness <= 1.0,
        "must be in [0, 1], got ", icp_min_goodness);
  check(&P::icp_max_iterations, icp_max_iterations >= 1, "must be >= 1");
  positive(&P::icp_threshold_dist, icp_threshold_dist);
  positive(&P::icp_threshold_ang, icp_threshold_ang);
  check(&P::icp_alpha, std::isfinite(icp_alpha) && icp_alpha > 0.0 && icp_alpha < 1.0,
        "must be in (0, 1), got ", icp_alpha);
  positive(&P::icp_smallest_threshold_dist, icp_smallest_threshold_dist);
  non_negative(&P::icp_gate_sigmas, icp_gate_sigmas);
  non_negative(&P::icp_gate_floor_xy, icp_gate_floor_xy);
  non_negative(&P::icp_gate_floor_theta, icp_gate_floor_theta);
  non_negative(&P::icp_localization_lin_distance, icp_localization_lin_distance);
  non_negative(&P::icp_localization_ang_distance, icp_localization_ang_distance);
  non_negative(&P::icp_insertion_lin_distance, icp_insertion_lin_distance);
  non_negative(&P::icp_insertion_ang_distance, icp_insertion_ang_distance);
  non_negative(&P::icp_points_fuse_distance, icp_points_fuse_distance);
  check(&P::icp_reference_rebuild_interval, icp_reference_rebuild_interval >= 1, "must be >= 1");
  check(&P::icp_heading_retries, icp_heading_retries <= 16, "must be <= 16");
  check(&P::icp_decimation, icp_decimation >= 1 && icp_decimation <= 64, "must be in [1, 64]");
  non_negative(&P::odom_alpha1, odom_alpha1);
  non_negative(&P::odom_alpha2, odom_alpha2);
  non_negative(&P::odom_alpha3, odom_alpha3);
  non_negative(&P::odom_alpha4, odom_alpha4);
  positive(&P::odom_min_std_xy, odom_min_std_xy);
  positive(&P::odom_min_std_theta, odom_min_std_theta);
  check(&P::mcl_particles, mcl_particles >= 1 && mcl_particles <= 1000000,
        "must be in [1, 1000000], got ", mcl_particles);
  non_negative(&P::mcl_init_std_xy, mcl_init_std_xy);
  non_negative(&P::mcl_init_std_theta, mcl_init_std_theta);
  positive(&P::mcl_sigma_hit, mcl_sigma_hit);
}

void OccupancyGrid::validate() const {
  using detail::require;
  require(std::isfinite(resolution) && resolution > 0.0,
          "OccupancyGrid.resolution must be > 0, got ", resolution);
  require(std::isfinite(origin_x) && std::isfinite(origin_y),
          "OccupancyGrid.origin must be finite");
  require(width >= 1 && height >= 1, "OccupancyGrid must have at least one cell");
  require(width <= 40000 && height <= 40000, "OccupancyGrid is ", width, " x ", height,
          " cells; at most 40000 a side");
  const double far_x = std::max(std::abs(origin_x), std::abs(origin_x + width * resolution));
  const double far_y = std::max(std::abs(origin_y), std::abs(origin_y + height * resolution));
  require(far_x <= kMaxCoordinate && far_y <= kMaxCoordinate, "OccupancyGrid reaches beyond ",
          detail::g(kMaxCoordinate), " m of the origin (kMaxCoordinate): origin (",
          detail::g(origin_x), ", ", detail::g(origin_y), "), ", width, " x ", height, " cells of ",
          detail::g(resolution), " m");
  require(probability.size() == width * height, "OccupancyGrid.probability has ",
          probability.size(), " values, expected height*width = ", width * height);
  for (std::size_t i = 0; i < probability.size(); ++i) {
    const float p = probability[i];
    require(p >= 0.0f && p <= 1.0f,  // also false for NaN
            "OccupancyGrid.probability[", i, "] = ", p, " is outside [0, 1]");
  }
}

double distance_to_segment(double x, double y, const Segment& w) {
  const double x0 = w.a.x(), y0 = w.a.y();
  const double dx = w.b.x() - x0, dy = w.b.y() - y0;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((x - x0) * dx + (y - y0) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(x - (x0 + t * dx), y - (y0 + t * dy));
}

}  // namespace gtsom_nav
