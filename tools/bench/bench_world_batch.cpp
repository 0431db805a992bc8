// How to spread one step of N worlds over threads: WorldBatch's persistent pool (1 thread,
// 2 threads) against a std::thread started per chunk and per step, in C++ alone
// (no Python). Cross maze, 16 rays, uniform random actions, NEXT_STEP autoreset as WorldBatch
// does. Prints env-steps per second (wall time, best of `rounds`); asserts nothing.
//
//   bench_world_batch [num_worlds=16] [rounds=5] [seconds_per_round=0.5]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <thread>
#include <vector>

#include "gtsom_nav/world_batch.hpp"

using namespace gtsom_nav;

namespace {

using Clock = std::chrono::steady_clock;

// Best env-steps/s of `rounds` rounds of step(actions row) for `seconds` each.
double best_rate(const std::function<void(const std::int64_t*)>& step,
                 const std::vector<std::int64_t>& actions, int n, int rounds, double seconds) {
  const int rows = int(actions.size()) / n;
  double best = 0;
  for (int r = 0; r < rounds; ++r) {
    long steps = 0;
    const Clock::time_point t0 = Clock::now();
    double dt = 0;
    do {
      for (int t = 0; t < rows; ++t) step(actions.data() + std::size_t(t) * n);
      steps += long(rows) * n;
      dt = std::chrono::duration<double>(Clock::now() - t0).count();
    } while (dt < seconds);
    best = std::max(best, double(steps) / dt);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 16;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 5;
  const double seconds = argc > 3 ? std::atof(argv[3]) : 0.5;
  const Maze maze = Maze::builtin("cross");
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> pick(0, 2);
  std::vector<std::int64_t> actions(std::size_t(1024) * n);
  for (auto& a : actions) a = pick(rng);
  std::vector<float> obs(std::size_t(n) * 16);
  std::vector<double> reward(static_cast<std::size_t>(n));
  std::vector<char> term(static_cast<std::size_t>(n)), trunc(static_cast<std::size_t>(n));
  BatchOutput out;
  out.observation = obs.data();
  out.reward = reward.data();
  out.terminated = reinterpret_cast<bool*>(term.data());
  out.truncated = reinterpret_cast<bool*>(trunc.data());

  std::printf("%d worlds, cross maze, 16 rays, uniform random actions; best of %d x %.2f s, wall\n",
              n, rounds, seconds);
  for (int threads : {1, 2}) {
    WorldBatch batch(maze, WorldParams{}, n, threads);
    const double rate =
        best_rate([&](const std::int64_t* a) { batch.step(a, out); }, actions, n, rounds, seconds);
    std::printf("  WorldBatch, persistent pool, %d thread(s)   %12.0f env-steps/s  %6.2f us/step\n",
                threads, rate, 1e6 * n / rate);
  }
  // The alternative: a std::thread per chunk, started and joined every step.
  {
    std::vector<World> worlds;
    for (int i = 0; i < n; ++i) worlds.emplace_back(maze, WorldParams{}, std::uint64_t(i));
    auto chunk = [&](const std::int64_t* a, int lo, int hi) {
      for (int i = lo; i < hi; ++i) {
        World& w = worlds[std::size_t(i)];
        const WorldStep& s = w.episode_over() ? w.reset() : w.step(static_cast<Action>(a[i]));
        for (int k = 0; k < 16; ++k)
          obs[std::size_t(i) * 16 + k] = float(s.scan.ranges[std::size_t(k)] / 4.0);
        reward[std::size_t(i)] = s.reward;
      }
    };
    const double rate = best_rate(
        [&](const std::int64_t* a) {
          std::thread t(chunk, a, n / 2, n);
          chunk(a, 0, n / 2);
          t.join();
        },
        actions, n, rounds, seconds);
    std::printf("  std::thread per chunk per step, 2 threads  %12.0f env-steps/s  %6.2f us/step\n",
                rate, 1e6 * n / rate);
  }
  return 0;
}
