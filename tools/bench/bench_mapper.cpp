// Mapping report and benchmark: drives the robot through the cross maze for 2,000
// steps per run and prints, for each localization mode, the ATE, the final position error, the
// map accuracy against the maze's true walls and the time per update, then the mapping bars.
// Figures only: it asserts nothing (exit status 0).
//
//   bench_mapper [--steps 2000] [--seeds 5] [--episode 0] [--alpha-scale 1] [--synthetic]
//                [--per-seed] [--rays 16]
//
// Driver: the Box2D World (gtsom_nav::World) in Maze::builtin("cross") with its default
// parameters (16 rays over 360 degrees, 4 m, 1 cm range noise, odometry alphas 4e-4 4e-4 4e-4
// 1e-4), the odometry alphas scaled by --alpha-scale. Actions: a random walk that drives
// forward (probability 0.7) when the ray straight ahead has room for a step, and turns left or
// right otherwise; episodes end as the World ends them (goal, collision, timeout), or every
// --episode steps when that is > 0. --synthetic swaps the World for the exact ray caster of
// tests/cpp/cross_maze_fixture.hpp (the same geometry and noise model, no Box2D).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "cross_maze_fixture.hpp"
#include "gtsom_nav/grid_mapper.hpp"
#include "gtsom_nav/maze.hpp"
#include "gtsom_nav/world.hpp"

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
  int episode = 0;  // 0: episodes end as the world ends them
  double alpha_scale = 1.0;
  bool synthetic = false;
  bool per_seed = false;
  int rays = 16;  // World driver only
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
  double episodes = 0.0;       // episodes in the run
};

// The world behind the interface the report needs: reset() puts the robot at a start and
// returns the scan there; step() applies the policy's action.
class Driver {
 public:
  virtual ~Driver() = default;
  virtual std::vector<Segment> walls() const = 0;
  virtual RangeScan reset(Pose2D& start) = 0;
  struct Step {
    RangeScan scan;
    Odometry odometry;
    Pose2D true_pose;
    bool episode_over = false;
  };
  virtual Step step() = 0;
};

// The random walk, from the scan alone (so it runs the same on both drivers).
int choose_action(const RangeScan& s, double forward_step, double radius, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto ahead = static_cast<std::size_t>(std::lround(-s.angle_min / s.angle_increment));
  const bool room = ahead < s.ranges.size() && s.ranges[ahead] > forward_step + radius + 0.1;
  if (room && u(rng) < 0.7) return 2;  // Forward
  return u(rng) < 0.5 ? 0 : 1;         // TurnLeft, TurnRight
}

class WorldDriver final : public Driver {
 public:
  WorldDriver(const Options& o, std::uint64_t seed)
      : world_(Maze::builtin("cross"), params(o), seed), rng_(seed ^ 0x9e3779b97f4a7c15ULL) {}
  static WorldParams params(const Options& o) {
    WorldParams p;
    p.n_rays = o.rays;
    p.odom_alpha1 *= o.alpha_scale;
    p.odom_alpha2 *= o.alpha_scale;
    p.odom_alpha3 *= o.alpha_scale;
    p.odom_alpha4 *= o.alpha_scale;
    return p;
  }
  std::vector<Segment> walls() const override { return world_.maze().walls(); }
  RangeScan reset(Pose2D& start) override {
    const WorldStep& r = world_.reset();
    start = r.true_pose;
    last_ = r.scan;
    return r.scan;
  }
  Step step() override {
    const int a =
        choose_action(last_, world_.params().forward_step, world_.params().robot_radius, rng_);
    const WorldStep& w = world_.step(static_cast<Action>(a));
    last_ = w.scan;
    return {w.scan, w.odometry, w.true_pose, w.outcome != Outcome::running};
  }

 private:
  World world_;
  std::mt19937_64 rng_;
  RangeScan last_;
};

class SyntheticDriver final : public Driver {
 public:
  SyntheticDriver(const Options& o, std::uint64_t seed) : sim_(config(o), seed), rng_(seed) {}
  static testing::CrossMazeSim::Config config(const Options& o) {
    testing::CrossMazeSim::Config c;
    c.alpha1 *= o.alpha_scale;
    c.alpha2 *= o.alpha_scale;
    c.alpha3 *= o.alpha_scale;
    c.alpha4 *= o.alpha_scale;
    return c;
  }
  std::vector<Segment> walls() const override { return sim_.walls(); }
  RangeScan reset(Pose2D& start) override {
    const auto starts = testing::cross_maze_starts();
    start = starts[std::uniform_int_distribution<std::size_t>(0, starts.size() - 1)(rng_)];
    sim_.place(start);
    last_ = sim_.scan();
    return last_;
  }
  Step step() override {
    const int a = choose_action(last_, 0.5, 0.15, rng_);
    auto st = sim_.step(static_cast<testing::SimAction>(a));
    last_ = st.scan;
    return {st.scan, st.odometry, st.true_pose, st.collided};
  }

 private:
  testing::CrossMazeSim sim_;
  std::mt19937_64 rng_;
  RangeScan last_;
};

std::unique_ptr<Driver> make_driver(const Options& o, std::uint64_t seed) {
  if (o.synthetic) return std::make_unique<SyntheticDriver>(o, seed);
  return std::make_unique<WorldDriver>(o, seed);
}

RunFigures run(const GridMapperParams& p, const Options& o, std::uint64_t seed,
               const std::optional<OccupancyGrid>& prior, OccupancyGrid* out_grid = nullptr) {
  double episodes_out = 0.0;
  GridMapper m(p, seed, prior);
  const auto d = make_driver(o, seed);
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(o.steps));
  double cpu = 0.0, sq = 0.0, last = 0.0;
  int corrected = 0, since_reset = 0;
  bool need_reset = true;
  for (int k = 0; k < o.steps; ++k) {
    if (need_reset || (o.episode > 0 && since_reset >= o.episode)) {
      Pose2D start;
      const RangeScan s = d->reset(start);
      m.reset_episode(start, &s);  // the robot knows where it is put
      need_reset = false;
      since_reset = 0;
    }
    const Driver::Step st = d->step();
    ++since_reset;
    need_reset = st.episode_over;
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
  episodes_out = static_cast<double>(m.episode_records().size());
  RunFigures f;
  f.ate = std::sqrt(sq / o.steps);
  for (const auto& e : m.episode_records()) f.worst_episode = std::max(f.worst_episode, e.ate);
  f.final_error = last;
  f.accuracy = m.map_accuracy(d->walls()).accuracy;
  f.episodes = episodes_out;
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
  double mean(double RunFigures::* field) const {
    double s = 0.0;
    for (const auto& r : runs) s += r.*field;
    return s / static_cast<double>(runs.size());
  }
  double max(double RunFigures::* field) const {
    double s = -1e300;
    for (const auto& r : runs) s = std::max(s, r.*field);
    return s;
  }
  double min(double RunFigures::* field) const {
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
    else if (a == "--alpha-scale" && next(v))
      o.alpha_scale = v;
    else if (a == "--synthetic")
      o.synthetic = true;
    else if (a == "--per-seed")
      o.per_seed = true;
    else if (a == "--rays" && next(v))
      o.rays = static_cast<int>(v);
    else {
      std::fprintf(stderr,
                   "usage: %s [--steps N] [--seeds N] [--episode N] [--alpha-scale X] "
                   "[--synthetic] [--per-seed] [--rays N]\n",
                   argv[0]);
      return false;
    }
  }
  return o.steps > 0 && o.seeds > 0 && o.episode >= 0 && o.alpha_scale >= 0.0 && o.rays >= 2 &&
         (o.rays == 16 || !o.synthetic);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) return 2;
  std::printf(
      "GridMapper report: cross maze, %s, %d steps per run, %s, %d rays, odometry noise %.2f x "
      "the World's defaults (alphas 4e-4 4e-4 4e-4 1e-4), %d seeds\n\n",
      o.synthetic ? "synthetic exact ray caster (tests/cpp/cross_maze_fixture.hpp)"
                  : "Box2D World with default WorldParams",
      o.steps,
      o.episode > 0 ? ("a new episode every " + std::to_string(o.episode) + " steps").c_str()
                    : "episodes ending at goal, collision or timeout",
      o.rays, o.alpha_scale, o.seeds);

  const LocalizationMode modes[] = {LocalizationMode::scan_to_map, LocalizationMode::icp_slam,
                                    LocalizationMode::odometry, LocalizationMode::ground_truth,
                                    LocalizationMode::mcl};
  std::printf("%-13s %8s %8s %8s %8s %8s %8s %8s %8s %8s %6s %5s\n", "mode", "ATE m", "worst",
              "ep.worst", "final m", "map acc", "worst", "cpu us", "med us", "p95 us", "corr",
              "eps");
  std::vector<Summary> sums;
  for (const auto mode : modes) {
    GridMapperParams p;
    p.mode = mode;
    // The mapper's motion model is told the world's noise (covariance, gate, MCL).
    p.odom_alpha1 *= o.alpha_scale;
    p.odom_alpha2 *= o.alpha_scale;
    p.odom_alpha3 *= o.alpha_scale;
    p.odom_alpha4 *= o.alpha_scale;
    Summary s;
    for (int k = 0; k < o.seeds; ++k) {
      const std::uint64_t seed = 1000 + static_cast<std::uint64_t>(k);
      std::optional<OccupancyGrid> prior;
      if (mode == LocalizationMode::mcl) {
        // MCL runs on a map saved by an earlier run: one built at the true poses with another
        // seed (another random walk).
        GridMapperParams gt;
        gt.mode = LocalizationMode::ground_truth;
        OccupancyGrid g;
        run(gt, o, seed + 500, std::nullopt, &g);
        prior = g;
      }
      s.runs.push_back(run(p, o, seed, prior));
      if (o.per_seed) {
        const RunFigures& r = s.runs.back();
        std::printf("  %-11s seed %llu: ATE %.4f  worst episode %.4f  final %.4f  map %.4f\n",
                    to_string(mode).c_str(), static_cast<unsigned long long>(seed), r.ate,
                    r.worst_episode, r.final_error, r.accuracy);
      }
    }
    std::printf("%-13s %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %8.1f %8.1f %8.1f %6.2f %5.0f\n",
                to_string(mode).c_str(), s.mean(&RunFigures::ate), s.max(&RunFigures::ate),
                s.max(&RunFigures::worst_episode), s.mean(&RunFigures::final_error),
                s.mean(&RunFigures::accuracy), s.min(&RunFigures::accuracy),
                s.mean(&RunFigures::us_cpu), s.mean(&RunFigures::us_median),
                s.max(&RunFigures::us_p95), s.mean(&RunFigures::corrected),
                s.mean(&RunFigures::episodes));
    sums.push_back(s);
  }
  std::printf(
      "\n(ATE = RMSE of position over the whole run; worst = over the seeds; ep.worst = "
      "the worst single episode; map acc = fraction of observed cells classified "
      "correctly; cpu us = thread CPU time per update, mean; med/p95 us = wall clock; "
      "corr = fraction of steps a scan match corrected the pose; eps = episodes per run)\n\nBars, "
      "on the mean over seeds; the default mode is %s:\n",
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
