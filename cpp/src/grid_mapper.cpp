// GridMapper on MRPT 2.5. The only translation unit that includes MRPT headers.
//
// Two MRPT behaviours, measured on this platform (shared FIELD_NOTES), shape this file:
//  - COccupancyGridMap2D spaces a scan's rays aperture/n apart while every other MRPT class
//    uses aperture/(n-1): the grid gets its own copy of each scan with a widened aperture and
//    a shifted sensor yaw, so that its rays land where the sensor's did.
//  - The grid's default maxDistanceInsertion (15 m) lets a no-echo ray clear cells through
//    walls: it is set to the sensor's range.
// The checkpoint (save/load, at the end of this file) and why it stores what it stores: see
// "Checkpoints" in grid_mapper.hpp.
#include "gtsom_nav/grid_mapper.hpp"

#include <mrpt/bayes/CParticleFilter.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/poses/CRobot2DPoseEstimator.h>
#include <mrpt/random/RandomGenerators.h>
#include <mrpt/slam/CMetricMapBuilderICP.h>
#include <mrpt/slam/CMonteCarloLocalization2D.h>
#include <mrpt/version.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "gtsom_nav/binary_io.hpp"

namespace gtsom_nav {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * kPi);  // in [-pi, pi]
  return a <= -kPi ? a + 2.0 * kPi : a;
}

Pose2D compose(const Pose2D& p, const Odometry& d) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return {p.x + c * d.dx - s * d.dy, p.y + s * d.dx + c * d.dy, wrap_angle(p.theta + d.dtheta)};
}

mrpt::poses::CPose2D to_mrpt(const Pose2D& p) { return {p.x, p.y, p.theta}; }
Pose2D from_mrpt(const mrpt::poses::CPose2D& p) { return {p.x(), p.y(), wrap_angle(p.phi())}; }

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

bool finite_pose(const Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

// The covariance of one odometry increment, in the frame of the previous pose, from the
// rot1-trans-rot2 decomposition of the standard odometry motion model.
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

// Covariance of p (+) d given cov(p) (world frame) and cov(d) (frame of p).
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

// MRPT's particle filter draws from the process-wide generator. Each mapper reseeds it from
// its own generator before every filter call, under this lock, so two mappers never see
// each other's draws (the results depend only on each mapper's own seed and inputs).
std::mutex& mrpt_global_random_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::string to_string(LocalizationMode mode) {
  switch (mode) {
    case LocalizationMode::IcpSlam:
      return "icp_slam";
    case LocalizationMode::ScanToMap:
      return "scan_to_map";
    case LocalizationMode::Odometry:
      return "odometry";
    case LocalizationMode::GroundTruth:
      return "ground_truth";
    case LocalizationMode::Mcl:
      return "mcl";
  }
  throw std::invalid_argument("mode: invalid LocalizationMode value " +
                              std::to_string(static_cast<int>(mode)));
}

LocalizationMode localization_mode_from_string(const std::string& name) {
  for (auto m : {LocalizationMode::IcpSlam, LocalizationMode::ScanToMap, LocalizationMode::Odometry,
                 LocalizationMode::GroundTruth, LocalizationMode::Mcl}) {
    if (to_string(m) == name) return m;
  }
  throw std::invalid_argument(
      "localization mode: unknown value '" + name +
      "'; expected one of icp_slam, scan_to_map, odometry, ground_truth, mcl");
}

namespace {

void positive(double v, const std::string& name) {
  require(std::isfinite(v) && v > 0.0,
          name + " must be a finite value > 0, got " + std::to_string(v));
}
void non_negative(double v, const std::string& name) {
  require(std::isfinite(v) && v >= 0.0,
          name + " must be a finite value >= 0, got " + std::to_string(v));
}

}  // namespace

void GridMapperParams::validate() const {
  try {
    (void)to_string(mode);  // throws on a value outside the enum
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("GridMapperParams.") + e.what());
  }
  const std::string p = "GridMapperParams.";
  positive(resolution, p + "resolution");
  require(resolution <= 1.0, p + "resolution must be <= 1 m, got " + std::to_string(resolution));
  positive(initial_half_extent, p + "initial_half_extent");
  require(initial_half_extent / resolution <= 20000.0,
          p + "initial_half_extent is more than 20000 cells of resolution");
  require(std::isfinite(hit_probability) && hit_probability > 0.5 && hit_probability < 1.0,
          p + "hit_probability must be in (0.5, 1), got " + std::to_string(hit_probability));
  require(std::isfinite(icp_min_goodness) && icp_min_goodness >= 0.0 && icp_min_goodness <= 1.0,
          p + "icp_min_goodness must be in [0, 1], got " + std::to_string(icp_min_goodness));
  require(icp_max_iterations >= 1, p + "icp_max_iterations must be >= 1");
  positive(icp_threshold_dist, p + "icp_threshold_dist");
  positive(icp_threshold_ang, p + "icp_threshold_ang");
  require(std::isfinite(icp_alpha) && icp_alpha > 0.0 && icp_alpha < 1.0,
          p + "icp_alpha must be in (0, 1), got " + std::to_string(icp_alpha));
  positive(icp_smallest_threshold_dist, p + "icp_smallest_threshold_dist");
  non_negative(icp_gate_sigmas, p + "icp_gate_sigmas");
  non_negative(icp_gate_floor_xy, p + "icp_gate_floor_xy");
  non_negative(icp_gate_floor_theta, p + "icp_gate_floor_theta");
  non_negative(icp_localization_lin_distance, p + "icp_localization_lin_distance");
  non_negative(icp_localization_ang_distance, p + "icp_localization_ang_distance");
  non_negative(icp_insertion_lin_distance, p + "icp_insertion_lin_distance");
  non_negative(icp_insertion_ang_distance, p + "icp_insertion_ang_distance");
  non_negative(icp_points_fuse_distance, p + "icp_points_fuse_distance");
  require(icp_reference_rebuild_interval >= 1, p + "icp_reference_rebuild_interval must be >= 1");
  require(icp_heading_retries <= 16, p + "icp_heading_retries must be <= 16");
  non_negative(odom_alpha1, p + "odom_alpha1");
  non_negative(odom_alpha2, p + "odom_alpha2");
  non_negative(odom_alpha3, p + "odom_alpha3");
  non_negative(odom_alpha4, p + "odom_alpha4");
  positive(odom_min_std_xy, p + "odom_min_std_xy");
  positive(odom_min_std_theta, p + "odom_min_std_theta");
  require(mcl_particles >= 1 && mcl_particles <= 1000000,
          p + "mcl_particles must be in [1, 1000000], got " + std::to_string(mcl_particles));
  non_negative(mcl_init_std_xy, p + "mcl_init_std_xy");
  non_negative(mcl_init_std_theta, p + "mcl_init_std_theta");
  positive(mcl_sigma_hit, p + "mcl_sigma_hit");
}

void OccupancyGrid::validate() const {
  require(std::isfinite(resolution) && resolution > 0.0,
          "OccupancyGrid.resolution must be > 0, got " + std::to_string(resolution));
  require(std::isfinite(origin_x) && std::isfinite(origin_y),
          "OccupancyGrid.origin must be finite");
  require(width >= 1 && height >= 1, "OccupancyGrid must have at least one cell");
  require(probability.size() == width * height,
          "OccupancyGrid.probability has " + std::to_string(probability.size()) +
              " values, expected height*width = " + std::to_string(width * height));
  for (std::size_t i = 0; i < probability.size(); ++i) {
    const float p = probability[i];
    require(p >= 0.0f && p <= 1.0f,  // also false for NaN
            "OccupancyGrid.probability[" + std::to_string(i) + "] = " + std::to_string(p) +
                " is outside [0, 1]");
  }
}

double distance_to_segment(double x, double y, const WallSegment& w) {
  const double dx = w.x1 - w.x0, dy = w.y1 - w.y0;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((x - w.x0) * dx + (y - w.y0) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(x - (w.x0 + t * dx), y - (w.y0 + t * dy));
}

// ---------------------------------------------------------------------------------------
// Checkpoint plumbing.

namespace {

constexpr const char* kTag = "GRID_MAPPER";
constexpr std::uint32_t kVersion = 1;

[[noreturn]] void corrupt(const std::string& what) {
  throw std::runtime_error("checkpoint corrupt: " + what);
}

// Reads n elements without trusting n: memory grows with the bytes actually read, so a
// corrupt count fails as a truncated stream instead of a huge allocation.
template <class T>
std::vector<T> read_n(std::istream& is, const char* what, std::uint64_t n) {
  std::vector<T> v;
  constexpr std::uint64_t kChunk = 1 << 16;
  for (std::uint64_t done = 0; done < n;) {
    const std::uint64_t k = std::min(kChunk, n - done);
    v.resize(static_cast<std::size_t>(done + k));
    if (!is.read(reinterpret_cast<char*>(v.data() + done),
                 static_cast<std::streamsize>(sizeof(T) * k))) {
      throw std::runtime_error(std::string("checkpoint truncated while reading ") + what);
    }
    done += k;
  }
  return v;
}

// A count, at most max_n, then that many elements.
template <class T>
std::vector<T> read_array(std::istream& is, const char* what, std::uint64_t max_n) {
  const auto n = io::read_pod<std::uint64_t>(is, what);
  if (n > max_n) corrupt(std::string("count of ") + what + " (" + std::to_string(n) + ")");
  return read_n<T>(is, what, n);
}

template <class T, class Alloc>
void write_array(std::ostream& os, const std::vector<T, Alloc>& v) {
  io::write_pod<std::uint64_t>(os, v.size());
  if (!v.empty())
    os.write(reinterpret_cast<const char*>(v.data()),
             static_cast<std::streamsize>(sizeof(T) * v.size()));
}

void write_string(std::ostream& os, const std::string& s) {
  io::write_pod<std::uint64_t>(os, s.size());
  os.write(s.data(), static_cast<std::streamsize>(s.size()));
}

std::string read_string(std::istream& is, const char* what, std::uint64_t max_n) {
  const auto v = read_array<char>(is, what, max_n);
  return std::string(v.begin(), v.end());
}

bool read_bool(std::istream& is, const char* what) {
  const auto b = io::read_pod<std::uint8_t>(is, what);
  if (b > 1) corrupt(std::string(what) + " is not a boolean");
  return b == 1;
}

double read_finite(std::istream& is, const char* what) {
  const double v = io::read_pod<double>(is, what);
  if (!std::isfinite(v)) corrupt(std::string(what) + " is not finite");
  return v;
}

// Every field of GridMapperParams but `mode`, in one order for writing and reading. A new
// field changes the struct's size and stops the build here: add it to the list (and bump
// kVersion) when that happens.
static_assert(sizeof(GridMapperParams) == 232,
              "GridMapperParams changed: update for_each_param and the checkpoint version");
template <class P, class F>
void for_each_param(P& p, F&& f) {
  f(p.resolution, "resolution");
  f(p.initial_half_extent, "initial_half_extent");
  f(p.hit_probability, "hit_probability");
  f(p.icp_min_goodness, "icp_min_goodness");
  f(p.icp_max_iterations, "icp_max_iterations");
  f(p.icp_threshold_dist, "icp_threshold_dist");
  f(p.icp_threshold_ang, "icp_threshold_ang");
  f(p.icp_alpha, "icp_alpha");
  f(p.icp_smallest_threshold_dist, "icp_smallest_threshold_dist");
  f(p.icp_gate_sigmas, "icp_gate_sigmas");
  f(p.icp_gate_floor_xy, "icp_gate_floor_xy");
  f(p.icp_gate_floor_theta, "icp_gate_floor_theta");
  f(p.icp_localization_lin_distance, "icp_localization_lin_distance");
  f(p.icp_localization_ang_distance, "icp_localization_ang_distance");
  f(p.icp_insertion_lin_distance, "icp_insertion_lin_distance");
  f(p.icp_insertion_ang_distance, "icp_insertion_ang_distance");
  f(p.icp_points_fuse_distance, "icp_points_fuse_distance");
  f(p.icp_heading_retries, "icp_heading_retries");
  f(p.icp_reference_rebuild_interval, "icp_reference_rebuild_interval");
  f(p.odom_alpha1, "odom_alpha1");
  f(p.odom_alpha2, "odom_alpha2");
  f(p.odom_alpha3, "odom_alpha3");
  f(p.odom_alpha4, "odom_alpha4");
  f(p.odom_min_std_xy, "odom_min_std_xy");
  f(p.odom_min_std_theta, "odom_min_std_theta");
  f(p.mcl_particles, "mcl_particles");
  f(p.mcl_init_std_xy, "mcl_init_std_xy");
  f(p.mcl_init_std_theta, "mcl_init_std_theta");
  f(p.mcl_sigma_hit, "mcl_sigma_hit");
}

// An occupancy grid whose exact state can be written and restored: the protected cells,
// size and float bounds, set directly rather than through setSize (which re-rounds bounds).
// Behaves as COccupancyGridMap2D in every other respect.
class Grid : public mrpt::maps::COccupancyGridMap2D {
 public:
  using COccupancyGridMap2D::COccupancyGridMap2D;

  void save_state(std::ostream& os) const {
    io::write_pod<std::uint8_t>(os, 8 * sizeof(cellType));
    io::write_pod<std::uint32_t>(os, m_size_x);
    io::write_pod<std::uint32_t>(os, m_size_y);
    for (float v : {m_xMin, m_xMax, m_yMin, m_yMax, m_resolution}) io::write_pod(os, v);
    io::write_pod<std::uint8_t>(os, m_is_empty ? 1 : 0);
    write_array(os, m_map);
  }

  void load_state(std::istream& is, const char* what) {
    const std::string w(what);
    if (io::read_pod<std::uint8_t>(is, what) != 8 * sizeof(cellType)) {
      corrupt(w + ": cell size differs from this build's MRPT (" +
              std::to_string(8 * sizeof(cellType)) + " bits)");
    }
    const auto sx = io::read_pod<std::uint32_t>(is, what);
    const auto sy = io::read_pod<std::uint32_t>(is, what);
    float b[5];
    for (float& v : b) v = io::read_pod<float>(is, what);
    const bool empty = read_bool(is, what);
    const std::uint64_t cells = std::uint64_t{sx} * sy;
    const float res = b[4];
    if (!(std::isfinite(res) && res > 0.0f) || !std::isfinite(b[0]) || !std::isfinite(b[1]) ||
        !std::isfinite(b[2]) || !std::isfinite(b[3])) {
      corrupt(w + ": resolution or bounds are not finite");
    }
    // MRPT keeps max - min within a cell of size * resolution.
    if (sx == 0 || sy == 0 || cells > (std::uint64_t{1} << 30) ||
        std::abs(b[1] - b[0] - static_cast<float>(sx) * res) > res ||
        std::abs(b[3] - b[2] - static_cast<float>(sy) * res) > res) {
      corrupt(w + ": size and bounds disagree");
    }
    auto raw = read_array<cellType>(is, what, cells);
    if (raw.size() != cells) corrupt(w + ": cell count is not width * height");
    m_size_x = sx;
    m_size_y = sy;
    m_xMin = b[0];
    m_xMax = b[1];
    m_yMin = b[2];
    m_yMax = b[3];
    m_resolution = res;
    m_is_empty = empty;
    m_map = std::move(raw);
    m_precomputedLikelihood.clear();  // a cache, refilled from the cells on demand
    m_likelihoodCacheOutDated = true;
  }
};

// Private state of MRPT's ICP-SLAM builder. CMetricMapBuilderICP serializes nothing of it
// and offers no accessors, so pointers-to-member are formed where C++ does not check access:
// in an explicit instantiation ([temp.spec.general]/6). Each Tag's member_pointer() returns
// one; a renamed or retyped field in another MRPT fails to compile here.
static_assert(MRPT_VERSION >= 0x250 && MRPT_VERSION < 0x260,
              "The icp_slam checkpoint saves CMetricMapBuilderICP's private fields as of MRPT "
              "2.5: check that list (grid_mapper.hpp, Checkpoints) against this MRPT release");

template <class Tag, auto Member>
struct Expose {
  friend constexpr auto member_pointer(Tag) { return Member; }
};

#define GTSOM_NAV_EXPOSE(TAG, CLASS, FIELD)    \
  struct TAG {                                 \
    friend constexpr auto member_pointer(TAG); \
  };                                           \
  template struct Expose<TAG, &CLASS::FIELD>

using IcpBuilder = mrpt::slam::CMetricMapBuilderICP;
using PoseExtrapolator = mrpt::poses::CRobot2DPoseEstimator;
GTSOM_NAV_EXPOSE(IcpLastPoseEst, IcpBuilder, m_lastPoseEst);
GTSOM_NAV_EXPOSE(IcpLastPoseCov, IcpBuilder, m_lastPoseEst_cov);
GTSOM_NAV_EXPOSE(IcpAuxAccumOdometry, IcpBuilder, m_auxAccumOdometry);
GTSOM_NAV_EXPOSE(IcpDistSinceLastIcp, IcpBuilder, m_distSinceLastICP);
GTSOM_NAV_EXPOSE(IcpDistSinceLastInsertion, IcpBuilder, m_distSinceLastInsertion);
GTSOM_NAV_EXPOSE(IcpThereHasBeenAnOdometry, IcpBuilder, m_there_has_been_an_odometry);
GTSOM_NAV_EXPOSE(ExtLastLocTime, PoseExtrapolator, m_last_loc_time);
GTSOM_NAV_EXPOSE(ExtLastLoc, PoseExtrapolator, m_last_loc);
GTSOM_NAV_EXPOSE(ExtLocOdoRef, PoseExtrapolator, m_loc_odo_ref);
GTSOM_NAV_EXPOSE(ExtLastOdoTime, PoseExtrapolator, m_last_odo_time);
GTSOM_NAV_EXPOSE(ExtLastOdo, PoseExtrapolator, m_last_odo);
GTSOM_NAV_EXPOSE(ExtRobotVelLocal, PoseExtrapolator, m_robot_vel_local);
#undef GTSOM_NAV_EXPOSE

template <class Tag, class T>
auto& field(T& object) {
  return object.*member_pointer(Tag{});
}

void write_tpose(std::ostream& os, const mrpt::math::TPose2D& p) {
  io::write_pod(os, p.x);
  io::write_pod(os, p.y);
  io::write_pod(os, p.phi);
}
mrpt::math::TPose2D read_tpose(std::istream& is, const char* what) {
  mrpt::math::TPose2D p;
  p.x = read_finite(is, what);
  p.y = read_finite(is, what);
  p.phi = read_finite(is, what);
  return p;
}

void write_time(std::ostream& os, const std::optional<mrpt::Clock::time_point>& t) {
  io::write_pod<std::uint8_t>(os, t.has_value() ? 1 : 0);
  io::write_pod<std::int64_t>(os, t ? t->time_since_epoch().count() : 0);
}
std::optional<mrpt::Clock::time_point> read_time(std::istream& is, const char* what) {
  const bool has = read_bool(is, what);
  const auto ticks = io::read_pod<std::int64_t>(is, what);
  if (!has) return std::nullopt;
  return mrpt::Clock::time_point(mrpt::Clock::duration(ticks));
}

// A TDist of the builder (its type is private; only its public members are named).
template <class D>
void write_dist(std::ostream& os, const D& d) {
  io::write_pod(os, d.lin);
  io::write_pod(os, d.ang);
  write_tpose(os, d.last_update);
}
template <class D>
void read_dist(std::istream& is, D& d) {
  d.lin = read_finite(is, "icp_slam distance counter");
  d.ang = read_finite(is, "icp_slam distance counter");
  d.last_update = read_tpose(is, "icp_slam distance counter");
}

template <class PointsMap>
void write_points(std::ostream& os, const PointsMap& m) {
  write_array(os, m.getPointsBufferRef_x());
  write_array(os, m.getPointsBufferRef_y());
  write_array(os, m.getPointsBufferRef_z());
}
void read_points(std::istream& is, mrpt::maps::CPointsMap& m, const char* what) {
  constexpr std::uint64_t kMaxPoints = std::uint64_t{1} << 28;
  const auto x = read_array<float>(is, what, kMaxPoints);
  const auto y = read_array<float>(is, what, kMaxPoints);
  const auto z = read_array<float>(is, what, kMaxPoints);
  if (y.size() != x.size() || z.size() != x.size()) corrupt(std::string(what) + ": sizes differ");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i]))
      corrupt(std::string(what) + ": a point is not finite");
  }
  m.clear();
  m.setAllPoints(x, y, z);  // in order: the order shapes the k-d tree built from them
}

}  // namespace

struct GridMapper::Impl {
  GridMapperParams params;
  std::mt19937_64 rng;  // this mapper's own randomness (MCL)

  Grid grid;

  // Scan geometry, fixed by the first scan.
  bool have_geometry = false;
  std::size_t n_rays = 0;
  double angle_min = 0.0, angle_increment = 0.0, range_max = 0.0;
  bool reversed = false;  // angle_increment < 0: rays are stored in increasing angle order
  mrpt::obs::CObservation2DRangeScan grid_scan;  // reused: the grid copies what it needs

  bool started = false;
  Pose2D estimate;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  std::size_t total_steps = 0;

  // Episode statistics.
  std::vector<EpisodeStats> episodes;
  double sum_sq_error = 0.0;

  // IcpSlam.
  std::unique_ptr<mrpt::slam::CMetricMapBuilderICP> icp;
  mrpt::poses::CPose2D icp_odometry;  // absolute odometry as fed to the builder
  std::int64_t tick = 0;              // synthetic clock, strictly increasing per observation

  // ScanToMap: the occupied cells of `grid` as points, keyed by global cell coordinates.
  mrpt::maps::CSimplePointsMap reference;
  struct CellHits {
    std::int64_t key = 0;       // cell_key() of the cell
    double sx = 0.0, sy = 0.0;  // sum of echo positions in the cell, metres
    std::uint64_t n = 0;
    bool in_reference = false;
  };
  // In insertion order: the rebuild walks them in an order that a checkpoint can restore.
  std::vector<CellHits> cell_hits;
  std::unordered_map<std::int64_t, std::size_t> cell_index;  // key -> index in cell_hits
  mrpt::maps::CSimplePointsMap scan_points;
  mrpt::slam::CICP matcher;
  std::size_t steps_since_rebuild = 0;

  // Mcl.
  std::shared_ptr<Grid> prior;
  std::unique_ptr<mrpt::slam::CMonteCarloLocalization2D> mcl;
  mrpt::bayes::CParticleFilter pf;

  Impl(GridMapperParams p, std::uint64_t seed) : params(std::move(p)), rng(seed) {}

  mrpt::Clock::time_point next_time() {
    // A fixed epoch, not the wall clock: runs are reproducible. 10 ms per observation.
    ++tick;
    return mrpt::Clock::time_point(std::chrono::milliseconds(1'000'000 + 10 * tick));
  }

  void configure_grid(const Pose2D& centre) {
    const float h = static_cast<float>(params.initial_half_extent);
    const float cx = static_cast<float>(centre.x), cy = static_cast<float>(centre.y);
    grid.setSize(cx - h, cx + h, cy - h, cy + h, static_cast<float>(params.resolution), 0.5f);
    auto& io = grid.insertionOptions;
    io.maxOccupancyUpdateCertainty = static_cast<float>(params.hit_probability);
    io.maxFreenessUpdateCertainty = 0.0f;        // same as occupancy
    io.considerInvalidRangesAsFreeSpace = true;  // no echo within range: free up to range
    io.wideningBeamsWithDistance = false;
    io.decimation = 1;
  }

  void configure_icp() {
    icp = std::make_unique<mrpt::slam::CMetricMapBuilderICP>();
    icp->setMinLoggingLevel(mrpt::system::LVL_ERROR);
    icp->logging_enable_console_output = false;
    auto& o = icp->ICP_options;
    o.matchAgainstTheGrid = false;  // measured: matching against MRPT's grid never accepted
    o.minICPgoodnessToAccept = params.icp_min_goodness;
    o.localizationLinDistance = params.icp_localization_lin_distance;
    o.localizationAngDistance = params.icp_localization_ang_distance;
    o.insertionLinDistance = params.icp_insertion_lin_distance;
    o.insertionAngDistance = params.icp_insertion_ang_distance;
    mrpt::maps::CSimplePointsMap::TMapDefinition def;
    def.insertionOpts.minDistBetweenLaserPoints =
        static_cast<float>(params.icp_points_fuse_distance);
    def.insertionOpts.fuseWithExisting = params.icp_points_fuse_distance > 0.0;
    def.insertionOpts.isPlanarMap = true;
    o.mapInitializers.clear();
    o.mapInitializers.push_back(mrpt::maps::TMetricMapInitializer::Ptr(
        new mrpt::maps::CSimplePointsMap::TMapDefinition(def)));
    auto& c = icp->ICP_params;
    c.maxIterations = params.icp_max_iterations;
    c.thresholdDist = params.icp_threshold_dist;
    c.thresholdAng = params.icp_threshold_ang;
    c.ALFA = params.icp_alpha;
    c.smallestThresholdDist = params.icp_smallest_threshold_dist;
    c.corresponding_points_decimation = 1;  // 16 rays: every point counts
    icp->options.enableMapUpdating = true;
    icp->initialize();  // again, now that mapInitializers is set
  }

  void configure_scan_to_map() {
    auto& c = matcher.options;
    c.maxIterations = params.icp_max_iterations;
    c.thresholdDist = params.icp_threshold_dist;
    c.thresholdAng = params.icp_threshold_ang;
    c.ALFA = params.icp_alpha;
    c.smallestThresholdDist = params.icp_smallest_threshold_dist;
    c.corresponding_points_decimation = 1;
    matcher.setMinLoggingLevel(mrpt::system::LVL_ERROR);
    matcher.logging_enable_console_output = false;
    reference.insertionOptions.isPlanarMap = true;
  }

  std::int64_t cell_key(int cx, int cy) const {
    // Global integer cell coordinates: stable when the grid grows.
    const double res = grid.getResolution();
    const auto gx = static_cast<std::int64_t>(std::floor(grid.idx2x(cx) / res));
    const auto gy = static_cast<std::int64_t>(std::floor(grid.idx2y(cy) / res));
    // Unsigned arithmetic: shifting a negative coordinate would be undefined.
    return static_cast<std::int64_t>((static_cast<std::uint64_t>(gx) << 32) ^
                                     (static_cast<std::uint64_t>(gy) & 0xffffffffULL));
  }

  bool cell_occupied(int cx, int cy) const {
    if (cx < 0 || cy < 0 || cx >= static_cast<int>(grid.getSizeX()) ||
        cy >= static_cast<int>(grid.getSizeY()))
      return false;
    return grid.getRawMap()[static_cast<std::size_t>(cx) +
                            static_cast<std::size_t>(cy) * grid.getSizeX()] < 0;  // p(free) < .5
  }

  CellHits& hits_of(std::int64_t key) {
    const auto [it, fresh] = cell_index.try_emplace(key, cell_hits.size());
    if (fresh) cell_hits.push_back(CellHits{key, 0.0, 0.0, 0, false});
    return cell_hits[it->second];
  }

  // The reference holds one point per occupied cell: the mean of the echoes that fell in it
  // (not the cell centre, which would put every wall up to half a cell off).
  void update_reference(const RangeScan& s, const Pose2D& at) {
    bool added = false;
    for (std::size_t i = 0; i < n_rays; ++i) {
      const double r = s.ranges[i];
      if (!(r > 0.0 && r < range_max)) continue;
      const double a = at.theta + angle_min + static_cast<double>(i) * angle_increment;
      const double hx = at.x + r * std::cos(a), hy = at.y + r * std::sin(a);
      const int cx = grid.x2idx(hx), cy = grid.y2idx(hy);
      CellHits& h = hits_of(cell_key(cx, cy));
      h.sx += hx;
      h.sy += hy;
      ++h.n;
      if (!h.in_reference && cell_occupied(cx, cy)) {
        h.in_reference = true;
        reference.insertPointFast(static_cast<float>(h.sx / h.n), static_cast<float>(h.sy / h.n),
                                  0.0f);
        added = true;
      }
    }
    // Every so often, rebuild: means move as echoes accumulate, and cells may turn free.
    if (++steps_since_rebuild >= params.icp_reference_rebuild_interval) {
      steps_since_rebuild = 0;
      reference.clear();
      for (auto& h : cell_hits) {
        const double mx = h.sx / h.n, my = h.sy / h.n;
        h.in_reference = cell_occupied(grid.x2idx(mx), grid.y2idx(my));
        if (h.in_reference)
          reference.insertPointFast(static_cast<float>(mx), static_cast<float>(my), 0.0f);
      }
      added = true;
    }
    if (added) reference.mark_as_modified();
  }

  // Returns the pose after matching `s` from the prediction, and whether a match was accepted.
  bool scan_to_map_step(const RangeScan& s, Pose2D& pose, const Eigen::Matrix3d& predicted_cov,
                        Eigen::Matrix3d& match_cov) {
    if (reference.size() < 3) return false;
    scan_points.clear();
    for (std::size_t i = 0; i < n_rays; ++i) {
      const double r = s.ranges[i];
      if (!(r > 0.0 && r < range_max)) continue;
      const double a = angle_min + static_cast<double>(i) * angle_increment;
      scan_points.insertPointFast(static_cast<float>(r * std::cos(a)),
                                  static_cast<float>(r * std::sin(a)), 0.0f);
    }
    scan_points.mark_as_modified();
    if (scan_points.size() < 3) return false;
    const auto& ip = params;
    const double gate_xy =
        ip.icp_gate_sigmas * std::sqrt(predicted_cov(0, 0) + predicted_cov(1, 1)) +
        ip.icp_gate_floor_xy;
    const double gate_theta =
        ip.icp_gate_sigmas * std::sqrt(predicted_cov(2, 2)) + ip.icp_gate_floor_theta;
    // ICP from the prediction first; when that fails, from headings a few predicted standard
    // deviations either side (far points of a scan turned by a few degrees find no
    // correspondence within icp_threshold_dist, so ICP alone cannot undo a turn's error).
    const double sd_theta = std::max(std::sqrt(predicted_cov(2, 2)), 0.02);
    double best_goodness = -1.0;
    mrpt::poses::CPosePDFGaussian best;
    for (unsigned int k = 0; k <= ip.icp_heading_retries; ++k) {
      Pose2D guess = pose;
      if (k > 0) {  // offsets +1, -1, +2, -2, ... standard deviations
        const double step = static_cast<double>((k + 1) / 2) * sd_theta;
        guess.theta = wrap_angle(pose.theta + (k % 2 == 1 ? step : -step));
      }
      mrpt::slam::CICP::TReturnInfo info;
      const auto result = matcher.Align(&reference, &scan_points, to_mrpt(guess), info);
      if (!(info.goodness > ip.icp_min_goodness) || !(info.goodness > best_goodness)) continue;
      mrpt::poses::CPosePDFGaussian g;
      g.copyFrom(*result);
      const Pose2D matched = from_mrpt(g.mean);
      if (std::hypot(matched.x - pose.x, matched.y - pose.y) > gate_xy ||
          std::abs(wrap_angle(matched.theta - pose.theta)) > gate_theta)
        continue;
      best_goodness = info.goodness;
      best = g;
      if (k == 0) break;  // the prediction matched: no retries
    }
    if (best_goodness < 0.0) return false;
    pose = from_mrpt(best.mean);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) match_cov(i, j) = best.cov(i, j);
    return true;
  }

  void configure_mcl(const OccupancyGrid& map) {
    map.validate();
    prior = std::make_shared<Grid>();
    const float x0 = static_cast<float>(map.origin_x), y0 = static_cast<float>(map.origin_y);
    const float r = static_cast<float>(map.resolution);
    prior->setSize(x0, x0 + r * static_cast<float>(map.width), y0,
                   y0 + r * static_cast<float>(map.height), r, 0.5f);
    // setSize may round the size; copy the cells that exist in both.
    const std::size_t w = std::min<std::size_t>(map.width, prior->getSizeX());
    const std::size_t h = std::min<std::size_t>(map.height, prior->getSizeY());
    for (std::size_t row = 0; row < h; ++row)
      for (std::size_t col = 0; col < w; ++col)
        prior->setCell(static_cast<int>(col), static_cast<int>(row),
                       1.0f - map.probability[row * map.width + col]);  // MRPT: p(free)
    configure_mcl_filter();
  }

  // The likelihood model on `prior`, the filter and its options (all from the parameters).
  void configure_mcl_filter() {
    auto& lo = prior->likelihoodOptions;
    lo.likelihoodMethod = mrpt::maps::COccupancyGridMap2D::lmLikelihoodField_Thrun;
    lo.LF_decimation = 1;  // 16 rays: use them all (the default 5 keeps 3)
    lo.LF_stdHit = static_cast<float>(params.mcl_sigma_hit);
    lo.LF_maxCorrsDistance = 0.5f;
    lo.LF_zHit = 0.95f;
    lo.LF_zRandom = 0.05f;
    lo.enableLikelihoodCache = true;

    mcl = std::make_unique<mrpt::slam::CMonteCarloLocalization2D>(params.mcl_particles);
    mcl->options.metricMap = prior;
    mcl->setMinLoggingLevel(mrpt::system::LVL_ERROR);
    mcl->logging_enable_console_output = false;
    pf.setMinLoggingLevel(mrpt::system::LVL_ERROR);
    pf.logging_enable_console_output = false;
    pf.m_options.PF_algorithm = mrpt::bayes::CParticleFilter::pfStandardProposal;
    pf.m_options.resamplingMethod = mrpt::bayes::CParticleFilter::prSystematic;
    pf.m_options.adaptiveSampleSize = false;
    pf.m_options.BETA = 0.5;
  }

  // Reseeds MRPT's process-wide generator from this mapper's own one (caller holds the lock).
  void reseed_mrpt_random() {
    mrpt::random::getRandomGenerator().randomize(static_cast<std::uint32_t>(rng() >> 32));
  }

  void check_scan(const RangeScan& s) {
    const std::size_t n = s.ranges.size();
    require(n >= 2, "RangeScan.ranges must have at least 2 rays, got " + std::to_string(n));
    require(std::isfinite(s.range_max) && s.range_max > 0.0,
            "RangeScan.range_max must be a finite value > 0, got " + std::to_string(s.range_max));
    require(std::isfinite(s.angle_min), "RangeScan.angle_min must be finite");
    require(std::isfinite(s.angle_increment) && s.angle_increment != 0.0,
            "RangeScan.angle_increment must be finite and non-zero");
    require(std::abs(s.angle_increment) * static_cast<double>(n - 1) < 2.0 * kPi,
            "RangeScan: the rays span more than 360 degrees");
    for (std::size_t i = 0; i < n; ++i) {
      const double r = s.ranges[i];
      require(std::isfinite(r) && r >= 0.0 && r <= s.range_max,
              "RangeScan.ranges[" + std::to_string(i) + "] = " + std::to_string(r) +
                  " must be finite and in [0, range_max = " + std::to_string(s.range_max) + "]");
    }
    if (!have_geometry) {
      have_geometry = true;
      n_rays = n;
      angle_min = s.angle_min;
      angle_increment = s.angle_increment;
      range_max = s.range_max;
      reversed = s.angle_increment < 0.0;
      grid.insertionOptions.maxDistanceInsertion = static_cast<float>(range_max);
      return;
    }
    require(n == n_rays, "RangeScan.ranges has " + std::to_string(n) +
                             " rays; this mapper's "
                             "first scan had " +
                             std::to_string(n_rays));
    require(s.angle_min == angle_min && s.angle_increment == angle_increment &&
                s.range_max == range_max,
            "RangeScan: angle_min, angle_increment and range_max must stay those of the first "
            "scan");
  }

  // Fills `o` with the scan in MRPT's convention: ray i at -aperture/2 + i*aperture/(n-1)
  // from the sensor's yaw. `grid_fix` applies the grid's aperture/n spacing work-around.
  void fill_scan(const RangeScan& s, mrpt::obs::CObservation2DRangeScan& o, bool grid_fix) const {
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
    o.sensorPose = mrpt::poses::CPose3D(0, 0, 0, yaw, 0, 0);
    o.sensorLabel = "RANGES";
    for (std::size_t i = 0; i < n; ++i) {
      const double r = s.ranges[reversed ? n - 1 - i : i];
      o.setScanRange(i, static_cast<float>(r));
      o.setScanRangeValidity(i, r < range_max && r > 0.0);  // range_max means no echo
    }
  }

  void insert_into_grid(const RangeScan& s, const Pose2D& at) {
    fill_scan(s, grid_scan, true);
    const mrpt::poses::CPose3D robot(at.x, at.y, 0.0, at.theta, 0.0, 0.0);
    grid.insertObservation(grid_scan, robot);
  }

  std::pair<Pose2D, bool> icp_step(const RangeScan& s, const Odometry& d) {
    // Odometry as an absolute reading (the builder differentiates it itself).
    icp_odometry = icp_odometry + mrpt::poses::CPose2D(d.dx, d.dy, d.dtheta);
    feed_odometry();
    mrpt::poses::CPose2D before;
    latest_icp_pose(before);
    auto obs = mrpt::obs::CObservation2DRangeScan::Create();
    fill_scan(s, *obs, false);
    obs->timestamp = mrpt::Clock::time_point(std::chrono::milliseconds(1'000'000 + 10 * tick));
    icp->processObservation(obs);
    mrpt::poses::CPose2D after;
    latest_icp_pose(after);
    // The estimate changes under a scan only when an ICP match was accepted.
    const bool corrected =
        after.x() != before.x() || after.y() != before.y() || after.phi() != before.phi();
    return {from_mrpt(after), corrected};
  }

  // The builder takes the start scan like any other; its pose filter was just set to the
  // start, so an ICP match there only refines an exact pose (the estimate stays the start).
  void icp_scan_at_known_pose(const RangeScan& s) {
    auto obs = mrpt::obs::CObservation2DRangeScan::Create();
    fill_scan(s, *obs, false);
    obs->timestamp = mrpt::Clock::time_point(std::chrono::milliseconds(1'000'000 + 10 * tick));
    icp->processObservation(obs);
  }

  void feed_odometry() {
    auto odo = mrpt::obs::CObservationOdometry::Create();
    odo->odometry = icp_odometry;
    odo->timestamp = next_time();
    odo->hasVelocities = false;
    icp->processObservation(odo);
  }

  void latest_icp_pose(mrpt::poses::CPose2D& p) const {
    const auto pdf = icp->getCurrentPoseEstimation();
    mrpt::poses::CPose3D mean;
    pdf->getMean(mean);
    p = mrpt::poses::CPose2D(mean);
  }

  Eigen::Matrix3d icp_covariance() const {
    mrpt::poses::CPose3DPDFGaussian g;
    g.copyFrom(*icp->getCurrentPoseEstimation());
    // CPose3D order: x y z yaw pitch roll.
    Eigen::Matrix3d c;
    const int idx[3] = {0, 1, 3};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c(i, j) = g.cov(idx[i], idx[j]);
    return c;
  }

  // Tells ICP-SLAM that the robot now is at `target`: an odometry reading whose increment
  // takes the builder's current estimate to `target` (its pose filter has no setter).
  void icp_teleport(const Pose2D& target) {
    mrpt::poses::CPose2D current;
    latest_icp_pose(current);
    const mrpt::poses::CPose2D jump = to_mrpt(target) - current;  // current^-1 (+) target
    icp_odometry = icp_odometry + jump;
    feed_odometry();
  }

  Pose2D mcl_step(const RangeScan& s, const Odometry& d, Eigen::Matrix3d& out_cov) {
    mrpt::obs::CActionRobotMovement2D act;
    const Eigen::Matrix3d c = increment_covariance(d, params);
    mrpt::math::CMatrixDouble33 mc;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) mc(i, j) = c(i, j);
    act.poseChange = std::make_shared<mrpt::poses::CPosePDFGaussian>(
        mrpt::poses::CPose2D(d.dx, d.dy, d.dtheta), mc);
    act.rawOdometryIncrementReading = mrpt::poses::CPose2D(d.dx, d.dy, d.dtheta);
    act.estimationMethod = mrpt::obs::CActionRobotMovement2D::emOdometry;
    act.timestamp = next_time();
    mrpt::obs::CActionCollection actions;
    actions.insert(act);
    mrpt::obs::CSensoryFrame sf;
    auto obs = mrpt::obs::CObservation2DRangeScan::Create();
    fill_scan(s, *obs, false);
    obs->timestamp = act.timestamp;
    sf.insert(obs);
    {
      std::lock_guard<std::mutex> lock(mrpt_global_random_mutex());
      reseed_mrpt_random();
      pf.executeOn(*mcl, &actions, &sf);
    }
    const auto [cov6, mean] = mcl->getCovarianceAndMean();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out_cov(i, j) = cov6(i, j);
    return from_mrpt(mean);
  }

  void finish_step(const Pose2D* true_pose, MapperUpdate& u) {
    EpisodeStats& e = episodes.back();
    ++e.steps;
    u.position_error = kNaN;
    if (true_pose != nullptr) {
      const double err = std::hypot(u.pose.x - true_pose->x, u.pose.y - true_pose->y);
      u.position_error = err;
      ++e.evaluated_steps;
      sum_sq_error += err * err;
      e.ate = std::sqrt(sum_sq_error / static_cast<double>(e.evaluated_steps));
      e.final_position_error = err;
    }
  }
};

// ---------------------------------------------------------------------------------------

GridMapper::GridMapper(GridMapperParams params, std::uint64_t seed,
                       std::optional<OccupancyGrid> prior_map) {
  params.validate();
  auto impl = std::make_unique<Impl>(std::move(params), seed);
  impl->configure_grid(Pose2D{});
  const LocalizationMode mode = impl->params.mode;
  if (mode == LocalizationMode::Mcl) {
    require(prior_map.has_value(),
            "GridMapper: mode mcl localizes on a map saved earlier; pass prior_map");
    impl->configure_mcl(*prior_map);
  } else {
    require(!prior_map.has_value(),
            "GridMapper: prior_map is used by mode mcl only, not by " + to_string(mode));
  }
  if (mode == LocalizationMode::IcpSlam) impl->configure_icp();
  if (mode == LocalizationMode::ScanToMap) impl->configure_scan_to_map();
  impl_ = std::move(impl);
}

GridMapper::GridMapper(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GridMapper::~GridMapper() = default;
GridMapper::GridMapper(GridMapper&&) noexcept = default;
GridMapper& GridMapper::operator=(GridMapper&&) noexcept = default;

void GridMapper::reset_episode(const Pose2D& start, const RangeScan* scan) {
  require(finite_pose(start), "GridMapper.reset_episode: start pose must be finite");
  Impl& m = *impl_;
  if (scan != nullptr) m.check_scan(*scan);
  const Pose2D s{start.x, start.y, wrap_angle(start.theta)};
  if (!m.started && m.total_steps == 0) {
    m.configure_grid(s);  // centre the first allocation on where the robot is
  }
  switch (m.params.mode) {
    case LocalizationMode::IcpSlam:
      m.icp_teleport(s);
      break;
    case LocalizationMode::Mcl: {
      std::lock_guard<std::mutex> lock(mrpt_global_random_mutex());
      m.reseed_mrpt_random();
      const double sx = m.params.mcl_init_std_xy, st = m.params.mcl_init_std_theta;
      if (sx == 0.0 && st == 0.0) {
        m.mcl->resetDeterministic(mrpt::math::TPose2D(s.x, s.y, s.theta), m.params.mcl_particles);
      } else {
        // Uniform box of the same standard deviation: half-width sqrt(3)*sd.
        const double hx = std::sqrt(3.0) * sx, ht = std::sqrt(3.0) * st;
        m.mcl->resetUniform(s.x - hx, s.x + hx, s.y - hx, s.y + hx, s.theta - ht, s.theta + ht,
                            static_cast<int>(m.params.mcl_particles));
      }
      break;
    }
    default:
      break;
  }
  m.estimate = s;
  m.cov.setZero();
  m.started = true;
  if (scan != nullptr) {
    switch (m.params.mode) {
      case LocalizationMode::IcpSlam:
        m.icp_scan_at_known_pose(*scan);
        [[fallthrough]];
      case LocalizationMode::Odometry:
      case LocalizationMode::GroundTruth:
        m.insert_into_grid(*scan, s);
        break;
      case LocalizationMode::ScanToMap:
        m.insert_into_grid(*scan, s);
        m.update_reference(*scan, s);
        break;
      case LocalizationMode::Mcl:
        break;
    }
  }
  m.episodes.push_back(EpisodeStats{0, 0, kNaN, kNaN});
  m.sum_sq_error = 0.0;
}

MapperUpdate GridMapper::update(const RangeScan& scan, const Odometry& odometry,
                                const Pose2D* true_pose) {
  Impl& m = *impl_;
  if (!m.started) {
    throw std::logic_error("GridMapper.update: call reset_episode(start) first");
  }
  require(
      std::isfinite(odometry.dx) && std::isfinite(odometry.dy) && std::isfinite(odometry.dtheta),
      "GridMapper.update: odometry must be finite");
  if (true_pose != nullptr) {
    require(finite_pose(*true_pose), "GridMapper.update: true_pose must be finite");
  }
  require(m.params.mode != LocalizationMode::GroundTruth || true_pose != nullptr,
          "GridMapper.update: mode ground_truth needs the true pose");
  m.check_scan(scan);  // before any state changes

  MapperUpdate u;
  const Eigen::Matrix3d step_cov = increment_covariance(odometry, m.params);
  switch (m.params.mode) {
    case LocalizationMode::GroundTruth:
      u.pose = {true_pose->x, true_pose->y, wrap_angle(true_pose->theta)};
      m.cov.setZero();
      u.has_covariance = false;
      m.insert_into_grid(scan, u.pose);
      break;
    case LocalizationMode::Odometry:
      m.cov = propagate(m.estimate, odometry, m.cov, step_cov);
      u.pose = compose(m.estimate, odometry);
      u.has_covariance = true;
      m.insert_into_grid(scan, u.pose);
      break;
    case LocalizationMode::IcpSlam: {
      const auto [pose, corrected] = m.icp_step(scan, odometry);
      u.pose = pose;
      // An accepted match brings ICP's own covariance; otherwise the odometry grows it.
      m.cov = corrected ? m.icp_covariance() : propagate(m.estimate, odometry, m.cov, step_cov);
      u.corrected = corrected;
      u.has_covariance = true;
      m.insert_into_grid(scan, u.pose);
      break;
    }
    case LocalizationMode::ScanToMap: {
      Pose2D pose = compose(m.estimate, odometry);
      const Eigen::Matrix3d predicted = propagate(m.estimate, odometry, m.cov, step_cov);
      Eigen::Matrix3d match_cov;
      const bool corrected = m.scan_to_map_step(scan, pose, predicted, match_cov);
      m.cov = corrected ? match_cov : predicted;
      u.pose = pose;
      u.corrected = corrected;
      u.has_covariance = true;
      m.insert_into_grid(scan, u.pose);
      m.update_reference(scan, u.pose);
      break;
    }
    case LocalizationMode::Mcl:
      u.pose = m.mcl_step(scan, odometry, m.cov);
      u.has_covariance = true;
      u.corrected = true;
      break;  // the prior map stays as it was saved
  }
  u.covariance = m.cov;
  m.estimate = u.pose;
  ++m.total_steps;
  m.finish_step(true_pose, u);
  return u;
}

Pose2D GridMapper::pose() const { return impl_->estimate; }
Eigen::Matrix3d GridMapper::covariance() const { return impl_->cov; }
const std::vector<EpisodeStats>& GridMapper::episode_stats() const { return impl_->episodes; }
const GridMapperParams& GridMapper::params() const { return impl_->params; }
std::size_t GridMapper::steps() const { return impl_->total_steps; }

OccupancyGrid GridMapper::occupancy_grid() const {
  const mrpt::maps::COccupancyGridMap2D& g =
      impl_->params.mode == LocalizationMode::Mcl ? *impl_->prior : impl_->grid;
  OccupancyGrid out;
  out.resolution = g.getResolution();
  out.origin_x = g.getXMin();
  out.origin_y = g.getYMin();
  out.width = g.getSizeX();
  out.height = g.getSizeY();
  out.probability.resize(out.width * out.height);
  // Row-major, row 0 at y_min: the same layout. MRPT stores the probability of being free
  // (1 = free, as in an image), hence 1 - value.
  const auto& raw = g.getRawMap();
  for (std::size_t i = 0; i < raw.size() && i < out.probability.size(); ++i)
    out.probability[i] = 1.0f - mrpt::maps::COccupancyGridMap2D::l2p(raw[i]);
  return out;
}

CellCount GridMapper::count_cells(double x, double y, double radius) const {
  require(std::isfinite(x) && std::isfinite(y), "GridMapper.count_cells: the point must be finite");
  require(
      std::isfinite(radius) && radius > 0.0 && radius <= 100.0,
      "GridMapper.count_cells: radius must be in (0, 100] metres, got " + std::to_string(radius));
  const mrpt::maps::COccupancyGridMap2D& g =
      impl_->params.mode == LocalizationMode::Mcl ? *impl_->prior : impl_->grid;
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

MapAccuracy GridMapper::map_accuracy(const std::vector<WallSegment>& walls,
                                     double tolerance) const {
  require(std::isfinite(tolerance) && tolerance >= 0.0,
          "GridMapper.map_accuracy: tolerance must be finite and >= 0");
  for (const auto& w : walls) {
    require(
        std::isfinite(w.x0) && std::isfinite(w.y0) && std::isfinite(w.x1) && std::isfinite(w.y1),
        "GridMapper.map_accuracy: wall coordinates must be finite");
  }
  const mrpt::maps::COccupancyGridMap2D& g =
      impl_->params.mode == LocalizationMode::Mcl ? *impl_->prior : impl_->grid;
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

// ---------------------------------------------------------------------------------------
// Checkpoint. Layout: header (tag, version), payload size, payload, FNV-1a of the payload.
// The payload is written field by field in native byte order, no padding bytes, so that
// equal mappers write equal bytes; its sections follow the order of Impl's members.

void GridMapper::save(std::ostream& os) const {
  const Impl& m = *impl_;
  std::ostringstream out(std::ios::binary);

  // Parameters and the generator.
  io::write_pod<std::uint8_t>(out, static_cast<std::uint8_t>(m.params.mode));
  for_each_param(m.params, [&](const auto& v, const char*) { io::write_pod(out, v); });
  {
    std::ostringstream text;
    text << m.rng;  // the standard's text form: exact
    write_string(out, text.str());
  }
  // Scan geometry.
  io::write_pod<std::uint8_t>(out, m.have_geometry ? 1 : 0);
  io::write_pod<std::uint64_t>(out, m.n_rays);
  for (double v : {m.angle_min, m.angle_increment, m.range_max}) io::write_pod(out, v);
  io::write_pod<std::uint8_t>(out, m.reversed ? 1 : 0);
  // Pose, covariance, counters, statistics.
  io::write_pod<std::uint8_t>(out, m.started ? 1 : 0);
  for (double v : {m.estimate.x, m.estimate.y, m.estimate.theta}) io::write_pod(out, v);
  for (int i = 0; i < 9; ++i) io::write_pod(out, m.cov.data()[i]);
  io::write_pod<std::uint64_t>(out, m.total_steps);
  io::write_pod<std::int64_t>(out, m.tick);
  io::write_pod<std::uint64_t>(out, m.episodes.size());
  for (const EpisodeStats& e : m.episodes) {
    io::write_pod<std::uint64_t>(out, e.steps);
    io::write_pod<std::uint64_t>(out, e.evaluated_steps);
    io::write_pod(out, e.ate);
    io::write_pod(out, e.final_position_error);
  }
  io::write_pod(out, m.sum_sq_error);
  m.grid.save_state(out);

  switch (m.params.mode) {
    case LocalizationMode::ScanToMap: {
      write_points(out, m.reference);
      io::write_pod<std::uint64_t>(out, m.cell_hits.size());
      for (const auto& h : m.cell_hits) {
        io::write_pod(out, h.key);
        io::write_pod(out, h.sx);
        io::write_pod(out, h.sy);
        io::write_pod<std::uint64_t>(out, h.n);
        io::write_pod<std::uint8_t>(out, h.in_reference ? 1 : 0);
      }
      io::write_pod<std::uint64_t>(out, m.steps_since_rebuild);
      break;
    }
    case LocalizationMode::IcpSlam: {
      const IcpBuilder& b = *m.icp;
      for (double v : {m.icp_odometry.x(), m.icp_odometry.y(), m.icp_odometry.phi()})
        io::write_pod(out, v);
      const auto* maps = b.getCurrentlyBuiltMetricMap();
      const auto points = maps->mapByClass<mrpt::maps::CSimplePointsMap>();
      if (maps->maps.size() != 1 || !points) {
        throw std::logic_error("GridMapper.save: the ICP builder's map is not one points map");
      }
      write_points(out, *points);
      const PoseExtrapolator& e = field<IcpLastPoseEst>(b);
      write_time(out, field<ExtLastLocTime>(e));
      write_tpose(out, field<ExtLastLoc>(e));
      write_tpose(out, field<ExtLocOdoRef>(e));
      write_time(out, field<ExtLastOdoTime>(e));
      write_tpose(out, field<ExtLastOdo>(e));
      const auto& vel = field<ExtRobotVelLocal>(e);
      for (double v : {vel.vx, vel.vy, vel.omega}) io::write_pod(out, v);
      const auto& cov = field<IcpLastPoseCov>(b);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) io::write_pod<double>(out, cov(i, j));
      const mrpt::poses::CPose2D& acc = field<IcpAuxAccumOdometry>(b);
      for (double v : {acc.x(), acc.y(), acc.phi()}) io::write_pod(out, v);
      write_dist(out, field<IcpDistSinceLastIcp>(b));
      const auto& ins = field<IcpDistSinceLastInsertion>(b);
      io::write_pod<std::uint64_t>(out, ins.size());
      for (const auto& [label, d] : ins) {
        write_string(out, label);
        write_dist(out, d);
      }
      io::write_pod<std::uint8_t>(out, field<IcpThereHasBeenAnOdometry>(b) ? 1 : 0);
      break;
    }
    case LocalizationMode::Mcl: {
      m.prior->save_state(out);
      const auto& particles = m.mcl->m_particles;
      io::write_pod<std::uint64_t>(out, particles.size());
      for (const auto& part : particles) {
        write_tpose(out, part.d);
        io::write_pod(out, part.log_w);
      }
      break;
    }
    case LocalizationMode::Odometry:
    case LocalizationMode::GroundTruth:
      break;
  }

  const std::string payload = out.str();
  io::write_header(os, kTag, kVersion);
  io::write_pod<std::uint64_t>(os, payload.size());
  os.write(payload.data(), static_cast<std::streamsize>(payload.size()));
  io::write_pod<std::uint64_t>(os, io::fnv1a(payload));
  if (!os) throw std::runtime_error("GridMapper.save: write failed");
}

namespace {

// The payload of a checkpoint, read whole and checked against its checksum.
std::string read_payload(std::istream& is) {
  io::read_header(is, kTag, kVersion);
  const auto size = io::read_pod<std::uint64_t>(is, "payload size");
  if (size > (std::uint64_t{1} << 36)) corrupt("payload size " + std::to_string(size));
  const auto bytes = read_n<char>(is, "payload", size);
  std::string payload(bytes.begin(), bytes.end());
  const auto sum = io::read_pod<std::uint64_t>(is, "checksum");
  if (sum != io::fnv1a(payload)) corrupt("checksum mismatch (the payload was altered)");
  return payload;
}

}  // namespace

GridMapper GridMapper::load(std::istream& is) {
  std::string payload;
  try {
    payload = read_payload(is);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("GridMapper.load: ") + e.what());
  }
  std::istringstream in(payload, std::ios::binary);
  try {
    GridMapperParams params;
    const auto mode = io::read_pod<std::uint8_t>(in, "params");
    if (mode > static_cast<std::uint8_t>(LocalizationMode::Mcl)) corrupt("unknown mode");
    params.mode = static_cast<LocalizationMode>(mode);
    for_each_param(params, [&](auto& v, const char* name) {
      v = io::read_pod<std::decay_t<decltype(v)>>(in, name);
    });
    try {
      params.validate();
    } catch (const std::invalid_argument& e) {
      corrupt(e.what());
    }
    auto impl = std::make_unique<Impl>(params, 0);
    Impl& m = *impl;
    {
      std::istringstream text(read_string(in, "generator state", 1 << 16));
      text >> m.rng;
      if (text.fail()) corrupt("generator state");
    }
    m.configure_grid(Pose2D{});
    switch (params.mode) {
      case LocalizationMode::IcpSlam:
        m.configure_icp();
        break;
      case LocalizationMode::ScanToMap:
        m.configure_scan_to_map();
        break;
      default:
        break;
    }

    m.have_geometry = read_bool(in, "scan geometry");
    const auto n_rays = io::read_pod<std::uint64_t>(in, "scan geometry");
    m.angle_min = read_finite(in, "scan geometry");
    m.angle_increment = read_finite(in, "scan geometry");
    m.range_max = read_finite(in, "scan geometry");
    m.reversed = read_bool(in, "scan geometry");
    if (m.have_geometry) {
      if (n_rays < 2 || n_rays > (1 << 20) || !(m.range_max > 0.0) || m.angle_increment == 0.0 ||
          m.reversed != (m.angle_increment < 0.0)) {
        corrupt("scan geometry");
      }
      m.n_rays = static_cast<std::size_t>(n_rays);
      m.grid.insertionOptions.maxDistanceInsertion = static_cast<float>(m.range_max);
    }

    m.started = read_bool(in, "started");
    m.estimate.x = read_finite(in, "pose");
    m.estimate.y = read_finite(in, "pose");
    m.estimate.theta = read_finite(in, "pose");
    for (int i = 0; i < 9; ++i) m.cov.data()[i] = read_finite(in, "covariance");
    m.total_steps = static_cast<std::size_t>(io::read_pod<std::uint64_t>(in, "steps"));
    m.tick = io::read_pod<std::int64_t>(in, "clock");
    if (m.tick < 0) corrupt("clock");
    const auto n_episodes = io::read_pod<std::uint64_t>(in, "episodes");
    if (n_episodes > payload.size() / 32) corrupt("episode count");
    m.episodes.resize(static_cast<std::size_t>(n_episodes));
    for (EpisodeStats& e : m.episodes) {
      e.steps = static_cast<std::size_t>(io::read_pod<std::uint64_t>(in, "episode stats"));
      e.evaluated_steps =
          static_cast<std::size_t>(io::read_pod<std::uint64_t>(in, "episode stats"));
      e.ate = io::read_pod<double>(in, "episode stats");  // NaN before an evaluated step
      e.final_position_error = io::read_pod<double>(in, "episode stats");
      if (e.evaluated_steps > e.steps) corrupt("episode stats");
    }
    if (m.started != !m.episodes.empty()) corrupt("episodes and the started flag disagree");
    m.sum_sq_error = io::read_pod<double>(in, "episode error sum");
    m.grid.load_state(in, "grid");

    switch (params.mode) {
      case LocalizationMode::ScanToMap: {
        read_points(in, m.reference, "reference points");
        const auto n = io::read_pod<std::uint64_t>(in, "cell echoes");
        if (n > payload.size() / 33) corrupt("count of cell echoes");
        m.cell_hits.reserve(static_cast<std::size_t>(n));
        for (std::uint64_t i = 0; i < n; ++i) {
          Impl::CellHits h;
          h.key = io::read_pod<std::int64_t>(in, "cell echoes");
          h.sx = read_finite(in, "cell echoes");
          h.sy = read_finite(in, "cell echoes");
          h.n = io::read_pod<std::uint64_t>(in, "cell echoes");
          h.in_reference = read_bool(in, "cell echoes");
          if (h.n == 0) corrupt("a cell without echoes");
          if (!m.cell_index.emplace(h.key, m.cell_hits.size()).second) corrupt("duplicate cell");
          m.cell_hits.push_back(h);
        }
        m.steps_since_rebuild =
            static_cast<std::size_t>(io::read_pod<std::uint64_t>(in, "rebuild counter"));
        if (m.steps_since_rebuild >= params.icp_reference_rebuild_interval)
          corrupt("rebuild counter");
        break;
      }
      case LocalizationMode::IcpSlam: {
        IcpBuilder& b = *m.icp;
        const double ox = read_finite(in, "icp odometry"), oy = read_finite(in, "icp odometry");
        m.icp_odometry = mrpt::poses::CPose2D(ox, oy, read_finite(in, "icp odometry"));
        const auto points =
            b.getCurrentlyBuiltMetricMap()->mapByClass<mrpt::maps::CSimplePointsMap>();
        if (!points) throw std::logic_error("the ICP builder has no points map");
        read_points(in, *points, "icp_slam points map");
        PoseExtrapolator& e = field<IcpLastPoseEst>(b);
        field<ExtLastLocTime>(e) = read_time(in, "icp_slam pose extrapolator");
        field<ExtLastLoc>(e) = read_tpose(in, "icp_slam pose extrapolator");
        field<ExtLocOdoRef>(e) = read_tpose(in, "icp_slam pose extrapolator");
        field<ExtLastOdoTime>(e) = read_time(in, "icp_slam pose extrapolator");
        field<ExtLastOdo>(e) = read_tpose(in, "icp_slam pose extrapolator");
        auto& vel = field<ExtRobotVelLocal>(e);
        vel.vx = read_finite(in, "icp_slam velocity");
        vel.vy = read_finite(in, "icp_slam velocity");
        vel.omega = read_finite(in, "icp_slam velocity");
        auto& cov = field<IcpLastPoseCov>(b);
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) cov(i, j) = read_finite(in, "icp_slam covariance");
        const double ax = read_finite(in, "icp_slam odometry sum");
        const double ay = read_finite(in, "icp_slam odometry sum");
        field<IcpAuxAccumOdometry>(b) =
            mrpt::poses::CPose2D(ax, ay, read_finite(in, "icp_slam odometry sum"));
        read_dist(in, field<IcpDistSinceLastIcp>(b));
        auto& ins = field<IcpDistSinceLastInsertion>(b);
        ins.clear();
        const auto n = io::read_pod<std::uint64_t>(in, "icp_slam sensors");
        if (n > 1024) corrupt("count of icp_slam sensors");
        for (std::uint64_t i = 0; i < n; ++i) {
          const std::string label = read_string(in, "icp_slam sensor label", 1024);
          if (ins.count(label) != 0) corrupt("duplicate icp_slam sensor label");
          read_dist(in, ins[label]);
        }
        field<IcpThereHasBeenAnOdometry>(b) = read_bool(in, "icp_slam odometry flag");
        break;
      }
      case LocalizationMode::Mcl: {
        m.prior = std::make_shared<Grid>();
        m.prior->load_state(in, "prior map");
        m.configure_mcl_filter();
        const auto n = io::read_pod<std::uint64_t>(in, "particles");
        if (n != params.mcl_particles) corrupt("particle count differs from mcl_particles");
        auto& particles = m.mcl->m_particles;
        particles.resize(static_cast<std::size_t>(n));
        for (auto& part : particles) {
          part.d = read_tpose(in, "particles");
          part.log_w = io::read_pod<double>(in, "particles");
          if (std::isnan(part.log_w)) corrupt("a particle weight is NaN");
        }
        break;
      }
      case LocalizationMode::Odometry:
      case LocalizationMode::GroundTruth:
        break;
    }
    if (in.peek() != std::char_traits<char>::eof()) corrupt("bytes left over after the state");
    return GridMapper(std::move(impl));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("GridMapper.load: ") + e.what());
  } catch (const std::logic_error& e) {  // MRPT's and ours: an inconsistent checkpoint
    throw std::runtime_error(std::string("GridMapper.load: checkpoint corrupt: ") + e.what());
  }
}

}  // namespace gtsom_nav
