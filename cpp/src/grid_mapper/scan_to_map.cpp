// scan_to_map: scan-to-map ICP (MRPT's CICP) against a points map of the occupied cells of
// the mapper's own grid, from the odometry prediction, gated and retried at other headings.
#include <mrpt/poses/CPosePDFGaussian.h>

#include <algorithm>
#include <cmath>

#include "grid_mapper/impl.hpp"

namespace gtsom_nav {

using namespace grid_mapper;

void grid_mapper::set_icp_options(mrpt::slam::CICP& icp, const GridMapperParams& params) {
  auto& c = icp.options;
  c.maxIterations = params.icp_max_iterations;
  c.thresholdDist = params.icp_threshold_dist;
  c.thresholdAng = params.icp_threshold_ang;
  c.ALFA = params.icp_alpha;
  c.smallestThresholdDist = params.icp_smallest_threshold_dist;
  c.corresponding_points_decimation = params.icp_decimation;
  icp.setMinLoggingLevel(mrpt::system::LVL_ERROR);
  icp.logging_enable_console_output = false;
}

void GridMapper::Impl::configure_scan_to_map() {
  set_icp_options(matcher, params);
  reference.insertionOptions.isPlanarMap = true;
  // Buckets of at least the first correspondence distance: most queries end in the first ring.
  reference.set_bucket_size(std::max(2.0 * params.resolution, params.icp_threshold_dist));
}

std::int64_t GridMapper::Impl::cell_key(int cx, int cy) const {
  // Global integer cell coordinates: stable when the grid grows.
  const double res = grid.getResolution();
  const auto gx = static_cast<std::int64_t>(std::floor(grid.idx2x(cx) / res));
  const auto gy = static_cast<std::int64_t>(std::floor(grid.idx2y(cy) / res));
  // Unsigned arithmetic: shifting a negative coordinate would be undefined.
  return static_cast<std::int64_t>((static_cast<std::uint64_t>(gx) << 32) ^
                                   (static_cast<std::uint64_t>(gy) & 0xffffffffULL));
}

bool GridMapper::Impl::cell_occupied(int cx, int cy) const {
  if (cx < 0 || cy < 0 || cx >= static_cast<int>(grid.getSizeX()) ||
      cy >= static_cast<int>(grid.getSizeY()))
    return false;
  return grid.getRawMap()[static_cast<std::size_t>(cx) +
                          static_cast<std::size_t>(cy) * grid.getSizeX()] < 0;  // p(free) < .5
}

std::pair<std::size_t, bool> grid_mapper::CellTable::find_or_insert(std::int64_t key,
                                                                    std::size_t fresh) {
  const auto k = static_cast<std::uint64_t>(key);
  const std::uint64_t hi = k >> 32, lo = k & 0xffffffffULL;
  const std::uint64_t tile_key = ((hi >> kBits) << 32) | (lo >> kBits);
  if (last_tile_ < 0 || tile_key != last_key_) {
    const auto [it, added] =
        tile_of_.try_emplace(tile_key, static_cast<std::uint32_t>(slots_.size() >> (2 * kBits)));
    if (added) slots_.resize(slots_.size() + (std::size_t{1} << (2 * kBits)), -1);
    last_key_ = tile_key;
    last_tile_ = it->second;
  }
  const std::uint64_t mask = (std::uint64_t{1} << kBits) - 1;
  std::int32_t& slot = slots_[(static_cast<std::size_t>(last_tile_) << (2 * kBits)) +
                              static_cast<std::size_t>(((hi & mask) << kBits) | (lo & mask))];
  if (slot >= 0) return {static_cast<std::size_t>(slot), false};
  slot = static_cast<std::int32_t>(fresh);
  return {fresh, true};
}

void grid_mapper::CellTable::clear() {
  tile_of_.clear();
  slots_.clear();
  last_tile_ = -1;
}

GridMapper::Impl::CellHits& GridMapper::Impl::hits_of(std::int64_t key) {
  const auto [index, fresh] = cell_index.find_or_insert(key, cell_hits.size());
  if (fresh) cell_hits.push_back(CellHits{key, 0.0, 0.0, 0, false});
  return cell_hits[index];
}

// The reference holds one point per occupied cell: the mean of the echoes that fell in it
// (not the cell centre, which would put every wall up to half a cell off).
void GridMapper::Impl::update_reference(const RangeScan& s, const Pose2D& at) {
  bool added = false;
  const Pose2D& sp = s.sensor_pose;
  const double c = std::cos(at.theta), sn = std::sin(at.theta);
  // The sensor's origin and heading in the world (exactly `at` for a zero sensor pose).
  const double ox = at.x + (c * sp.x - sn * sp.y), oy = at.y + (sn * sp.x + c * sp.y);
  const double heading = at.theta + sp.theta;
  for (std::size_t i = 0; i < n_rays; ++i) {
    if (!ray_is_echo(s, i)) continue;
    const double r = s.ranges[i];
    const double a = heading + angle_min + static_cast<double>(i) * angle_increment;
    const double hx = ox + r * std::cos(a), hy = oy + r * std::sin(a);
    const int cx = grid.x2idx(hx), cy = grid.y2idx(hy);
    CellHits& h = hits_of(cell_key(cx, cy));
    h.sx += hx;
    h.sy += hy;
    ++h.n;
    if (!h.in_reference && cell_occupied(cx, cy)) {
      h.in_reference = true;
      reference.add(static_cast<float>(h.sx / h.n), static_cast<float>(h.sy / h.n));
      added = true;
    }
  }
  // Every so often, rebuild: means move as echoes accumulate, and cells may turn free.
  if (++steps_since_rebuild >= params.icp_reference_rebuild_interval) {
    steps_since_rebuild = 0;
    reference.reset();
    for (auto& h : cell_hits) {
      const double mx = h.sx / h.n, my = h.sy / h.n;
      h.in_reference = cell_occupied(grid.x2idx(mx), grid.y2idx(my));
      if (h.in_reference) reference.add(static_cast<float>(mx), static_cast<float>(my));
    }
    reference.pack();  // the buckets' points together in memory
    added = true;
  }
  if (added) reference.mark_as_modified();
}

Eigen::Vector2d GridMapper::Impl::echo_in_robot(const RangeScan& s, std::size_t i) const {
  const double r = s.ranges[i];
  const Pose2D& sp = s.sensor_pose;
  if (sp.x == 0.0 && sp.y == 0.0 && sp.theta == 0.0) {  // the simulator's sensor, as always
    const double a = angle_min + static_cast<double>(i) * angle_increment;
    return {r * std::cos(a), r * std::sin(a)};
  }
  const double a = sp.theta + angle_min + static_cast<double>(i) * angle_increment;
  return {sp.x + r * std::cos(a), sp.y + r * std::sin(a)};
}

// Returns the pose after matching `s` from the prediction, and whether a match was accepted.
bool GridMapper::Impl::scan_to_map_step(const RangeScan& s, Pose2D& pose,
                                        const Eigen::Matrix3d& predicted_cov,
                                        Eigen::Matrix3d& match_cov) {
  if (reference.size() < 3) return false;
  scan_points.clear();
  for (std::size_t i = 0; i < n_rays; ++i) {
    if (!ray_is_echo(s, i)) continue;  // no returns and no echoes: nothing to match
    const Eigen::Vector2d p = echo_in_robot(s, i);
    scan_points.insertPointFast(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f);
  }
  scan_points.mark_as_modified();
  if (scan_points.size() < 3) return false;
  const auto& ip = params;
  const double gate_xy = ip.icp_gate_sigmas * std::sqrt(predicted_cov(0, 0) + predicted_cov(1, 1)) +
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

}  // namespace gtsom_nav
