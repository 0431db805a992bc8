// World steps per second (the bars: >= 200,000 from C++ with 16 rays in the cross maze; a
// large maze within 1.5x of the cross; a building map of thousands of walls <= 20 us a step).
// Prints figures; asserts nothing.
//
//   bench_world [rounds=7] [maze=all] [seconds_per_round=0.3]
//
// maze: all (the first three), cross, maze41, building, building16k, or any built-in name.
//   cross    - the paper's cross (12 walls)
//   maze41   - a 41 m x 41 m perfect maze of 20 x 20 cells of 1 m, randomized depth-first search,
//              seed 1 (tests/cpp/test_world_mazes.hpp ascii_maze(20, 1))
//   building - a 60 m x 40 m floor of rooms from a 0.1 m occupancy image, ragged walls, seed 1
//              (building_map(60, 40, 1)): 3,614 wall segments, as a map of a building has
//   building16k - 100 m x 60 m, walls twice as ragged (building_map(100, 60, 1, 0.1)): 16,022
// Each policy runs `rounds` rounds of a fixed number of steps, chosen per maze so that a round
// takes about seconds_per_round; an episode that ends is reset at once and the reset is timed
// with the steps. Reported: the best and the median round, in thread CPU time (what the world
// costs; on a shared machine wall time also counts other processes) and in wall time (best).
//   uniform  - actions uniformly at random (an untrained agent; a few steps per episode)
//   forward  - Forward until the episode ends (every step drives Box2D)
//   turns    - TurnLeft only (ray casts, no Box2D step), reset every 100 steps
//   reset    - reset() alone, every call a new episode
// Also: the time to build the World (once per maze).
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
#include "test_world_mazes.hpp"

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

// One round of `steps` calls of `one` (which returns true when an episode began).
Round round_of(long steps, const std::function<bool()>& one) {
  long episodes = 0;
  const double c0 = thread_cpu_seconds(), w0 = wall_seconds();
  for (long i = 0; i < steps; ++i) episodes += one() ? 1 : 0;
  return {thread_cpu_seconds() - c0, wall_seconds() - w0, episodes};
}

void bench(const char* name, World& world, int rounds, double seconds,
           const std::function<Action()>& policy, bool reset_only = false) {
  double checksum = 0.0;  // keeps the optimiser honest
  world.reset(1);
  auto one = [&] {
    if (reset_only) {
      checksum += world.reset().scan.ranges[0];
      return true;
    }
    const WorldStep& s = world.step(policy());
    checksum += s.scan.ranges[0] + s.reward;
    if (s.outcome != Outcome::running) {
      world.reset();
      return true;
    }
    return false;
  };
  // Calibrate: steps per round for about `seconds` of CPU.
  const Round probe = round_of(2000, one);
  const long steps = std::max(2000L, long(2000 * seconds / std::max(probe.cpu, 1e-9)));
  std::vector<Round> r;
  for (int k = 0; k < rounds; ++k) r.push_back(round_of(steps, one));
  std::vector<double> cpu, wall;
  for (const Round& x : r) {
    cpu.push_back(x.cpu);
    wall.push_back(x.wall);
  }
  std::sort(cpu.begin(), cpu.end());
  std::sort(wall.begin(), wall.end());
  const double best = cpu.front(), median = cpu[cpu.size() / 2];
  std::printf(
      "  %-8s cpu best %7.3f us/step (%8.0f steps/s)  median %7.3f us  wall best %7.3f us   "
      "%5.1f steps/episode  %ld steps/round  [%g]\n",
      name, 1e6 * best / steps, steps / best, 1e6 * median / steps, 1e6 * wall.front() / steps,
      double(steps) / std::max(1L, r.front().episodes), steps, checksum);
}

Maze make_maze(const std::string& name) {
  if (name == "maze41") return testing::ascii_maze(20, 1);
  if (name == "building") return testing::building_map(60.0, 40.0, 1);
  if (name == "building16k") return testing::building_map(100.0, 60.0, 1, 0.1);
  return Maze::builtin(name);
}

void bench_maze(const std::string& maze_name, int rounds, double seconds) {
  const Maze maze = make_maze(maze_name);
  const WorldParams params;  // the defaults: 16 rays over 360 deg, 4 m, noise on
  const double c0 = thread_cpu_seconds();
  World world(maze, params, 1);
  const double build = thread_cpu_seconds() - c0;
  std::printf(
      "bench_world: maze %s (%zu walls, %.0f m x %.0f m), %d rays, %d Box2D sub-steps per "
      "forward move, noise on, %d rounds; World built in %.3f ms\n",
      maze_name.c_str(), maze.walls().size(), maze.bounds().max_x - maze.bounds().min_x,
      maze.bounds().max_y - maze.bounds().min_y, params.n_rays, params.substeps, rounds,
      1e3 * build);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> pick(0, 2);
  bench("uniform", world, rounds, seconds, [&] { return static_cast<Action>(pick(rng)); });
  bench("forward", world, rounds, seconds, [] { return Action::forward; });
  WorldParams turn_params = params;
  turn_params.max_steps = 100;
  World turner(maze, turn_params, 1);
  bench("turns", turner, rounds, seconds, [] { return Action::turn_left; });
  bench("reset", world, rounds, seconds, [] { return Action::forward; }, true);
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 7;
  const std::string maze = argc > 2 ? argv[2] : "all";
  const double seconds = argc > 3 ? std::atof(argv[3]) : 0.3;
  if (rounds <= 0 || !(seconds > 0)) {
    std::fprintf(stderr, "usage: bench_world [rounds] [maze|all] [seconds_per_round]\n");
    return 2;
  }
  if (maze == "all") {
    for (const char* m : {"cross", "maze41", "building"}) bench_maze(m, rounds, seconds);
  } else {
    bench_maze(maze, rounds, seconds);
  }
  return 0;
}
