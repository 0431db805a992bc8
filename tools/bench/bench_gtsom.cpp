// Steps per second of the GTSOM network on a seeded 16-sensor random walk (z has 32
// components), at about 20, 100 and 500 units. The network is grown to size with a cap
// (max_units) and then timed on fresh inputs, so the size holds during the measurement; each
// stimulus reading in turn (the literal one with the paper's other values, GtsomParams::paper()).
// Usage: bench_gtsom [steps]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "gtsom_nav/gtsom.hpp"

namespace {

std::vector<double> random_walk(int steps, int dim, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> step(0.0, 0.05);
  std::vector<double> xs(static_cast<std::size_t>(steps) * dim);
  std::vector<double> cur(dim, 0.5);
  for (int t = 0; t < steps; ++t) {
    for (int i = 0; i < dim; ++i) {
      cur[i] = std::clamp(cur[i] + step(rng), 0.0, 1.0);
      xs[static_cast<std::size_t>(t) * dim + i] = cur[i];
    }
  }
  return xs;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 300000;
  constexpr int kDim = 16;
  const std::vector<double> grow = random_walk(200000, kDim, 1);
  const std::vector<double> run = random_walk(steps, kDim, 2);
  std::printf("GTSOM C++ step, 16 inputs (z: 32), %d timed steps per size\n", steps);
  std::printf("%-22s %6s %6s %12s %10s %12s\n", "stimulus", "target", "units", "best steps/s",
              "ns/step", "median");
  using gtsom_nav::StimulusMode;
  for (auto mode :
       {StimulusMode::winner_only, StimulusMode::all_units, StimulusMode::winner_and_neighbours})
    for (int target : {20, 100, 500}) {
      // The literal stimulus with the paper's other values, the others on the defaults.
      gtsom_nav::GtsomParams p = mode == StimulusMode::all_units ? gtsom_nav::GtsomParams::paper()
                                                                 : gtsom_nav::GtsomParams{};
      p.stimulus = mode;
      p.max_units = target;
      p.habituation_threshold = 1.0;  // grow quickly to the target size
      p.activity_threshold = 0.999;
      p.removal_habituation = 1.0;
      gtsom_nav::Gtsom g(kDim, p);
      for (int t = 0; g.n_units() < target && t < 200000; ++t) g.step(&grow[t * kDim]);
      const int units = g.n_units();
      // Best and median of 5 rounds on the same inputs from the same grown network (copies), so
      // that other load on the machine shows as spread, not as a lower figure.
      std::vector<double> rates;
      long long checksum = 0;
      int edges_after = 0, units_after = 0;
      for (int round = 0; round < 5; ++round) {
        gtsom_nav::Gtsom net = g;
        checksum = 0;
        const auto t0 = std::chrono::steady_clock::now();
        for (int t = 0; t < steps; ++t)
          checksum += net.step(&run[static_cast<std::size_t>(t) * kDim]).winner;
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        rates.push_back(steps / s);
        edges_after = net.n_edges();
        units_after = net.n_units();
      }
      std::sort(rates.begin(), rates.end());
      std::printf(
          "%-22s %6d %6d %12.0f %10.1f %12.0f   (after: %d units, %d edges; checksum %lld)\n",
          mode == StimulusMode::winner_only ? "winner only (default)"
          : mode == StimulusMode::all_units ? "all units (paper)"
                                            : "winner+neighbours",
          target, units, rates.back(), 1e9 / rates.back(), rates[2], units_after, edges_after,
          checksum);
    }
  return 0;
}
