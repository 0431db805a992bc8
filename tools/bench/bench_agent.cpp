// Wall time of the paper's experiment (cross maze, 150 episodes) in C++, for each mapper
// mode, with GTSOM states and the default parameters.
// Usage: bench_agent [episodes] [seed] [mode]   (mode: one of the mapper modes; default all four)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include "gtsom_nav/agent.hpp"

// Counts every allocation, to print allocations per step (single-threaded: a plain counter).
static long g_allocations = 0;
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

int main(int argc, char** argv) {
  using namespace gtsom_nav;
  const int episodes = argc > 1 ? std::atoi(argv[1]) : 150;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 0;
  const std::string only = argc > 3 ? argv[3] : "";
  std::printf("Agent, cross maze, %d episodes, seed %llu\n", episodes,
              static_cast<unsigned long long>(seed));
  std::printf("%-14s %10s %10s %12s %10s %12s %8s %8s\n", "mapper", "wall s", "steps", "steps/s",
              "us/step", "allocs/step", "goals", "units");
  for (LocalizationMode mode : {LocalizationMode::scan_to_map, LocalizationMode::icp_slam,
                                LocalizationMode::odometry, LocalizationMode::ground_truth}) {
    if (!only.empty() && to_string(mode) != only) continue;
    AgentParams p;
    p.seed = seed;
    p.mapper.mode = mode;
    const long allocations_before = g_allocations;
    const auto t0 = std::chrono::steady_clock::now();
    Agent agent(Maze::builtin("cross"), p);
    const auto records = agent.run(episodes);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    int goals = 0;
    for (const auto& r : records) goals += r.outcome == Outcome::goal;
    const double steps = static_cast<double>(agent.total_steps());
    std::printf("%-14s %10.3f %10lld %12.0f %10.1f %12.2f %8d %8d\n", to_string(mode).c_str(), s,
                static_cast<long long>(agent.total_steps()), steps / s, 1e6 * s / steps,
                static_cast<double>(g_allocations - allocations_before) / steps, goals,
                agent.gtsom().n_units());
  }
  return 0;
}
