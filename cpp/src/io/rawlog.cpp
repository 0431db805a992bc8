// MRPT rawlogs as plain data (rawlog.hpp; simplemaps: simplemap.cpp). The file is read whole into
// memory and its objects deserialized one by one: CRawlog::loadFromRawLogFile stops silently at the
// first object it cannot read (a truncated file would look like a shorter log), so the
// objects go into a CRawlog here and a failure names the entry and byte offset.
#include "gtsom_nav/rawlog.hpp"

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "detail/angles.hpp"
#include "detail/require.hpp"
#include "grid_mapper/occupancy_export.hpp"
#include "gtsom_nav/maze.hpp"
#include "gtsom_nav/types.hpp"
#include "io/rawlog_walk.hpp"

namespace gtsom_nav {

namespace rawlog {

using detail::fail;

std::int64_t unix_ns(const mrpt::Clock::time_point& t) {
  return (t.time_since_epoch().count() - kUnixEpochTicks) * 100;
}

std::string printable(const std::string& text) {
  std::string out = text.substr(0, 300);
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u > 0x7e) c = u == '\n' ? ' ' : '?';  // bytes of a corrupt file: ASCII
  }
  return text.size() > 300 ? out + "..." : out;
}

namespace {

// The objects of `bytes` into `out`, refusing (std::invalid_argument) what is not a rawlog.
void parse_objects(const std::string& path, const std::vector<unsigned char>& bytes,
                   bool gzip_error, mrpt::obs::CRawlog& out, const Report& report) {
  mrpt::io::CMemoryStream mem;
  mem.assignMemoryNotOwn(bytes.data(), bytes.size());
  auto archive = mrpt::serialization::archiveFrom(mem);
  out.clear();
  std::size_t index = 0;
  auto gzip_fail = [&](std::size_t index, std::uint64_t offset) {
    fail(path, ": corrupt or truncated gzip data: entry ", index, " (uncompressed byte offset ",
         offset, ") and the rest cannot be read");
  };
  while (mem.getPosition() < bytes.size()) {
    const auto offset = mem.getPosition();
    report(index, offset);
    mrpt::serialization::CSerializable::Ptr obj;
    try {
      obj = archive.ReadObject();
    } catch (const std::exception& e) {
      if (gzip_error) gzip_fail(index, offset);
      const std::string what = printable(e.what());
      if (index == 0) {
        fail(path, ": not an MRPT rawlog (entry 0, byte 0 cannot be read as an MRPT object: ", what,
             ")");
      }
      fail(path, ": truncated or corrupt: entry ", index, " (byte offset ", offset, " of ",
           bytes.size(), ") cannot be read (", what, ")");
    }
    if (!obj) fail(path, ": entry ", index, " (byte offset ", offset, ") is an empty object");
    const bool known = IS_CLASS(*obj, mrpt::obs::CSensoryFrame) ||
                       IS_CLASS(*obj, mrpt::obs::CActionCollection) ||
                       IS_DERIVED(*obj, mrpt::obs::CObservation);
    if (!known) {
      fail(path, ": entry ", index, " is a ", printable(obj->GetRuntimeClass()->className),
           ", not a rawlog entry (a CSensoryFrame, a CActionCollection or an observation)");
    }
    out.insert(obj);
    ++index;
  }
  if (gzip_error) gzip_fail(index, mem.getPosition());
}

}  // namespace

void load(const std::string& path, mrpt::obs::CRawlog& out) {
  bool gzip_error = false;
  const std::vector<unsigned char> bytes = read_bytes(path, gzip_error);
  std::uint64_t entry = 0, offset = 0;
  std::string message;
  const Guarded g = run_guarded(
      [&](const Report& report) {
        mrpt::obs::CRawlog scratch;
        parse_objects(path, bytes, gzip_error, scratch, report);
      },
      bytes.size(), entry, offset, message);
  if (g == Guarded::threw) throw std::invalid_argument(message);
  if (g == Guarded::died) {
    fail(path, entry == 0 ? ": not an MRPT rawlog or corrupt: entry " : ": corrupt: entry ", entry,
         " (byte offset ", offset, " of ", bytes.size(),
         ") cannot be read (its sizes are corrupt: MRPT's deserializer would crash on it)");
  }
  parse_objects(path, bytes, gzip_error, out, [](std::uint64_t, std::uint64_t) {});
}

namespace {

struct Geometry {
  std::size_t n = 0;
  float aperture = 0.0f, max_range = 0.0f;
  bool right_to_left = true;
  double sx = 0.0, sy = 0.0, syaw = 0.0;
  std::size_t entry = 0;
};

Geometry geometry_of(const mrpt::obs::CObservation2DRangeScan& s, std::size_t entry) {
  Geometry g;
  g.n = s.getScanSize();
  g.aperture = s.aperture;
  g.max_range = s.maxRange;
  g.right_to_left = s.rightToLeft;
  g.sx = s.sensorPose.x();
  g.sy = s.sensorPose.y();
  g.syaw = s.sensorPose.yaw();
  g.entry = entry;
  return g;
}

}  // namespace

void walk(const std::string& path, const mrpt::obs::CRawlog& log, const std::string& label,
          const Visitor& visit) {
  for (std::size_t i = 0; i < log.size(); ++i) {
    switch (log.getType(i)) {
      case mrpt::obs::CRawlog::etActionCollection:
        visit.action(i, *log.getAsAction(i));
        break;
      case mrpt::obs::CRawlog::etSensoryFrame: {
        const auto sf = log.getAsObservations(i);
        for (const auto& o : *sf) visit.observation(i, o, sf.get());
        visit.frame_done(i, *sf);
        break;
      }
      case mrpt::obs::CRawlog::etObservation:
        visit.observation(i, log.getAsObservation(i), nullptr);
        break;
      default:
        fail(path, ": entry ", i, " is not a rawlog entry");
    }
  }
  (void)label;
}

std::string choose_label(const std::string& path, const mrpt::obs::CRawlog& log,
                         const std::string& wanted) {
  std::set<std::string> labels;
  auto note = [&](const mrpt::obs::CObservation::Ptr& o) {
    if (o && IS_CLASS(*o, mrpt::obs::CObservation2DRangeScan)) labels.insert(o->sensorLabel);
  };
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (log.getType(i) == mrpt::obs::CRawlog::etSensoryFrame) {
      for (const auto& o : *log.getAsObservations(i)) note(o);
    } else if (log.getType(i) == mrpt::obs::CRawlog::etObservation) {
      note(log.getAsObservation(i));
    }
  }
  if (labels.empty()) fail(path, ": no 2D laser scan (CObservation2DRangeScan) in the log");
  std::string names;
  for (const auto& l : labels) names += (names.empty() ? "'" : ", '") + printable(l) + "'";
  if (wanted.empty()) {
    if (labels.size() > 1)
      fail(path, ": scans of several sensors (", names, "): choose one with scan_label");
    return *labels.begin();
  }
  if (labels.count(wanted) == 0)
    fail(path, ": no scan with the label '", printable(wanted), "' (the log's: ", names, ")");
  return wanted;
}

}  // namespace rawlog

RawlogScans read_rawlog_scans(const std::string& path, const std::string& scan_label) {
  using detail::fail;
  mrpt::obs::CRawlog log;
  rawlog::load(path, log);
  RawlogScans out;
  out.scan_label = rawlog::choose_label(path, log, scan_label);
  bool has_actions = false;
  for (std::size_t i = 0; i < log.size(); ++i)
    has_actions = has_actions || log.getType(i) == mrpt::obs::CRawlog::etActionCollection;
  out.layout = has_actions ? "actions" : "observations";

  rawlog::Geometry first;
  bool have_first = false;
  mrpt::poses::CPose2D odom(0, 0, 0);
  bool odometry_since_scan = has_actions;  // the actions layout starts at (0, 0, 0)
  std::size_t last_entry = 0;

  rawlog::Visitor v;
  v.action = [&](std::size_t i, const mrpt::obs::CActionCollection& acts) {
    const auto mov = acts.getBestMovementEstimation();
    if (!mov || !mov->poseChange) return;  // no 2D odometry here: not an odometry entry
    odom = odom + mov->poseChange->getMeanVal();
    odometry_since_scan = true;
    (void)i;
  };
  v.observation = [&](std::size_t i, const mrpt::obs::CObservation::Ptr& o,
                      const mrpt::obs::CSensoryFrame*) {
    if (!o) return;
    if (!has_actions && IS_CLASS(*o, mrpt::obs::CObservationOdometry)) {
      odom = static_cast<const mrpt::obs::CObservationOdometry&>(*o).odometry;
      odometry_since_scan = true;
      return;
    }
    if (!IS_CLASS(*o, mrpt::obs::CObservation2DRangeScan) || o->sensorLabel != out.scan_label)
      return;
    const auto& s = static_cast<const mrpt::obs::CObservation2DRangeScan&>(*o);
    const rawlog::Geometry g = rawlog::geometry_of(s, i);
    if (!have_first) {
      if (g.n < 2) fail(path, ": entry ", i, ": a scan of ", g.n, " rays (at least 2 needed)");
      if (!(g.aperture > 0.0f && g.aperture <= static_cast<float>(2.0 * detail::kPi)))
        fail(path, ": entry ", i, ": scan aperture ", g.aperture, " rad is not in (0, 2 pi]");
      if (!(g.max_range > 0.0f) || !std::isfinite(g.max_range))
        fail(path, ": entry ", i, ": scan maxRange ", g.max_range, " m is not positive");
      const auto& sp = s.sensorPose;
      if (std::abs(sp.pitch()) > 1e-6 || std::abs(sp.roll()) > 1e-6)
        fail(path, ": entry ", i, ": the laser is tilted (pitch ", sp.pitch(), ", roll ", sp.roll(),
             " rad): not a planar scan");
      first = g;
      have_first = true;
      out.n_rays = g.n;
      out.range_max = g.max_range;
      const float inc = g.aperture / static_cast<float>(g.n - 1);
      out.angle_increment = inc;
      out.angle_min = -0.5 * static_cast<double>(g.aperture);
      out.sensor_pose = {g.sx, g.sy, detail::wrap_angle(g.syaw)};
    } else {
      if (g.n != first.n)
        fail(path, ": entry ", i, ": the scan has ", g.n, " rays; the first scan (entry ",
             first.entry, ") had ", first.n, " (the ray count must not change)");
      if (g.aperture != first.aperture || g.right_to_left != first.right_to_left)
        fail(path, ": entry ", i, ": the scan's aperture ", g.aperture, " rad",
             g.right_to_left ? "" : " (left to right)", " differs from the first scan's (entry ",
             first.entry, ") ", first.aperture, " rad (the aperture must not change)");
      if (g.max_range != first.max_range)
        fail(path, ": entry ", i, ": the scan's maxRange ", g.max_range,
             " m differs from the first scan's (entry ", first.entry, ") ", first.max_range, " m");
      if (g.sx != first.sx || g.sy != first.sy || g.syaw != first.syaw)
        fail(path, ": entry ", i, ": the laser's sensorPose differs from the first scan's (entry ",
             first.entry, ")");
    }
    if (s.timestamp == INVALID_TIMESTAMP) fail(path, ": entry ", i, ": the scan has no timestamp");
    const std::int64_t ns = rawlog::unix_ns(s.timestamp);
    if (!out.stamps_ns.empty() && ns <= out.stamps_ns.back())
      fail(path, ": entry ", i, ": timestamp ", ns, " ns is not after the previous scan's (entry ",
           last_entry, ") ", out.stamps_ns.back(), " ns (timestamps going backwards)");
    if (!odometry_since_scan) {
      if (out.stamps_ns.empty())
        fail(path, ": entry ", i, ": a scan before any odometry (CObservationOdometry)");
      fail(path, ": entry ", i, ": odometry missing: no odometry entry (",
           has_actions ? "CActionRobotMovement2D" : "CObservationOdometry",
           ") since the previous scan (entry ", last_entry, ")");
    }
    odometry_since_scan = false;
    last_entry = i;
    out.entries.push_back(i);
    out.stamps_ns.push_back(ns);
    const std::size_t n = g.n;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t j = g.right_to_left ? k : n - 1 - k;  // counter-clockwise order
      const double r = s.getScanRange(j);
      const bool ok = s.getScanRangeValidity(j) && std::isfinite(r) && r >= 0.0 &&
                      r <= static_cast<double>(g.max_range);
      out.ranges.push_back(ok ? r : std::numeric_limits<double>::quiet_NaN());
    }
    const Pose2D p{odom.x(), odom.y(), detail::wrap_angle(odom.phi())};
    out.odometry.insert(out.odometry.end(), {p.x, p.y, p.theta});
  };
  v.frame_done = [](std::size_t, const mrpt::obs::CSensoryFrame&) {};
  rawlog::walk(path, log, out.scan_label, v);
  if (out.stamps_ns.empty())
    fail(path, ": no scans labelled '", rawlog::printable(out.scan_label), "'");
  return out;
}

}  // namespace gtsom_nav
