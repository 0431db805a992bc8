// Mapping report and benchmark (issue 4): drives the robot through the cross maze for 2,000
// steps per run (a collision-avoiding random walk chosen from the scan; an episode restarts at
// a start pose every `episode` steps) and prints, for each localization mode, the ATE, the
// final position error, the map accuracy against the true walls and the time per update,
// then the bars. Figures only: it asserts nothing (exit status 0).
//
//   bench_mapper [--steps 2000] [--seeds 5] [--episode 100] [--rays 16] [--alpha-scale 1]
//
// Driver: the synthetic cross maze of tests/cpp/cross_maze_fixture.hpp (exact ray casts, the
// World's odometry noise model and defaults). See the note in main() about the Box2D World.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "cross_maze_fixture.hpp"
#include "gtsom_nav/grid_mapper.hpp"

using namespace gtsom_nav;

namespace {

// This thread's CPU time, microseconds: unlike wall time, not inflated when the (shared)
// machine preempts the benchmark.
double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e6 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_nsec);
}

struct Options {
  int steps = 2000;
  int seeds = 5;
  int episode = 100;
  int rays = 16;
  double alpha_scale = 1.0;
};

struct RunFigures {
  double ate = 0.0;            // RMSE of position over the run, metres
  double worst_episode = 0.0;  // largest per-episode ATE, metres
  double final_error = 0.0;    // position error at the last step, metres
  double accuracy = 0.0;       // map accuracy, fraction of observed cells
  double us_cpu = 0.0;         // thread CPU microseconds per update, mean (the bar's figure)
  double us_median = 0.0;      // wall-clock microseconds per update, median
  double us_p95 = 0.0;         // wall-clock, 95th percentile
  double corrected = 0.0;      // fraction of steps a scan match corrected the pose
};

// The synthetic world behind the interface the report needs.
class Driver {
 public:
  Driver(const Options& o, std::uint64_t seed) : sim_(config(o), seed) {}
  static testing::CrossMazeSim::Config config(const Options& o) {
    testing::CrossMazeSim::Config c;
    c.rays = o.rays;
    c.alpha1 *= o.alpha_scale;
    c.alpha2 *= o.alpha_scale;
    c.alpha3 *= o.alpha_scale;
    c.alpha4 *= o.alpha_scale;
    return c;
  }
  std::vector<WallSegment> walls() const { return sim_.walls(); }
  // Puts the robot at start `k` (cycling through the maze's starts); returns the scan there.
  RangeScan reset(int k, Pose2D& start) {
    const auto starts = testing::cross_maze_starts();
    start = starts[static_cast<std::size_t>(k) % starts.size()];
    sim_.place(start);
    return sim_.scan();
  }
  testing::SimStep step() { return sim_.step(sim_.random_action()); }

 private:
  testing::CrossMazeSim sim_;
};

RunFigures run(const GridMapperParams& p, const Options& o, std::uint64_t seed,
               const std::optional<OccupancyGrid>& prior, OccupancyGrid* out_grid = nullptr) {
  GridMapper m(p, seed, prior);
  Driver d(o, seed);
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(o.steps));
  double cpu = 0.0;
  double sq = 0.0, last = 0.0;
  int corrected = 0;
  for (int k = 0; k < o.steps; ++k) {
    if (k % o.episode == 0) {
      Pose2D start;
      const RangeScan s = d.reset(k / o.episode, start);
      m.reset_episode(start, &s);
    }
    const auto st = d.step();
    const double c0 = thread_cpu_us();
    const auto t0 = std::chrono::steady_clock::now();
    const MapperUpdate u = m.update(st.scan, st.odometry, &st.true_pose);
    const auto t1 = std::chrono::steady_clock::now();
    cpu += thread_cpu_us() - c0;
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    sq += u.position_error * u.position_error;
    last = u.position_error;
    corrected += u.corrected ? 1 : 0;
  }
  RunFigures f;
  f.ate = std::sqrt(sq / o.steps);
  for (const auto& e : m.episode_stats()) f.worst_episode = std::max(f.worst_episode, e.ate);
  f.final_error = last;
  f.accuracy = m.map_accuracy(d.walls()).accuracy;
  f.us_cpu = cpu / o.steps;
  std::sort(us.begin(), us.end());
  f.us_median = us[us.size() / 2];
  f.us_p95 = us[static_cast<std::size_t>(0.95 * static_cast<double>(us.size() - 1))];
  f.corrected = static_cast<double>(corrected) / o.steps;
  if (out_grid != nullptr) *out_grid = m.occupancy_grid();
  return f;
}

struct Summary {
  std::vector<RunFigures> runs;
  double mean(double RunFigures::*field) const {
    double s = 0.0;
    for (const auto& r : runs) s += r.*field;
    return s / static_cast<double>(runs.size());
  }
  double max(double RunFigures::*field) const {
    double s = -1e300;
    for (const auto& r : runs) s = std::max(s, r.*field);
    return s;
  }
  double min(double RunFigures::*field) const {
    double s = 1e300;
    for (const auto& r : runs) s = std::min(s, r.*field);
    return s;
  }
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&](double& v) {
      if (i + 1 >= argc) return false;
      v = std::atof(argv[++i]);
      return true;
    };
    double v = 0.0;
    if (a == "--steps" && next(v))
      o.steps = static_cast<int>(v);
    else if (a == "--seeds" && next(v))
      o.seeds = static_cast<int>(v);
    else if (a == "--episode" && next(v))
      o.episode = static_cast<int>(v);
    else if (a == "--rays" && next(v))
      o.rays = static_cast<int>(v);
    else if (a == "--alpha-scale" && next(v))
      o.alpha_scale = v;
    else {
      std::fprintf(stderr,
                   "usage: %s [--steps N] [--seeds N] [--episode N] [--rays N] "
                   "[--alpha-scale X]\n",
                   argv[0]);
      return false;
    }
  }
  return o.steps > 0 && o.seeds > 0 && o.episode > 0 && o.rays >= 2 && o.alpha_scale >= 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) return 2;
  std::printf(
      "GridMapper report: cross maze (synthetic exact ray caster; the Box2D World was not yet "
      "on branch `world`), %d steps per run, episode every %d steps, %d rays, odometry noise "
      "%.2f x the World's defaults (alpha 4e-4, 4e-4, 4e-4, 1e-4), %d seeds\n\n",
      o.steps, o.episode, o.rays, o.alpha_scale, o.seeds);

  const LocalizationMode modes[] = {LocalizationMode::ScanToMap, LocalizationMode::IcpSlam,
                                    LocalizationMode::Odometry, LocalizationMode::GroundTruth,
                                    LocalizationMode::Mcl};
  std::printf("%-13s %8s %8s %8s %8s %8s %8s %8s %8s %8s %6s\n", "mode", "ATE m", "worst",
              "ep.worst", "final m", "map acc", "worst", "cpu us", "med us", "p95 us", "corr");
  std::vector<Summary> sums;
  for (const auto mode : modes) {
    GridMapperParams p;
    p.mode = mode;
    Summary s;
    for (int k = 0; k < o.seeds; ++k) {
      const std::uint64_t seed = 1000 + static_cast<std::uint64_t>(k);
      std::optional<OccupancyGrid> prior;
      if (mode == LocalizationMode::Mcl) {
        // MCL runs on a map saved by an earlier run: one built at the true poses with another
        // seed (another random walk).
        GridMapperParams gt;
        gt.mode = LocalizationMode::GroundTruth;
        OccupancyGrid g;
        run(gt, o, seed + 500, std::nullopt, &g);
        prior = g;
      }
      s.runs.push_back(run(p, o, seed, prior));
    }
    std::printf("%-13s %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %8.1f %8.1f %8.1f %6.2f\n",
                to_string(mode).c_str(), s.mean(&RunFigures::ate), s.max(&RunFigures::ate),
                s.max(&RunFigures::worst_episode), s.mean(&RunFigures::final_error),
                s.mean(&RunFigures::accuracy), s.min(&RunFigures::accuracy),
                s.mean(&RunFigures::us_cpu), s.mean(&RunFigures::us_median),
                s.max(&RunFigures::us_p95), s.mean(&RunFigures::corrected));
    sums.push_back(s);
  }
  std::printf(
      "\n(ATE = RMSE of position over the whole run; worst = over the seeds; ep.worst = "
      "the worst single episode; map acc = fraction of observed cells classified "
      "correctly; cpu us = thread CPU time per update, mean; med/p95 us = wall clock; "
      "corr = fraction of steps a scan match corrected the pose)\n\nBars (issue 4), on the mean "
      "over seeds; the default mode is %s:\n",
      to_string(GridMapperParams{}.mode).c_str());
  const Summary& s2m = sums[0];
  const Summary& icp = sums[1];
  const Summary& odo = sums[2];
  const Summary& gt = sums[3];
  auto bar = [](const char* what, bool ok, double v, const char* unit) {
    std::printf("  [%s] %-58s %.4f %s\n", ok ? "PASS" : "FAIL", what, v, unit);
  };
  for (const auto* s : {&s2m, &icp}) {
    const std::string name = s == &s2m ? "scan_to_map" : "icp_slam";
    const double ate = s->mean(&RunFigures::ate), ate_odo = odo.mean(&RunFigures::ate);
    bar((name + " ATE <= 0.10 m").c_str(), ate <= 0.10, ate, "m");
    bar((name + " ATE >= 3x lower than odometry's (ratio)").c_str(), 3.0 * ate <= ate_odo,
        ate_odo / ate, "x");
    bar((name + " map accuracy >= 95% of observed cells").c_str(),
        s->mean(&RunFigures::accuracy) >= 0.95, s->mean(&RunFigures::accuracy), "");
    bar((name + " update <= 100 us/step").c_str(), s->mean(&RunFigures::us_cpu) <= 100.0,
        s->mean(&RunFigures::us_cpu), "us");
  }
  bar("odometry update <= 15 us/step", odo.mean(&RunFigures::us_cpu) <= 15.0,
      odo.mean(&RunFigures::us_cpu), "us");
  bar("ground_truth update <= 15 us/step", gt.mean(&RunFigures::us_cpu) <= 15.0,
      gt.mean(&RunFigures::us_cpu), "us");
  return 0;
}
