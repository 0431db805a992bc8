// MRPT rawlogs and simplemaps as plain data (rawlog.hpp). The file is read whole into memory
// and its objects deserialized one by one: CRawlog::loadFromRawLogFile stops silently at the
// first object it cannot read (a truncated file would look like a shorter log), so the
// objects go into a CRawlog here and a failure names the entry and byte offset.
#include "gtsom_nav/rawlog.hpp"

#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/serialization/CArchive.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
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

// MRPT's TTimeStamp: 100 ns ticks since 1601-01-01 (the Windows FILETIME epoch).
constexpr std::int64_t kUnixEpochTicks = 116444736000000000LL;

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

// The whole file, decompressed when it is gzip (MRPT's rawlogs usually are). `gzip_error`:
// the compressed stream broke off (CRC or stream error) after the bytes returned.
std::vector<unsigned char> read_bytes(const std::string& path, bool& gzip_error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, ": cannot open the file");
  std::vector<unsigned char> raw((std::istreambuf_iterator<char>(in)),
                                 std::istreambuf_iterator<char>());
  gzip_error = false;
  if (raw.size() < 2 || raw[0] != 0x1f || raw[1] != 0x8b) return raw;  // not gzip: as is
  // zlib directly (MRPT's CFileGZInputStream took a minute on some corrupt streams).
  z_stream z{};
  if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) fail(path, ": zlib failed to initialize");
  std::vector<unsigned char> out;
  unsigned char chunk[1 << 16];
  z.next_in = raw.data();
  z.avail_in = static_cast<uInt>(raw.size());
  int rc = Z_OK;
  while (rc != Z_STREAM_END) {
    z.next_out = chunk;
    z.avail_out = sizeof chunk;
    rc = inflate(&z, Z_NO_FLUSH);
    out.insert(out.end(), chunk, chunk + (sizeof chunk - z.avail_out));
    if (rc == Z_STREAM_END && z.avail_in > 0) {  // concatenated gzip members
      if (inflateReset(&z) != Z_OK) break;
      rc = Z_OK;
      continue;
    }
    if (rc != Z_OK && rc != Z_STREAM_END) {
      gzip_error = true;  // a CRC or stream error, or the data ends mid-stream
      break;
    }
    if (rc == Z_OK && z.avail_in == 0 && z.avail_out != 0) {
      gzip_error = true;  // truncated
      break;
    }
  }
  inflateEnd(&z);
  return out;
}

// MRPT's deserializers trust the sizes they read: a corrupt ray count makes
// CObservation2DRangeScan allocate gigabytes (the OOM killer ends the process) or, when the
// allocation fails, write through a null pointer (MRPT's aligned allocator does not throw);
// a corrupt action count makes CActionCollection allocate for a minute. So `work` runs first
// in a forked child whose address space is capped: its progress and any exception's message
// come back through a pipe. The parent runs `work` itself only when the child finished;
// otherwise it throws the child's message, or, when the child died, names the entry it was
// reading, and never runs the input that would kill it.
Guarded run_guarded(const std::function<void(const Report&)>& work, std::size_t input_bytes,
                    std::uint64_t& entry, std::uint64_t& offset, std::string& message) {
  entry = offset = 0;
  message.clear();
  int fds[2];
  if (pipe(fds) != 0) return Guarded::finished;  // no pipe: no guard
  std::uint64_t vm_pages = 0;
  {
    std::ifstream statm("/proc/self/statm");
    statm >> vm_pages;
  }
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return Guarded::finished;
  }
  if (pid == 0) {  // the child: parse, report, never return
    close(fds[0]);
    const auto page = static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
    const std::uint64_t budget =
        vm_pages * page + (std::uint64_t{128} << 20) + 16 * static_cast<std::uint64_t>(input_bytes);
    const rlimit cap{budget, budget};
    setrlimit(RLIMIT_AS, &cap);
    auto send = [&](const void* data, std::size_t n) {
      const auto* p = static_cast<const char*>(data);
      while (n > 0) {
        const ssize_t w = write(fds[1], p, n);
        if (w <= 0) return;
        p += w;
        n -= static_cast<std::size_t>(w);
      }
    };
    const Report report = [&](std::uint64_t i, std::uint64_t off) {
      const std::uint64_t rec[3] = {1, i, off};
      send(rec, sizeof rec);
    };
    try {
      work(report);
    } catch (const std::exception& e) {
      const std::string what = e.what();
      const std::uint64_t rec[3] = {2, what.size(), 0};
      send(rec, sizeof rec);
      send(what.data(), what.size());
      _exit(3);
    } catch (...) {
      _exit(4);
    }
    _exit(0);
  }
  close(fds[1]);
  // A child silent for a minute (stuck on an allocation, or on a lock another thread held
  // at the fork) is killed: the input counts as one that would have crashed the parse.
  bool stalled = false;
  auto receive = [&](void* data, std::size_t n) {
    auto* p = static_cast<char*>(data);
    while (n > 0) {
      pollfd pfd{fds[0], POLLIN, 0};
      if (poll(&pfd, 1, 60000) == 0) {
        stalled = true;
        kill(pid, SIGKILL);
        return false;
      }
      const ssize_t r = read(fds[0], p, n);
      if (r <= 0) return false;
      p += r;
      n -= static_cast<std::size_t>(r);
    }
    return true;
  };
  std::uint64_t rec[3];
  while (receive(rec, sizeof rec)) {
    if (rec[0] == 1) {
      entry = rec[1];
      offset = rec[2];
    } else if (rec[0] == 2 && rec[1] < (std::uint64_t{1} << 20)) {
      message.resize(rec[1]);
      if (!receive(message.data(), message.size())) message.clear();
    }
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (stalled) return Guarded::died;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return Guarded::finished;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 3) return Guarded::threw;
  return Guarded::died;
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
    scan->sensorLabel = label;
    scan->timestamp = stamp(stamps_ns[i]);
    for (std::size_t k = 0; k < rays; ++k) {
      const std::size_t j = ccw ? k : rays - 1 - k;
      scan->setScanRange(k, static_cast<float>(s.ranges[j]));
      scan->setScanRangeValidity(k, s.valid.empty() || s.valid[j] != 0);
    }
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
    const RangeScan& s = scans[i];
    const std::size_t rays = s.ranges.size();
    require(rays >= 2, "write_simplemap: scan ", i, " has fewer than 2 rays");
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
    auto sf = mrpt::obs::CSensoryFrame::Create();
    sf->insert(scan);
    auto pdf = mrpt::poses::CPose3DPDFGaussian::Create();
    pdf->mean = mrpt::poses::CPose3D(poses[i].x, poses[i].y, 0.0, poses[i].theta, 0.0, 0.0);
    sm.insert(pdf, sf);
  }
  mrpt::io::CFileOutputStream file;
  if (!file.open(path)) throw std::runtime_error("write_simplemap: cannot write " + path);
  auto out = mrpt::serialization::archiveFrom(file);
  out << sm;
}

OccupancyGrid simplemap_to_occupancy_grid(const std::string& path, double resolution) {
  using detail::fail;
  if (!(resolution >= 0.01 && resolution <= 1.0))
    fail("simplemap_to_occupancy_grid: resolution must be in [0.01, 1] m, got ", resolution);
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) fail(path, ": cannot open the file");
  }
  bool gzip_error = false;
  const std::vector<unsigned char> bytes = rawlog::read_bytes(path, gzip_error);
  if (gzip_error) fail(path, ": corrupt or truncated gzip data");
  auto parse = [&](mrpt::maps::CSimpleMap& sm) {
    mrpt::io::CMemoryStream mem;
    mem.assignMemoryNotOwn(bytes.data(), bytes.size());
    auto archive = mrpt::serialization::archiveFrom(mem);
    archive >> sm;
  };
  std::uint64_t entry = 0, offset = 0;
  std::string message;
  const rawlog::Guarded g = rawlog::run_guarded(
      [&](const rawlog::Report&) {
        mrpt::maps::CSimpleMap sm;
        parse(sm);
      },
      bytes.size(), entry, offset, message);
  if (g == rawlog::Guarded::threw)
    fail(path, ": not an MRPT simplemap (", rawlog::printable(message), ")");
  if (g == rawlog::Guarded::died)
    fail(path, ": not an MRPT simplemap, or corrupt (MRPT's deserializer would crash on it)");
  mrpt::maps::CSimpleMap sm;
  try {
    parse(sm);
  } catch (const std::exception& e) {
    fail(path, ": not an MRPT simplemap (", rawlog::printable(e.what()), ")");
  }
  // The grid's extent, bounded before MRPT allocates it: the first allocation's square, and
  // around every pose the reach of its scans (maxRange, the sensor's offset, and the margin
  // MRPT adds when it grows the grid). A pose far out (a simplemap moved by 1e7 m) made MRPT
  // grow a float grid until it crashed, or write a map our reader refuses; refused here at
  // the first pose that takes the map beyond what a map may hold (MAX_GRID_CELLS cells, and
  // kMaxCoordinate metres from the origin).
  constexpr double kInitialHalf = 10.0;
  constexpr double kGrowMargin = 2.0;  // metres MRPT may add beyond a scan when it resizes
  double bx0 = -kInitialHalf, bx1 = kInitialHalf, by0 = -kInitialHalf, by1 = kInitialHalf;
  for (std::size_t i = 0; i < sm.size(); ++i) {
    mrpt::poses::CPose3DPDF::ConstPtr pdf;
    mrpt::obs::CSensoryFrame::ConstPtr sf;
    sm.get(i, pdf, sf);
    if (!pdf || !sf) continue;
    const mrpt::poses::CPose3D robot = pdf->getMeanVal();
    for (const auto& obs : *sf) {
      if (!obs || !IS_CLASS(*obs, mrpt::obs::CObservation2DRangeScan)) continue;
      const auto& s = static_cast<const mrpt::obs::CObservation2DRangeScan&>(*obs);
      const double reach = static_cast<double>(s.maxRange) +
                           std::hypot(s.sensorPose.x(), s.sensorPose.y()) + kGrowMargin;
      const double x = robot.x(), y = robot.y();
      if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(reach)))
        fail(path, ": pose ", i, ": the pose or its scan's maxRange is not finite");
      bx0 = std::min(bx0, x - reach);
      bx1 = std::max(bx1, x + reach);
      by0 = std::min(by0, y - reach);
      by1 = std::max(by1, y + reach);
      const double cells =
          std::ceil((bx1 - bx0) / resolution) * std::ceil((by1 - by0) / resolution);
      const double far = std::max({-bx0, bx1, -by0, by1});
      if (far > kMaxCoordinate || cells > static_cast<double>(kMaxGridCells)) {
        std::ostringstream why;
        if (far > kMaxCoordinate)
          why << "reaches beyond " << kMaxCoordinate << " m of the origin (kMaxCoordinate)";
        else
          why << "is more than MAX_GRID_CELLS (" << kMaxGridCells << ") cells of " << resolution
              << " m";
        using detail::g;
        fail(path, ": pose ", i, " at (", g(x), ", ", g(y), ") m, with its scan's reach of ",
             g(reach), " m, takes the map to x ", g(bx0), " .. ", g(bx1), " m, y ", g(by0), " .. ",
             g(by1), " m, which ", why.str(), "; refused before building the map");
      }
    }
  }
  mrpt::maps::COccupancyGridMap2D grid(-kInitialHalf, kInitialHalf, -kInitialHalf, kInitialHalf,
                                       static_cast<float>(resolution));
  auto& o = grid.insertionOptions;
  o.considerInvalidRangesAsFreeSpace = false;  // a no return is neither wall nor free space
  o.wideningBeamsWithDistance = false;
  o.decimation = 1;
  std::size_t scans = 0;
  for (std::size_t i = 0; i < sm.size(); ++i) {
    mrpt::poses::CPose3DPDF::ConstPtr pdf;
    mrpt::obs::CSensoryFrame::ConstPtr sf;
    sm.get(i, pdf, sf);
    if (!pdf || !sf) continue;
    const mrpt::poses::CPose3D robot = pdf->getMeanVal();
    for (const auto& obs : *sf) {
      if (!obs || !IS_CLASS(*obs, mrpt::obs::CObservation2DRangeScan)) continue;
      mrpt::obs::CObservation2DRangeScan s =
          static_cast<const mrpt::obs::CObservation2DRangeScan&>(*obs);
      const std::size_t n = s.getScanSize();
      if (n < 2) continue;
      // The grid spaces rays aperture/n apart, everything else aperture/(n-1): widen the
      // aperture and turn the sensor by half a ray so that its rays land where they were.
      const double ap = s.aperture;
      const double half_ray = ap / (2.0 * static_cast<double>(n - 1));
      s.aperture = static_cast<float>(ap * static_cast<double>(n) / static_cast<double>(n - 1));
      const auto& sp = s.sensorPose;
      s.sensorPose = mrpt::poses::CPose3D(sp.x(), sp.y(), sp.z(),
                                          sp.yaw() + (s.rightToLeft ? half_ray : -half_ray),
                                          sp.pitch(), sp.roll());
      o.maxDistanceInsertion = s.maxRange;
      grid.insertObservation(s, robot);
      ++scans;
    }
  }
  if (scans == 0) fail(path, ": the simplemap holds no 2D laser scan");
  return grid_mapper::to_occupancy_grid(grid);
}

}  // namespace gtsom_nav
