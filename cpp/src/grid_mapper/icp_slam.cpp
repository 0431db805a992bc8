// icp_slam: ICP-SLAM from MRPT's public API (CICP + a CSimplePointsMap of raw scan points),
// following the algorithm of MRPT's CMetricMapBuilderICP (see grid_mapper::IcpSlam in
// impl.hpp). Every piece of state is a member of IcpSlam, so the checkpoint stores it exactly
// (checkpoint.cpp) and nothing depends on an MRPT release's private fields.
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPosePDFGaussian.h>

#include <algorithm>
#include <cmath>

#include "grid_mapper/impl.hpp"

namespace gtsom_nav {

namespace grid_mapper {

void IcpSlam::Dist::update_distances(const mrpt::poses::CPose2D& p) {
  const mrpt::poses::CPose2D d = p - mrpt::poses::CPose2D(last_update);
  lin = d.norm();
  ang = std::abs(d.phi());
}

void IcpSlam::Dist::update_pose(const mrpt::poses::CPose2D& p) {
  last_update = p.asTPose();
  lin = 0.0;
  ang = 0.0;
}

void IcpSlam::configure(const GridMapperParams& params) {
  set_icp_options(icp, params);
  auto& o = points.insertionOptions;
  o.minDistBetweenLaserPoints = static_cast<float>(params.icp_points_fuse_distance);
  o.fuseWithExisting = params.icp_points_fuse_distance > 0.0;
  o.isPlanarMap = true;
}

bool IcpSlam::latest_pose(mrpt::poses::CPose2D& out) const {
  if (!has_odometry && !has_localization) {
    out = mrpt::poses::CPose2D(0, 0, 0);
    return false;
  }
  const bool odometry_newer =
      has_odometry && (!has_localization || odometry_tick > localization_tick);
  out = odometry_newer ? last_localization + (odometry - localization_odometry) : last_localization;
  return true;
}

void IcpSlam::feed_odometry(const mrpt::poses::CPose2D& reading, std::int64_t tick) {
  odometry_since_icp = true;
  mrpt::poses::CPose2D before;
  const bool before_valid = latest_pose(before);
  odometry = reading;
  odometry_tick = tick;
  has_odometry = true;
  if (before_valid) {
    mrpt::poses::CPose2D after;
    latest_pose(after);
    since_icp.update_distances(after);
    if (has_insertion) since_insertion.update_distances(after);
  }
}

bool IcpSlam::process_scan(const mrpt::obs::CObservation2DRangeScan& scan, std::int64_t tick,
                           const GridMapperParams& params) {
  // The prediction: scans share the tick of the odometry before them, so there is nothing to
  // extrapolate.
  mrpt::poses::CPose2D predicted;
  latest_pose(predicted);
  since_icp.update_distances(predicted);
  if (has_insertion) since_insertion.update_distances(predicted);

  const bool skip_icp = odometry_since_icp &&
                        since_icp.lin < std::min(params.icp_localization_lin_distance,
                                                 params.icp_insertion_lin_distance) &&
                        since_icp.ang < std::min(params.icp_localization_ang_distance,
                                                 params.icp_insertion_ang_distance);

  bool can_do_icp = false;
  bool accepted = false;
  if (!skip_icp) {
    odometry_since_icp = false;
    mrpt::maps::CSimplePointsMap sensed;
    sensed.insertionOptions.minDistBetweenLaserPoints = 0.02f;
    sensed.insertionOptions.also_interpolate = false;
    can_do_icp = sensed.insertObservation(scan);
    if (points.empty()) can_do_icp = false;
    if (can_do_icp) {
      mrpt::slam::CICP::TReturnInfo info;
      const auto result = icp.Align(&points, &sensed, predicted, info);
      if (info.goodness > params.icp_min_goodness) {
        accepted = true;
        mrpt::poses::CPosePDFGaussian g;
        g.copyFrom(*result);
        last_localization = g.mean;
        localization_tick = tick;
        has_localization = true;
        if (has_odometry) localization_odometry = odometry;  // no velocities: no extrapolation
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) match_cov(i, j) = g.cov(i, j);
        since_icp.update_pose(g.mean);
      }
      mrpt::poses::CPose2D current;
      latest_pose(current);
      since_icp.update_distances(current);
      if (has_insertion) since_insertion.update_distances(current);
    }
  }

  // Insertion: far enough from the last one and the match (if tried) accepted; the first scan
  // and every scan while the map is empty.
  bool insert = !has_insertion || ((!can_do_icp || accepted) &&
                                   (since_insertion.lin >= params.icp_insertion_lin_distance ||
                                    since_insertion.ang >= params.icp_insertion_ang_distance));
  if (points.empty()) insert = true;
  if (insert) {
    mrpt::poses::CPose2D current;
    latest_pose(current);
    has_insertion = true;
    since_icp.update_pose(current);
    since_insertion.update_pose(current);
    points.insertObservation(scan, mrpt::poses::CPose3D(current));
  }
  return accepted;
}

}  // namespace grid_mapper

using namespace grid_mapper;

void GridMapper::Impl::configure_icp() {
  icp = std::make_unique<grid_mapper::IcpSlam>();
  icp->configure(params);
}

std::pair<Pose2D, bool> GridMapper::Impl::icp_step(const RangeScan& s, const Odometry& d) {
  // Odometry as an absolute reading, differenced by the pose bookkeeping.
  icp->feed_odometry(icp->odometry + mrpt::poses::CPose2D(d.dx, d.dy, d.dtheta), ++tick);
  mrpt::poses::CPose2D before;
  icp->latest_pose(before);
  fill_scan(s, grid_scan, false);
  icp->process_scan(grid_scan, tick, params);
  mrpt::poses::CPose2D after;
  icp->latest_pose(after);
  // The estimate changes under a scan only when an ICP match was accepted.
  const bool corrected =
      after.x() != before.x() || after.y() != before.y() || after.phi() != before.phi();
  return {grid_mapper::from_mrpt(after), corrected};
}

// The start scan is taken like any other; the pose was just set to the start, so an ICP match
// there only refines an exact pose (the mapper's estimate stays the start).
void GridMapper::Impl::icp_scan_at_known_pose(const RangeScan& s) {
  fill_scan(s, grid_scan, false);
  icp->process_scan(grid_scan, tick, params);
}

// The robot now is at `target`: an odometry reading whose increment takes the current
// estimate to `target`.
void GridMapper::Impl::icp_teleport(const Pose2D& target) {
  mrpt::poses::CPose2D current;
  icp->latest_pose(current);
  const mrpt::poses::CPose2D jump = grid_mapper::to_mrpt(target) - current;
  icp->feed_odometry(icp->odometry + jump, ++tick);
}

}  // namespace gtsom_nav
