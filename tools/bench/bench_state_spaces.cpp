// The state identifiers of docs/design.md §4/§8 on the cross-maze Agent: first goal and success
// over episodes 101-150, for each variant and reward reading, over several seeds. Prints figures;
// asserts nothing. Usage: bench_state_spaces [seeds=10] [mapper=ground_truth|scan_to_map|...]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gtsom_nav/agent.hpp"

namespace {

using namespace gtsom_nav;

struct Variant {
  const char* name;
  StateSpaceKind kind;
  AnchorMode anchor;
  bool inherit;
};

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 10;
  const std::string mapper = argc > 2 ? argv[2] : "ground_truth";
  const Variant variants[] = {
      {"gtsom (x, y): paper", StateSpaceKind::gtsom, AnchorMode::position, false},
      {"gtsom (x, y, theta)", StateSpaceKind::gtsom, AnchorMode::position_heading, false},
      {"... + inherit: default", StateSpaceKind::gtsom, AnchorMode::position_heading, true},
      {"grid 0.4 m x 4", StateSpaceKind::grid, AnchorMode::position, false},
  };
  std::printf("cross maze, 150 episodes, seeds 0..%d, mapper %s\n", seeds - 1, mapper.c_str());
  std::printf("%-24s %-12s %12s %6s %14s %8s\n", "states", "reward", "first goal", "never",
              "success 101+", "states");
  for (const Variant& v : variants) {
    for (RewardMode mode : {RewardMode::sum, RewardMode::semi_markov}) {
      std::vector<int> firsts;
      std::vector<double> success;
      double states = 0.0;
      for (int seed = 0; seed < seeds; ++seed) {
        AgentParams p;
        p.seed = static_cast<std::uint64_t>(seed);
        p.mapper.mode = localization_mode_from_string(mapper);
        p.state_space.kind = v.kind;
        p.state_space.anchor = v.anchor;
        p.state_space.inherit_values = v.inherit;
        p.q_learning.reward_mode = mode;
        Agent agent(Maze::builtin("cross"), p);
        const auto records = agent.run(150);
        int first = -1, goals = 0;
        for (int e = 0; e < 150; ++e) {
          const bool goal = records[static_cast<std::size_t>(e)].outcome == Outcome::goal;
          if (goal && first < 0) first = e + 1;
          if (goal && e >= 100) ++goals;
        }
        if (first > 0) firsts.push_back(first);
        success.push_back(goals / 50.0);
        states += records.back().n_states;
      }
      std::sort(firsts.begin(), firsts.end());
      std::sort(success.begin(), success.end());
      const std::string first =
          firsts.empty() ? "-" : std::to_string(firsts[firsts.size() / 2]);  // upper median
      std::printf("%-24s %-12s %12s %6d %14.2f %8.0f\n", v.name,
                  mode == RewardMode::sum ? "SUM" : "semi_markov", first.c_str(),
                  seeds - static_cast<int>(firsts.size()), success[success.size() / 2],
                  states / seeds);
    }
  }
  std::printf(
      "first goal: median episode over the seeds that reached it (never: the others); "
      "success: median over seeds of the goal rate in episodes 101-150\n");
  return 0;
}
