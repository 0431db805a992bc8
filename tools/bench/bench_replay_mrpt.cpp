// A real log replayed by our mapper against MRPT's own ICP-SLAM, timed in one process and run.
//
// Usage: bench_replay_mrpt [RAWLOG] [INI] [repeats]
//   RAWLOG: default MRPT's SENA loop from Debian's mrpt-common
//     (/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog);
//   INI: default MRPT's icp-slam_demo_classic.ini (ICP_options from [MappingApplication],
//     ICP_params from [ICP], as MRPT's icp-slam application and mrpt_icp_slam_trajectory read
//     it); repeats: default 5 (MRPT's builder and ours alternate, each from scratch).
//
// MRPT: a CMetricMapBuilderICP fed each (action collection, sensory frame) pair of the log in
// order (processActionObservation timed). Ours: what `gtsom-nav replay` runs (replay_scans):
// a GridMapper with real_scanner_params() (scan_to_map), reset_episode at the first odometry
// pose with scan 0, then update() per later scan with its odometry increment (timed). The scans
// and increments are built as gtsom_nav.io.rawlog.read_rawlog and ScanLog.odometry_increments
// build them; the benchmark checks that its trajectory equals replay_scans' bit for bit (exit 1
// if not). Times per scan on the thread's CPU clock (the machine is shared: wall time counts
// the waits for a core) and wall time beside it; the figure is the median over the repeats.
// The RMS is of the position difference from MRPT's trajectory over every scan (one frame: both
// start at odometry's (0, 0, 0); no alignment). Bars: ours <= MRPT's time, RMS <= 0.15 m.
#include <mrpt/config/CConfigFile.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/slam/CMetricMapBuilderICP.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "gtsom_nav/grid_mapper.hpp"
#include "gtsom_nav/rawlog.hpp"

namespace {

using namespace gtsom_nav;

const char* kDefaultLog =
    "/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";
const char* kDefaultIni = "/usr/share/mrpt/config_files/icp-slam/icp-slam_demo_classic.ini";
constexpr double kPi = 3.141592653589793;

double cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Timing {
  double cpu = 0.0, wall = 0.0;  // seconds, summed over the scans
  std::size_t scans = 0;
  double cpu_ms() const { return 1e3 * cpu / static_cast<double>(scans); }
  double wall_ms() const { return 1e3 * wall / static_cast<double>(scans); }
};

// numpy's remainder (floor modulo) for b > 0, as ScanLog.odometry_increments wraps dtheta.
double np_remainder(double a, double b) {
  double m = std::fmod(a, b);
  if (m != 0.0) {
    if ((b < 0) != (m < 0)) m += b;
  } else {
    m = std::copysign(0.0, b);
  }
  return m;
}

struct Log {
  std::vector<RangeScan> scans;
  std::vector<Odometry> increments;
  Pose2D start;
};

// As read_rawlog (ranges: float32 values, NaN = no return) and ScanLog.range_scan /
// odometry_increments, then the replay_scans binding (a no return: range 0, valid 0).
Log read_log(const std::string& path) {
  const RawlogScans r = read_rawlog_scans(path);
  Log out;
  const std::size_t n = r.stamps_ns.size();
  out.scans.resize(n);
  out.increments.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    RangeScan& s = out.scans[i];
    s.angle_min = r.angle_min;
    s.angle_increment = r.angle_increment;
    s.range_max = r.range_max;
    s.sensor_pose = r.sensor_pose;
    s.ranges.resize(r.n_rays);
    s.valid.resize(r.n_rays);
    bool all_valid = true;
    for (std::size_t k = 0; k < r.n_rays; ++k) {
      const double v = r.ranges[i * r.n_rays + k];
      const bool ok = std::isfinite(v) && v >= 0.0 && v <= r.range_max;
      s.ranges[k] = ok ? v : 0.0;
      s.valid[k] = ok ? 1 : 0;
      all_valid = all_valid && ok;
    }
    if (all_valid) s.valid.clear();
    if (i > 0) {
      const double* a = &r.odometry[3 * (i - 1)];
      const double* b = &r.odometry[3 * i];
      const double dx = b[0] - a[0], dy = b[1] - a[1];
      const double c = std::cos(a[2]), sn = std::sin(a[2]);
      out.increments[i] = {c * dx + sn * dy, -sn * dx + c * dy,
                           np_remainder(b[2] - a[2] + kPi, 2.0 * kPi) - kPi};
    }
  }
  out.start = {r.odometry[0], r.odometry[1], r.odometry[2]};
  return out;
}

bool has_scan(const mrpt::obs::CSensoryFrame& sf) {
  for (const auto& o : sf)
    if (o && IS_CLASS(*o, mrpt::obs::CObservation2DRangeScan)) return true;
  return false;
}

// MRPT's builder over the log, as MRPT's icp-slam application runs it on an actions-layout log.
std::vector<Pose2D> run_mrpt(const mrpt::obs::CRawlog& log, const std::string& ini_path,
                             Timing& t) {
  mrpt::slam::CMetricMapBuilderICP builder;
  {
    mrpt::config::CConfigFile ini(ini_path);
    builder.ICP_options.loadFromConfigFile(ini, "MappingApplication");
    builder.ICP_params.loadFromConfigFile(ini, "ICP");
  }
  builder.initialize();
  builder.setMinLoggingLevel(mrpt::system::LVL_ERROR);
  builder.logging_enable_console_output = false;
  std::vector<Pose2D> poses;
  mrpt::obs::CActionCollection pending;
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (log.getType(i) == mrpt::obs::CRawlog::etActionCollection) {
      pending = *log.getAsAction(i);
    } else if (log.getType(i) == mrpt::obs::CRawlog::etSensoryFrame) {
      const auto sf = log.getAsObservations(i);
      const double c0 = cpu_s(), w0 = wall_s();
      builder.processActionObservation(pending, *sf);
      t.cpu += cpu_s() - c0;
      t.wall += wall_s() - w0;
      pending.clear();
      if (has_scan(*sf)) {
        const mrpt::poses::CPose3D p = builder.getCurrentPoseEstimation()->getMeanVal();
        poses.push_back({p.x(), p.y(), p.yaw()});
        ++t.scans;
      }
    }
  }
  return poses;
}

// Ours: replay_scans' loop, each step timed.
std::vector<Pose2D> run_ours(const Log& log, Timing& t) {
  GridMapper mapper(real_scanner_params(), kDefaultSeed);
  std::vector<Pose2D> poses;
  poses.reserve(log.scans.size());
  double c0 = cpu_s(), w0 = wall_s();
  mapper.reset_episode(log.start, &log.scans[0]);
  t.cpu += cpu_s() - c0;
  t.wall += wall_s() - w0;
  poses.push_back(mapper.pose());
  for (std::size_t i = 1; i < log.scans.size(); ++i) {
    c0 = cpu_s();
    w0 = wall_s();
    const MapperUpdate u = mapper.update(log.scans[i], log.increments[i]);
    t.cpu += cpu_s() - c0;
    t.wall += wall_s() - w0;
    poses.push_back(u.pose);
  }
  t.scans += log.scans.size();
  return poses;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : kDefaultLog;
  const std::string ini = argc > 2 ? argv[2] : kDefaultIni;
  const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
  try {
    const Log log = read_log(path);
    mrpt::obs::CRawlog raw;
    if (!raw.loadFromRawLogFile(path)) {
      std::fprintf(stderr, "%s: MRPT cannot read the rawlog\n", path.c_str());
      return 2;
    }
    std::printf("%s: %zu scans of %zu rays\n", path.c_str(), log.scans.size(),
                log.scans[0].ranges.size());
    std::vector<double> ours_cpu, ours_wall, mrpt_cpu, mrpt_wall;
    std::vector<Pose2D> ref, ours;
    std::printf("%6s %14s %14s %14s %14s\n", "repeat", "MRPT cpu ms", "MRPT wall ms", "ours cpu ms",
                "ours wall ms");
    for (int r = 0; r < repeats; ++r) {
      Timing tm, to;
      ref = run_mrpt(raw, ini, tm);
      ours = run_ours(log, to);
      if (ref.size() != ours.size()) {
        std::fprintf(stderr, "MRPT saw %zu scans, ours %zu\n", ref.size(), ours.size());
        return 1;
      }
      mrpt_cpu.push_back(tm.cpu_ms());
      mrpt_wall.push_back(tm.wall_ms());
      ours_cpu.push_back(to.cpu_ms());
      ours_wall.push_back(to.wall_ms());
      std::printf("%6d %14.3f %14.3f %14.3f %14.3f\n", r + 1, tm.cpu_ms(), tm.wall_ms(),
                  to.cpu_ms(), to.wall_ms());
    }
    // The loop above is the replay path: the same poses as replay_scans, bit for bit.
    const TimedTrajectory check =
        replay_scans(real_scanner_params(), log.scans, log.increments, log.start);
    bool same = check.poses.size() == ours.size();
    for (std::size_t i = 0; same && i < ours.size(); ++i)
      same = check.poses[i].x == ours[i].x && check.poses[i].y == ours[i].y &&
             check.poses[i].theta == ours[i].theta;
    double sum_sq = 0.0;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      const double dx = ours[i].x - ref[i].x, dy = ours[i].y - ref[i].y;
      sum_sq += dx * dx + dy * dy;
    }
    const double rms = std::sqrt(sum_sq / static_cast<double>(ours.size()));
    const double f = ours.back().x - ref.back().x, g = ours.back().y - ref.back().y;
    const double m_cpu = median(mrpt_cpu), o_cpu = median(ours_cpu);
    std::printf(
        "median of %d: MRPT CMetricMapBuilderICP %.3f ms/scan (wall %.3f), ours "
        "(scan_to_map, real_scanner params) %.3f ms/scan (wall %.3f): ours/MRPT %.2f\n",
        repeats, m_cpu, median(mrpt_wall), o_cpu, median(ours_wall), o_cpu / m_cpu);
    std::printf("ours from MRPT's trajectory: RMS %.4f m, final %.4f m\n", rms, std::hypot(f, g));
    std::printf("bar (ours <= MRPT per scan, CPU time): %s; bar (RMS <= 0.15 m): %s\n",
                o_cpu <= m_cpu ? "met" : "NOT met", rms <= 0.15 ? "met" : "NOT met");
    std::printf("the timed loop %s replay_scans' trajectory\n", same ? "gives" : "does NOT give");
    return same ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_replay_mrpt: %s\n", e.what());
    return 2;
  }
}
