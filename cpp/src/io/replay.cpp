// The accuracy reference and our side of it (rawlog.hpp): MRPT's CMetricMapBuilderICP over a
// rawlog as MRPT's icp-slam application runs it, and a scan log replayed through a GridMapper.
#include <mrpt/config/CConfigFile.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/slam/CMetricMapBuilderICP.h>

#include <chrono>
#include <fstream>
#include <memory>

#include "detail/angles.hpp"
#include "detail/require.hpp"
#include "gtsom_nav/rawlog.hpp"
#include "io/rawlog_walk.hpp"

namespace gtsom_nav {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Pose2D pose_of(const mrpt::slam::CMetricMapBuilderICP& b) {
  const mrpt::poses::CPose3D p = b.getCurrentPoseEstimation()->getMeanVal();
  return {p.x(), p.y(), detail::wrap_angle(p.yaw())};
}

bool has_scan(const mrpt::obs::CSensoryFrame& sf, const std::string& label) {
  for (const auto& o : sf)
    if (o && IS_CLASS(*o, mrpt::obs::CObservation2DRangeScan) && o->sensorLabel == label)
      return true;
  return false;
}

}  // namespace

TimedTrajectory mrpt_icp_slam_trajectory(const std::string& path, const std::string& ini_path,
                                         const std::string& scan_label) {
  using detail::fail;
  // read_rawlog_scans refuses what the reference must not run on either (no scans, changing
  // geometry, timestamps going backwards, missing odometry), with the same messages.
  const RawlogScans scans = read_rawlog_scans(path, scan_label);
  {
    std::ifstream probe(ini_path);
    if (!probe) fail(ini_path, ": cannot open the ICP-SLAM configuration");
  }
  mrpt::slam::CMetricMapBuilderICP builder;
  {
    mrpt::config::CConfigFile ini(ini_path);
    builder.ICP_options.loadFromConfigFile(ini, "MappingApplication");
    builder.ICP_params.loadFromConfigFile(ini, "ICP");
  }
  if (builder.ICP_options.mapInitializers.size() == 0)
    fail(ini_path, ": [MappingApplication] defines no map (e.g. pointsMap_count=1)");
  builder.initialize();  // builds the maps of mapInitializers (the ini's points map)
  builder.setMinLoggingLevel(mrpt::system::LVL_ERROR);
  builder.logging_enable_console_output = false;

  mrpt::obs::CRawlog log;
  rawlog::load(path, log);
  TimedTrajectory out;
  out.poses.reserve(scans.stamps_ns.size());
  const std::string& label = scans.scan_label;
  mrpt::obs::CActionCollection pending;  // the actions since the last sensory frame
  auto reference_step = [&](std::size_t i) {
    switch (log.getType(i)) {
      case mrpt::obs::CRawlog::etActionCollection:
        pending = *log.getAsAction(i);  // a copy: the stamps below are set on it

        break;
      case mrpt::obs::CRawlog::etSensoryFrame: {
        const auto sf = log.getAsObservations(i);
        // MRPT's builder asserts that every odometry action has a timestamp (FIELD_NOTES);
        // localization_demo.rawlog's have none: they get the time of the frame they precede.
        for (std::size_t k = 0; k < pending.size(); ++k) {
          auto* mov = dynamic_cast<mrpt::obs::CActionRobotMovement2D*>(pending.get(k).get());
          if (mov != nullptr && mov->timestamp == INVALID_TIMESTAMP && !sf->empty())
            mov->timestamp = (*sf->begin())->timestamp;
        }
        const auto t0 = std::chrono::steady_clock::now();
        builder.processActionObservation(pending, *sf);
        const double dt = seconds_since(t0);
        pending.clear();
        if (has_scan(*sf, label)) {
          out.poses.push_back(pose_of(builder));
          out.seconds.push_back(dt);
        }
        break;
      }
      case mrpt::obs::CRawlog::etObservation: {
        const auto obs = log.getAsObservation(i);
        const auto t0 = std::chrono::steady_clock::now();
        builder.processObservation(obs);
        const double dt = seconds_since(t0);
        if (obs && IS_CLASS(*obs, mrpt::obs::CObservation2DRangeScan) &&
            obs->sensorLabel == label) {
          out.poses.push_back(pose_of(builder));
          out.seconds.push_back(dt);
        }
        break;
      }
      default:
        break;
    }
  };
  for (std::size_t i = 0; i < log.size(); ++i) {
    try {
      reference_step(i);
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::exception& e) {
      fail(path, ": entry ", i, ": MRPT's ICP-SLAM failed (", rawlog::printable(e.what()), ")");
    }
  }
  if (out.poses.size() != scans.stamps_ns.size())
    fail(path, ": MRPT's ICP-SLAM saw ", out.poses.size(), " scans, the reader ",
         scans.stamps_ns.size());
  return out;
}

TimedTrajectory replay_scans(const GridMapperParams& params, const std::vector<RangeScan>& scans,
                             const std::vector<Odometry>& increments, const Pose2D& start) {
  detail::require(!scans.empty(), "replay_scans: no scans");
  detail::require(increments.size() == scans.size(), "replay_scans: ", increments.size(),
                  " odometry increments for ", scans.size(), " scans (one per scan)");
  GridMapper mapper(params, kDefaultSeed);
  TimedTrajectory out;
  out.poses.reserve(scans.size());
  out.seconds.reserve(scans.size());
  auto t0 = std::chrono::steady_clock::now();
  mapper.reset_episode(start, &scans[0]);
  out.seconds.push_back(seconds_since(t0));
  out.poses.push_back(mapper.pose());
  for (std::size_t i = 1; i < scans.size(); ++i) {
    t0 = std::chrono::steady_clock::now();
    const MapperUpdate u = mapper.update(scans[i], increments[i]);
    out.seconds.push_back(seconds_since(t0));
    out.poses.push_back(u.pose);
  }
  return out;
}

}  // namespace gtsom_nav
