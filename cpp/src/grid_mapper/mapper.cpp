// GridMapper's steps: construction, episode starts, updates and the accessors.
#include <cmath>
#include <string>

#include "grid_mapper/impl.hpp"

namespace gtsom_nav {

using namespace grid_mapper;

void GridMapper::Impl::finish_step(const Pose2D* true_pose, MapperUpdate& u) {
  MapperEpisodeRecord& e = episodes.back();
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

GridMapper::GridMapper(GridMapperParams params, std::uint64_t seed,
                       std::optional<OccupancyGrid> prior_map) {
  params.validate();
  auto impl = std::make_unique<Impl>(std::move(params), seed);
  impl->configure_grid(Pose2D{});
  const LocalizationMode mode = impl->params.mode;
  if (mode == LocalizationMode::mcl) {
    require(prior_map.has_value(),
            "GridMapper: mode mcl localizes on a map saved earlier; pass prior_map");
    impl->configure_mcl(*prior_map);
  } else {
    if (prior_map.has_value()) {
      detail::fail("GridMapper: prior_map is used by mode mcl only, not by ", to_string(mode));
    }
  }
  if (mode == LocalizationMode::icp_slam) impl->configure_icp();
  if (mode == LocalizationMode::scan_to_map) impl->configure_scan_to_map();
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
  const bool fresh = !m.started && m.total_steps == 0;
  m.check_reach(s, m.sensor_range(scan), fresh, "GridMapper.reset_episode", "the start pose");
  if (scan != nullptr) m.adopt_geometry(*scan);
  if (fresh) m.configure_grid(s);  // centre the first allocation on where the robot is
  switch (m.params.mode) {
    case LocalizationMode::icp_slam:
      m.icp_teleport(s);
      break;
    case LocalizationMode::mcl:
      m.mcl_reset(s);
      break;
    default:
      break;
  }
  m.estimate = s;
  m.cov.setZero();
  m.started = true;
  if (scan != nullptr) {
    switch (m.params.mode) {
      case LocalizationMode::icp_slam:
        m.icp_scan_at_known_pose(*scan);
        [[fallthrough]];
      case LocalizationMode::odometry:
      case LocalizationMode::ground_truth:
        m.insert_into_grid(*scan, s);
        break;
      case LocalizationMode::scan_to_map:
        m.insert_into_grid(*scan, s);
        m.update_reference(*scan, s);
        break;
      case LocalizationMode::mcl:
        break;
    }
  }
  m.episodes.push_back(MapperEpisodeRecord{0, 0, kNaN, kNaN});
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
  require(m.params.mode != LocalizationMode::ground_truth || true_pose != nullptr,
          "GridMapper.update: mode ground_truth needs the true pose");
  m.check_scan(scan);  // before any state changes
  m.check_reach(compose(m.estimate, odometry), m.sensor_range(&scan), false, "GridMapper.update",
                "the odometry");
  m.adopt_geometry(scan);

  MapperUpdate u;
  const Eigen::Matrix3d step_cov = increment_covariance(odometry, m.params);
  switch (m.params.mode) {
    case LocalizationMode::ground_truth:
      u.pose = {true_pose->x, true_pose->y, wrap_angle(true_pose->theta)};
      m.cov.setZero();
      u.has_covariance = false;
      m.insert_into_grid(scan, u.pose);
      break;
    case LocalizationMode::odometry:
      m.cov = propagate(m.estimate, odometry, m.cov, step_cov);
      u.pose = compose(m.estimate, odometry);
      u.has_covariance = true;
      m.insert_into_grid(scan, u.pose);
      break;
    case LocalizationMode::icp_slam: {
      const auto [pose, corrected] = m.icp_step(scan, odometry);
      u.pose = pose;
      // An accepted match brings ICP's own covariance; otherwise the odometry grows it.
      m.cov = corrected ? m.icp->match_cov : propagate(m.estimate, odometry, m.cov, step_cov);
      u.corrected = corrected;
      u.has_covariance = true;
      m.insert_into_grid(scan, u.pose);
      break;
    }
    case LocalizationMode::scan_to_map: {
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
    case LocalizationMode::mcl:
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
const std::vector<MapperEpisodeRecord>& GridMapper::episode_records() const {
  return impl_->episodes;
}
const GridMapperParams& GridMapper::params() const { return impl_->params; }
std::size_t GridMapper::steps() const { return impl_->total_steps; }

}  // namespace gtsom_nav
