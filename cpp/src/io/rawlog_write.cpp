// write_rawlog and write_simplemap: scans and odometry into an MRPT rawlog, in either of its two
// layouts, and scans at poses into a simplemap (the reading: rawlog.cpp).
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <stdexcept>

#include "detail/require.hpp"
#include "gtsom_nav/rawlog.hpp"
#include "io/rawlog_walk.hpp"

namespace gtsom_nav {

namespace {

// Our scan as MRPT's: rays right to left over the aperture, the sensor's yaw at its centre.
mrpt::obs::CObservation2DRangeScan::Ptr to_mrpt_scan(const RangeScan& s) {
  const std::size_t rays = s.ranges.size();
  auto scan = mrpt::obs::CObservation2DRangeScan::Create();
  const double inc = std::abs(s.angle_increment);
  const double aperture = inc * static_cast<double>(rays - 1);
  const bool ccw = s.angle_increment > 0.0;
  const double first = ccw ? s.angle_min : s.angle_min + s.angle_increment * double(rays - 1);
  scan->resizeScan(rays);
  scan->aperture = static_cast<float>(aperture);
  scan->rightToLeft = true;
  scan->maxRange = static_cast<float>(s.range_max);
  scan->sensorPose = mrpt::poses::CPose3D(s.sensor_pose.x, s.sensor_pose.y, 0.0,
                                          s.sensor_pose.theta + first + aperture / 2.0, 0, 0);
  for (std::size_t k = 0; k < rays; ++k) {
    const std::size_t j = ccw ? k : rays - 1 - k;
    scan->setScanRange(k, static_cast<float>(s.ranges[j]));
    scan->setScanRangeValidity(k, s.valid.empty() || s.valid[j] != 0);
  }
  return scan;
}

}  // namespace

void write_rawlog(const std::string& path, const std::string& layout,
                  const std::vector<RangeScan>& scans, const std::vector<std::int64_t>& stamps_ns,
                  const std::vector<Pose2D>& odometry,
                  const std::vector<std::uint8_t>& with_odometry, const std::string& label) {
  using detail::fail;
  using detail::require;
  require(layout == "actions" || layout == "observations", "write_rawlog: layout must be ",
          "'actions' or 'observations', got '", layout, "'");
  const std::size_t n = scans.size();
  require(stamps_ns.size() == n && odometry.size() == n &&
              (with_odometry.empty() || with_odometry.size() == n),
          "write_rawlog: stamps_ns, odometry and with_odometry need one entry per scan");
  auto stamp = [](std::int64_t ns) {
    return mrpt::Clock::time_point(mrpt::Clock::duration(ns / 100 + rawlog::kUnixEpochTicks));
  };
  mrpt::io::CFileOutputStream file;
  if (!file.open(path)) throw std::runtime_error("write_rawlog: cannot write " + path);
  auto out = mrpt::serialization::archiveFrom(file);
  for (std::size_t i = 0; i < n; ++i) {
    const RangeScan& s = scans[i];
    const std::size_t rays = s.ranges.size();
    require(rays >= 2, "write_rawlog: scan ", i, " has fewer than 2 rays");
    const bool odo = with_odometry.empty() || with_odometry[i] != 0;
    const mrpt::poses::CPose2D pose(odometry[i].x, odometry[i].y, odometry[i].theta);
    if (layout == "actions" && i > 0 && odo) {
      const mrpt::poses::CPose2D prev(odometry[i - 1].x, odometry[i - 1].y, odometry[i - 1].theta);
      mrpt::obs::CActionRobotMovement2D mov;
      mrpt::obs::CActionRobotMovement2D::TMotionModelOptions opts;
      mov.computeFromOdometry(pose - prev, opts);
      mov.timestamp = stamp(stamps_ns[i]);
      mrpt::obs::CActionCollection acts;
      acts.insert(mov);
      out << acts;
    }
    if (layout == "observations" && odo) {
      mrpt::obs::CObservationOdometry o;
      o.odometry = pose;
      o.timestamp = stamp(stamps_ns[i]);
      o.sensorLabel = "ODOMETRY";
      out << o;
    }
    auto scan = to_mrpt_scan(s);
    scan->sensorLabel = label;
    scan->timestamp = stamp(stamps_ns[i]);
    if (layout == "actions") {
      mrpt::obs::CSensoryFrame sf;
      sf.insert(scan);
      out << sf;
    } else {
      out << *scan;
    }
  }
}

void write_simplemap(const std::string& path, const std::vector<RangeScan>& scans,
                     const std::vector<Pose2D>& poses) {
  using detail::require;
  require(scans.size() == poses.size(),
          "write_simplemap: scans and poses need one entry each, got ", scans.size(), " and ",
          poses.size());
  mrpt::maps::CSimpleMap sm;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    require(scans[i].ranges.size() >= 2, "write_simplemap: scan ", i, " has fewer than 2 rays");
    auto sf = mrpt::obs::CSensoryFrame::Create();
    sf->insert(to_mrpt_scan(scans[i]));
    auto pdf = mrpt::poses::CPose3DPDFGaussian::Create();
    pdf->mean = mrpt::poses::CPose3D(poses[i].x, poses[i].y, 0.0, poses[i].theta, 0.0, 0.0);
    sm.insert(pdf, sf);
  }
  mrpt::io::CFileOutputStream file;
  if (!file.open(path)) throw std::runtime_error("write_simplemap: cannot write " + path);
  auto out = mrpt::serialization::archiveFrom(file);
  out << sm;
}

}  // namespace gtsom_nav
