// The occupancy grid, the scans that feed it, the odometry motion model and the grid's
// checkpoint (its exact cells and bounds).
#include <mrpt/poses/CPose3D.h>

#include <chrono>
#include <cmath>
#include <string>

#include "grid_mapper/impl.hpp"

namespace gtsom_nav {
namespace grid_mapper {

Pose2D compose(const Pose2D& p, const Odometry& d) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return {p.x + c * d.dx - s * d.dy, p.y + s * d.dx + c * d.dy, wrap_angle(p.theta + d.dtheta)};
}

bool finite_pose(const Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

Eigen::Matrix3d increment_covariance(const Odometry& d, const GridMapperParams& n) {
  double trans = std::hypot(d.dx, d.dy);
  double rot1 = trans > 1e-9 ? std::atan2(d.dy, d.dx) : 0.0;  // a pure turn has rot1 = 0
  if (d.dx < 0.0 && trans > 1e-9) {  // driving backwards: a small rot1, a negative trans
    rot1 = std::atan2(-d.dy, -d.dx);
    trans = -trans;
  }
  const double rot2 = wrap_angle(d.dtheta - rot1);
  const double t2 = trans * trans, r1 = rot1 * rot1, r2 = rot2 * rot2;
  const Eigen::Vector3d var(n.odom_alpha1 * r1 + n.odom_alpha2 * t2,
                            n.odom_alpha3 * t2 + n.odom_alpha4 * (r1 + r2),
                            n.odom_alpha1 * r2 + n.odom_alpha2 * t2);
  // x = trans cos(rot1), y = trans sin(rot1), theta = rot1 + rot2.
  Eigen::Matrix3d v;
  v << -trans * std::sin(rot1), std::cos(rot1), 0.0,  //
      trans * std::cos(rot1), std::sin(rot1), 0.0,    //
      1.0, 0.0, 1.0;
  Eigen::Matrix3d cov = v * var.asDiagonal() * v.transpose();
  cov(0, 0) += n.odom_min_std_xy * n.odom_min_std_xy;
  cov(1, 1) += n.odom_min_std_xy * n.odom_min_std_xy;
  cov(2, 2) += n.odom_min_std_theta * n.odom_min_std_theta;
  return cov;
}

Eigen::Matrix3d propagate(const Pose2D& p, const Odometry& d, const Eigen::Matrix3d& cov_p,
                          const Eigen::Matrix3d& cov_d) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  Eigen::Matrix3d jp;
  jp << 1.0, 0.0, -s * d.dx - c * d.dy,  //
      0.0, 1.0, c * d.dx - s * d.dy,     //
      0.0, 0.0, 1.0;
  Eigen::Matrix3d jd;
  jd << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return jp * cov_p * jp.transpose() + jd * cov_d * jd.transpose();
}

void Grid::save_state(std::ostream& os) const {
  io::write_pod<std::uint8_t>(os, 8 * sizeof(cellType));
  io::write_pod<std::uint32_t>(os, m_size_x);
  io::write_pod<std::uint32_t>(os, m_size_y);
  for (float v : {m_xMin, m_xMax, m_yMin, m_yMax, m_resolution}) io::write_pod(os, v);
  io::write_pod<std::uint8_t>(os, m_is_empty ? 1 : 0);
  io::write_vector(os, m_map);
}

void Grid::load_state(std::istream& is, const char* what) {
  const std::string w(what);
  if (io::read_pod<std::uint8_t>(is, what) != 8 * sizeof(cellType)) {
    io::corrupt(w + ": cell size differs from this build's MRPT (" +
                std::to_string(8 * sizeof(cellType)) + " bits)");
  }
  const auto sx = io::read_pod<std::uint32_t>(is, what);
  const auto sy = io::read_pod<std::uint32_t>(is, what);
  float b[5];
  for (float& v : b) v = io::read_pod<float>(is, what);
  const bool empty = io::read_bool(is, what);
  const std::uint64_t cells = std::uint64_t{sx} * sy;
  const float res = b[4];
  if (!(std::isfinite(res) && res > 0.0f) || !std::isfinite(b[0]) || !std::isfinite(b[1]) ||
      !std::isfinite(b[2]) || !std::isfinite(b[3])) {
    io::corrupt(w + ": resolution or bounds are not finite");
  }
  // MRPT keeps max - min within a cell of size * resolution.
  if (sx == 0 || sy == 0 || cells > (std::uint64_t{1} << 30) ||
      std::abs(b[1] - b[0] - static_cast<float>(sx) * res) > res ||
      std::abs(b[3] - b[2] - static_cast<float>(sy) * res) > res) {
    io::corrupt(w + ": size and bounds disagree");
  }
  auto raw = io::read_vector<cellType>(is, what, cells);
  if (raw.size() != cells) io::corrupt(w + ": cell count is not width * height");
  m_size_x = sx;
  m_size_y = sy;
  m_xMin = b[0];
  m_xMax = b[1];
  m_yMin = b[2];
  m_yMax = b[3];
  m_resolution = res;
  m_is_empty = empty;
  m_map.assign(raw.begin(), raw.end());
  m_precomputedLikelihood.clear();  // a cache, refilled from the cells on demand
  m_likelihoodCacheOutDated = true;
}

}  // namespace grid_mapper

using namespace grid_mapper;

mrpt::Clock::time_point GridMapper::Impl::time_of(std::int64_t t) const {
  // A fixed epoch, not the wall clock: runs are reproducible. 10 ms per tick.
  return mrpt::Clock::time_point(std::chrono::milliseconds(1'000'000 + 10 * t));
}

mrpt::Clock::time_point GridMapper::Impl::next_time() { return time_of(++tick); }

void GridMapper::Impl::configure_grid(const Pose2D& centre) {
  const float h = static_cast<float>(params.initial_half_extent);
  const float cx = static_cast<float>(centre.x), cy = static_cast<float>(centre.y);
  grid.setSize(cx - h, cx + h, cy - h, cy + h, static_cast<float>(params.resolution), 0.5f);
  auto& o = grid.insertionOptions;
  o.maxOccupancyUpdateCertainty = static_cast<float>(params.hit_probability);
  o.maxFreenessUpdateCertainty = 0.0f;        // same as occupancy
  o.considerInvalidRangesAsFreeSpace = true;  // no echo within range: free up to range
  o.wideningBeamsWithDistance = false;
  o.decimation = 1;
}

const mrpt::maps::COccupancyGridMap2D& GridMapper::Impl::current_map() const {
  return params.mode == LocalizationMode::mcl ? *prior : grid;
}

void GridMapper::Impl::check_scan(const RangeScan& s) const {
  const std::size_t n = s.ranges.size();
  require(n >= 2, "RangeScan.ranges must have at least 2 rays, got ", n);
  require(s.range_max > 0.0 && s.range_max <= kMaxCoordinate,  // false for NaN
          "RangeScan.range_max must be in (0, ", detail::g(kMaxCoordinate),
          "] m (kMaxCoordinate), got ", detail::g(s.range_max));
  require(std::isfinite(s.angle_min), "RangeScan.angle_min must be finite");
  require(std::isfinite(s.angle_increment) && s.angle_increment != 0.0,
          "RangeScan.angle_increment must be finite and non-zero");
  require(std::abs(s.angle_increment) * static_cast<double>(n - 1) < 2.0 * kPi,
          "RangeScan: the rays span more than 360 degrees");
  for (std::size_t i = 0; i < n; ++i) {
    const double r = s.ranges[i];
    require(std::isfinite(r) && r >= 0.0 && r <= s.range_max, "RangeScan.ranges[", i, "] = ", r,
            " must be finite and in [0, range_max = ", s.range_max, "]");
  }
  require(s.valid.empty() || s.valid.size() == n, "RangeScan.valid has ", s.valid.size(),
          " flags for ", n, " rays (one per ray, or empty: every ray valid)");
  for (std::size_t i = 0; i < s.valid.size(); ++i) {
    require(s.valid[i] <= 1, "RangeScan.valid[", i, "] = ", int{s.valid[i]}, " must be 0 or 1");
  }
  require(finite_pose(s.sensor_pose) && std::abs(s.sensor_pose.x) <= kMaxCoordinate &&
              std::abs(s.sensor_pose.y) <= kMaxCoordinate,
          "RangeScan.sensor_pose must be finite and within kMaxCoordinate, got (",
          detail::g(s.sensor_pose.x), ", ", detail::g(s.sensor_pose.y), ", ",
          detail::g(s.sensor_pose.theta), ")");
  if (!have_geometry) return;
  require(n == n_rays, "RangeScan.ranges has ", n, " rays; this mapper's first scan had ", n_rays);
  require(
      s.angle_min == angle_min && s.angle_increment == angle_increment && s.range_max == range_max,
      "RangeScan: angle_min, angle_increment and range_max must stay those of the first "
      "scan");
}

void GridMapper::Impl::adopt_geometry(const RangeScan& s) {
  if (have_geometry) return;
  have_geometry = true;
  n_rays = s.ranges.size();
  angle_min = s.angle_min;
  angle_increment = s.angle_increment;
  range_max = s.range_max;
  reversed = s.angle_increment < 0.0;
  grid.insertionOptions.maxDistanceInsertion = static_cast<float>(range_max);
}

void GridMapper::Impl::check_reach(const Pose2D& p, double sensor_range, bool fresh,
                                   const char* who, const char* cause) const {
  const double reach = sensor_range + kGrowthSlack;
  // A fresh grid is allocated around `p` and then grows to what the first scan reaches, so
  // both count: the initial extent alone let a 1 km first scan grow the grid past 8 GB.
  const double h = fresh ? std::max(params.initial_half_extent, reach) : 0.0;
  const double x0 = fresh ? p.x - h : std::min<double>(grid.getXMin(), p.x - reach);
  const double x1 = fresh ? p.x + h : std::max<double>(grid.getXMax(), p.x + reach);
  const double y0 = fresh ? p.y - h : std::min<double>(grid.getYMin(), p.y - reach);
  const double y1 = fresh ? p.y + h : std::max<double>(grid.getYMax(), p.y + reach);
  const bool near = std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate;
  if (near && x1 - x0 <= params.max_map_size && y1 - y0 <= params.max_map_size) return;
  if (!near) {
    detail::fail(who, ": ", cause, " puts the robot at (", detail::g(p.x), ", ", detail::g(p.y),
                 ") m, beyond the largest coordinate a map can hold (", detail::g(kMaxCoordinate),
                 " m)");
  }
  detail::fail(who, ": ", cause, " puts the robot at (", detail::g(p.x), ", ", detail::g(p.y),
               ") m, where the map would grow to ", detail::g(x1 - x0), " m x ", detail::g(y1 - y0),
               " m, beyond GridMapperParams.max_map_size = ", detail::g(params.max_map_size), " m");
}

// Fills `o` with the scan in MRPT's convention: ray i at -aperture/2 + i*aperture/(n-1) from
// the sensor's yaw, the sensor at s.sensor_pose on the robot. `grid_fix` applies the grid's
// aperture/n spacing work-around. A ray is valid for MRPT when it is a return (s.valid) with
// an echo within range (0 < r < range_max; range_max means no echo).
void GridMapper::Impl::fill_scan(const RangeScan& s, mrpt::obs::CObservation2DRangeScan& o,
                                 bool grid_fix) const {
  const std::size_t n = n_rays;
  const double inc = std::abs(angle_increment);
  const double first =
      reversed ? angle_min + angle_increment * static_cast<double>(n - 1) : angle_min;
  double aperture = inc * static_cast<double>(n - 1);
  double yaw = first + aperture / 2.0;
  if (grid_fix) {
    yaw += inc / 2.0;
    aperture = inc * static_cast<double>(n);
  }
  o.resizeScan(n);
  o.aperture = static_cast<float>(aperture);
  o.rightToLeft = true;
  o.maxRange = static_cast<float>(range_max);
  // The sensor on the robot, then the ray layout's yaw within the sensor frame. With the
  // simulator's zero sensor pose this is exactly (0, 0, yaw).
  const Pose2D& sp = s.sensor_pose;
  o.sensorPose = mrpt::poses::CPose3D(sp.x, sp.y, 0, sp.theta + yaw, 0, 0);
  o.sensorLabel = "RANGES";
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = reversed ? n - 1 - i : i;
    const double r = s.ranges[k];
    o.setScanRange(i, static_cast<float>(r));
    o.setScanRangeValidity(i, ray_is_echo(s, k));  // range_max means no echo
  }
}

bool GridMapper::Impl::ray_is_echo(const RangeScan& s, std::size_t i) const {
  const double r = s.ranges[i];
  return (s.valid.empty() || s.valid[i] != 0) && r < range_max && r > 0.0;
}

bool GridMapper::Impl::has_no_return(const RangeScan& s) {
  for (const std::uint8_t v : s.valid)
    if (v == 0) return true;
  return false;
}

void GridMapper::Impl::insert_into_grid(const RangeScan& s, const Pose2D& at) {
  fill_scan(s, grid_scan, true);
  const mrpt::poses::CPose3D robot(at.x, at.y, 0.0, at.theta, 0.0, 0.0);
  // MRPT clears free space along every ray it marks invalid (the simulator's "no echo
  // within range_max"). A scan with no-return rays must not clear along those: it goes in
  // with that option off, so that only its echoes (free space up to each, a hit at its end)
  // are inserted; its valid rays that read range_max add nothing either (docs/design.md,
  // "Real scans").
  const bool no_return = has_no_return(s);
  if (no_return) grid.insertionOptions.considerInvalidRangesAsFreeSpace = false;
  grid.insertObservation(grid_scan, robot);
  if (no_return) grid.insertionOptions.considerInvalidRangesAsFreeSpace = true;
}

}  // namespace gtsom_nav
