// Wall time of the paper's experiment (cross maze, 150 episodes) in C++, for each mapper
// mode, with GTSOM states and the default parameters. Usage: bench_agent [episodes] [seed]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "gtsom_nav/agent.hpp"

int main(int argc, char** argv) {
  using namespace gtsom_nav;
  const int episodes = argc > 1 ? std::atoi(argv[1]) : 150;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 0;
  std::printf("Agent, cross maze, %d episodes, seed %llu\n", episodes,
              static_cast<unsigned long long>(seed));
  std::printf("%-14s %10s %10s %12s %8s %8s\n", "mapper", "wall s", "steps", "steps/s", "goals",
              "units");
  for (LocalizationMode mode : {LocalizationMode::scan_to_map, LocalizationMode::icp_slam,
                                LocalizationMode::odometry, LocalizationMode::ground_truth}) {
    AgentParams p;
    p.seed = seed;
    p.mapper.mode = mode;
    const auto t0 = std::chrono::steady_clock::now();
    Agent agent(Maze::builtin("cross"), p);
    const auto records = agent.run(episodes);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    int goals = 0;
    for (const auto& r : records) goals += r.outcome == Outcome::goal;
    std::printf("%-14s %10.3f %10lld %12.0f %8d %8d\n", to_string(mode).c_str(), s,
                static_cast<long long>(agent.total_steps()), agent.total_steps() / s, goals,
                agent.gtsom().n_units());
  }
  return 0;
}
