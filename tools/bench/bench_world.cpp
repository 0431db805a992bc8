// World steps per second (issue 3: >= 200,000 from C++ with 16 rays in the cross maze).
// Prints figures; asserts nothing.
//
//   bench_world [steps_per_round=200000] [rounds=7] [maze=cross]
//
// Each policy runs `rounds` rounds of `steps_per_round` steps; an episode that ends is reset at
// once and the reset is timed with the steps. Reported: the best and the median round, in
// thread CPU time (what the world costs; on a shared machine wall time also counts other
// processes) and in wall time (best round).
//   uniform  - actions uniformly at random (an untrained agent; ~6 steps per episode)
//   forward  - Forward until the episode ends (every step drives Box2D)
//   turns    - TurnLeft only (ray casts, no Box2D step), reset every 100 steps
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "gtsom_nav/maze.hpp"
#include "gtsom_nav/world.hpp"

using namespace gtsom_nav;

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Round {
  double cpu, wall;
  long episodes;
};

void bench(const char* name, World& world, long steps, int rounds,
           const std::function<Action()>& policy) {
  std::vector<Round> r;
  double checksum = 0.0;  // keeps the optimiser honest
  world.reset(1);
  for (int k = 0; k < rounds; ++k) {
    long episodes = 0;
    const double c0 = thread_cpu_seconds(), w0 = wall_seconds();
    for (long i = 0; i < steps; ++i) {
      const WorldStep& s = world.step(policy());
      checksum += s.scan.ranges[0] + s.reward;
      if (s.outcome != Outcome::running) {
        world.reset();
        ++episodes;
      }
    }
    r.push_back({thread_cpu_seconds() - c0, wall_seconds() - w0, episodes});
  }
  std::vector<double> cpu, wall;
  for (const Round& x : r) {
    cpu.push_back(x.cpu);
    wall.push_back(x.wall);
  }
  std::sort(cpu.begin(), cpu.end());
  std::sort(wall.begin(), wall.end());
  const double best = cpu.front(), median = cpu[cpu.size() / 2];
  std::printf(
      "  %-8s cpu best %9.0f steps/s (%5.3f us/step)  median %9.0f steps/s   "
      "wall best %9.0f steps/s   %5.1f steps/episode  [%g]\n",
      name, steps / best, 1e6 * best / steps, steps / median, steps / wall.front(),
      double(steps) / std::max(1L, r.front().episodes), checksum);
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 200000;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 7;
  const std::string maze_name = argc > 3 ? argv[3] : "cross";
  if (steps <= 0 || rounds <= 0) {
    std::fprintf(stderr, "usage: bench_world [steps_per_round] [rounds] [maze]\n");
    return 2;
  }
  const WorldParams params;  // the defaults: 16 rays over 360 deg, 4 m, noise on
  World world(Maze::builtin(maze_name), params, 1);
  std::printf(
      "bench_world: maze %s, %d rays, %d Box2D sub-steps per forward move, noise on, "
      "%d rounds x %ld steps\n",
      maze_name.c_str(), params.n_rays, params.substeps, rounds, steps);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> pick(0, 2);
  bench("uniform", world, steps, rounds, [&] { return static_cast<Action>(pick(rng)); });
  bench("forward", world, steps, rounds, [] { return Action::forward; });
  WorldParams turn_params = params;
  turn_params.max_steps = 100;
  World turner(Maze::builtin(maze_name), turn_params, 1);
  bench("turns", turner, steps, rounds, [] { return Action::turn_left; });
  return 0;
}
