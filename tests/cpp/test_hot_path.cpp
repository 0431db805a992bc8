// The per-step hot paths allocate nothing once the structures they grow have stopped growing
// (no string, allocation or exception set-up on the success path of a per-step check). This
// executable replaces the global operator new with a counting one, which is why it is
// separate from the other tests. Counts, not times: the property holds on any machine.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <utility>
#include <vector>

#include "gtsom_nav/agent.hpp"
#include "gtsom_nav/gtsom.hpp"
#include "gtsom_nav/maze.hpp"
#include "gtsom_nav/world.hpp"
#include "test_world_mazes.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// GCC pairs the `new` expressions it inlines with the std::free below and warns (a false
// positive: the replaced new and delete are malloc and free).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

// Every allocating form of operator new funnels into these two (the nothrow and aligned
// forms of libstdc++ call them or are not used by the code under test).
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace gtsom_nav {
namespace {

long allocations() { return g_allocations.load(std::memory_order_relaxed); }

// The counter itself must see the allocations of the code under test, or every test below
// would pass vacuously.
TEST(HotPath, TheCounterSeesAllocations) {
  const long before = allocations();
  auto* v = new std::vector<int>(100);
  const long after = allocations();
  delete v;
  EXPECT_GE(after - before, 2);  // the vector object and its buffer
}

// World::step and World::reset reuse their buffers (the scan, the Box2D bodies): steps and
// resets in a loop allocate nothing, in the cross and in the 41 m x 41 m maze with its
// static wall grid.
TEST(HotPath, WorldStepsAndResetsAllocateNothing) {
  for (const Maze& maze : {Maze::builtin("cross"), testing::ascii_maze(20, 7, 30)}) {
    World world(maze, WorldParams{}, 3);
    world.reset();
    world.step(Action::forward);  // first touch of every buffer
    std::mt19937_64 rng(11);
    const long before = allocations();
    int steps = 0, resets = 0;
    for (int i = 0; i < 4000; ++i) {
      if (world.episode_over()) {
        world.reset();
        ++resets;
        continue;
      }
      world.step(static_cast<Action>(rng() % 3));
      ++steps;
    }
    EXPECT_EQ(allocations() - before, 0)
        << maze.name() << ": " << steps << " steps, " << resets << " resets";
    EXPECT_GT(resets, 10) << maze.name();
  }
}

// Gtsom::step on a network whose units and edges do not change allocates nothing: the
// distance buffer, the habituation and temporal-memory updates work in place.
TEST(HotPath, GtsomStepsThatChangeNoStructureAllocateNothing) {
  Gtsom net(16);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Eigen::VectorXd> prototypes(5, Eigen::VectorXd(16));
  for (auto& p : prototypes)
    for (int i = 0; i < 16; ++i) p[i] = uniform(rng);
  Eigen::VectorXd x(16);
  long steady_steps = 0, steady_allocations = 0;
  for (int t = 0; t < 40000; ++t) {  // docs/design.md's dwell stream
    const auto& p = prototypes[static_cast<std::size_t>((t / 50) % 5)];
    for (int i = 0; i < 16; ++i) x[i] = p[i] + noise(rng);
    const int units = net.n_units(), edges = net.n_edges();
    const long before = allocations();
    net.step(x);
    const long used = allocations() - before;
    if (t >= 20000 && net.n_units() == units && net.n_edges() == edges) {
      ++steady_steps;
      steady_allocations += used;
    }
  }
  EXPECT_GT(steady_steps, 10000);
  EXPECT_EQ(steady_allocations, 0);
}

// The whole agent with a mapper that runs no ICP (ground truth, odometry): a step that
// creates no state, changes no unit or edge (the network's edge list), does not extend the map
// (odometry drifts the estimate into new cells now and then) and does not end the episode
// allocates nothing (world, GTSOM, grid insertion, state identification, Q-learning). MRPT's CICP
// allocates inside every match (its pair lists and Eigen temporaries), so the ICP modes are not
// held to this; bench_agent prints their allocations per step.
TEST(HotPath, AgentStepsThatGrowNothingAllocateNothingWithoutIcp) {
  for (LocalizationMode mode : {LocalizationMode::ground_truth, LocalizationMode::odometry}) {
    AgentParams params;
    params.seed = 2;
    params.mapper.mode = mode;
    Agent agent(Maze::builtin("cross"), params);
    agent.run(60);  // the map and the state space mostly built
    long steady_steps = 0, steady_allocations = 0, growth_steps = 0;
    for (int e = 0; e < 80; ++e) {
      agent.begin_episode();
      while (agent.in_episode()) {
        // Outside the count: the edge list and the map's size before the step.
        const auto edges_before = agent.gtsom().edges().endpoints;
        const auto map_size = [&agent] {
          const OccupancyGrid g = agent.mapper().occupancy_grid();
          return std::make_pair(g.width, g.height);
        };
        const auto map_before = map_size();
        const long before = allocations();
        const AgentStep step = agent.step();
        const long used = allocations() - before;
        // A new state, unit or edge, or a larger map, may grow a container; the step that ends
        // an episode also files its record (history, group count): per episode, not per step.
        if (step.new_state || step.outcome != Outcome::running ||
            agent.gtsom().edges().endpoints != edges_before || map_size() != map_before) {
          ++growth_steps;
        } else {
          ++steady_steps;
          steady_allocations += used;
        }
      }
    }
    EXPECT_GT(steady_steps, 500) << to_string(mode);
    EXPECT_EQ(steady_allocations, 0)
        << to_string(mode) << " (" << growth_steps << " steps grew something)";
  }
}

}  // namespace
}  // namespace gtsom_nav
