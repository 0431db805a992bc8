// The agent end to end: determinism, and the planning level learning the cross maze on grid
// states with ground-truth poses (the baseline the prototype of docs/design.md §8 learnt with).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "gtsom_nav/agent.hpp"
#include "gtsom_nav/scan_reduction.hpp"

using namespace gtsom_nav;

namespace {

AgentParams grid_params(std::uint64_t seed) {
  AgentParams p;
  p.seed = seed;
  p.mapper.mode = LocalizationMode::ground_truth;
  p.state_space.kind = StateSpaceKind::grid;
  p.state_space.cell_size = 0.5;
  p.state_space.origin_x = -0.25;  // corridor centres at cell centres
  p.state_space.origin_y = -0.25;
  p.world.max_steps = 300;
  return p;
}

double success(const std::vector<EpisodeRecord>& h, std::size_t from, std::size_t to) {
  int goals = 0;
  for (std::size_t e = from; e < to; ++e) goals += h[e].outcome == Outcome::goal;
  return static_cast<double>(goals) / static_cast<double>(to - from);
}

}  // namespace

TEST(Agent, SameSeedGivesTheSameRunBitForBit) {
  AgentParams p;  // the default mapper and GTSOM states
  p.seed = 7;
  Agent a(Maze::builtin("cross"), p), b(Maze::builtin("cross"), p);
  const auto ra = a.run(5), rb = b.run(5);
  ASSERT_EQ(ra.size(), 5u);
  for (std::size_t e = 0; e < ra.size(); ++e) {
    EXPECT_EQ(ra[e].total_reward, rb[e].total_reward);
    EXPECT_EQ(ra[e].steps, rb[e].steps);
    EXPECT_EQ(ra[e].outcome, rb[e].outcome);
    EXPECT_EQ(ra[e].n_units, rb[e].n_units);
    EXPECT_EQ(ra[e].n_states, rb[e].n_states);
    EXPECT_EQ(ra[e].ate, rb[e].ate);
  }
  EXPECT_TRUE(a.gtsom().weights() == b.gtsom().weights());
  Agent c(Maze::builtin("cross"), [&] {
    auto q = p;
    q.seed = 8;
    return q;
  }());
  const auto rc = c.run(5);
  bool differs = false;
  for (std::size_t e = 0; e < rc.size(); ++e) differs |= rc[e].total_reward != ra[e].total_reward;
  EXPECT_TRUE(differs) << "another seed gave the same five episodes";
}

TEST(Agent, EpisodeRecordsAddUp) {
  Agent a(Maze::builtin("cross"), grid_params(1));
  std::int64_t steps = 0;
  for (const EpisodeRecord& r : a.run(10)) {
    EXPECT_NE(r.outcome, Outcome::running);
    EXPECT_GE(r.steps, 1);
    steps += r.steps;
    // -1 per step but the last, whose reward is the outcome's (docs/design.md §6).
    const double last = r.outcome == Outcome::goal        ? 100.0
                        : r.outcome == Outcome::collision ? -100.0
                                                          : -1.0;
    EXPECT_DOUBLE_EQ(r.total_reward, -(r.steps - 1) + last);
    EXPECT_EQ(r.ate, 0.0);  // ground-truth localization
  }
  EXPECT_EQ(a.total_steps(), steps);
  EXPECT_EQ(a.history().size(), 10u);
}

TEST(Agent, StepOutsideAnEpisodeIsRefused) {
  Agent a(Maze::builtin("cross"), grid_params(2));
  EXPECT_THROW(a.step(), std::logic_error);
  a.begin_episode();
  EXPECT_THROW(a.begin_episode(), std::logic_error);
}

TEST(Agent, BadParamsNameTheSection) {
  AgentParams p;
  p.gtsom.activity_threshold = 2.0;
  try {
    Agent a(Maze::builtin("cross"), p);
    FAIL() << "accepted a_T = 2";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("AgentParams.gtsom"), std::string::npos) << e.what();
  }
}

// The grid-state agent learns the cross maze: over 3 seeds, the success rate of the last 30
// of 150 episodes is well above that of the first 30.
TEST(Agent, GridStateAgentLearnsTheCrossMaze) {
  double first = 0.0, last = 0.0;
  for (std::uint64_t seed : {0, 1, 2}) {
    Agent a(Maze::builtin("cross"), grid_params(seed));
    const auto h = a.run(150);
    first += success(h, 0, 30) / 3.0;
    last += success(h, 120, 150) / 3.0;
  }
  EXPECT_GT(last, 0.8);
  EXPECT_GT(last, first + 0.4);
}

TEST(ScanReduction, SectorMinimumClippedScaledAndNoReturnReadsOne) {
  const double nan = std::nan("");
  const std::vector<double> ranges{1.0, 2.0, nan, nan, 9.0, 0.5, 3.0, 3.0};
  EXPECT_EQ(reduce_ranges(ranges, 4, 4.0), (std::vector<double>{0.25, 1.0, 0.125, 0.75}));
  // More sectors than rays: the empty sectors read 1 (ray i in sector floor(i * 16 / 8)).
  const std::vector<double> many = reduce_ranges(ranges, 16, 4.0);
  EXPECT_EQ(many[0], 0.25);
  EXPECT_EQ(many[1], 1.0);
  EXPECT_EQ(many[2], 0.5);
  EXPECT_THROW(reduce_ranges(ranges, 0, 4.0), std::invalid_argument);
  EXPECT_THROW(reduce_ranges(ranges, 4, 0.0), std::invalid_argument);
}

TEST(Agent, GtsomInputSectorsSetTheNetworkInputAndAreChecked) {
  AgentParams p;
  EXPECT_EQ(Agent(Maze::cross(), p).gtsom().input_dim(), 16);  // 0: the raw scan
  p.world.n_rays = 181;
  p.world.fov = 3.14159265358979323846;
  p.world.range_max = 20.0;
  p.gtsom_input.sectors = 16;
  p.gtsom_input.clip_range = 8.0;
  Agent agent(Maze::cross(), p);
  EXPECT_EQ(agent.gtsom().input_dim(), 16);
  agent.run(2);
  p.gtsom_input.sectors = 182;
  EXPECT_THROW(Agent(Maze::cross(), p), std::invalid_argument);
}

// Each record names the start its episode began at: the world's draw (where the trace's
// episode start stands), the index asked for, or -1 for an episode begun on an observation
// from outside; a checkpoint keeps them.
TEST(Agent, EpisodeRecordsNameTheirStart) {
  AgentParams p = grid_params(4);
  p.world.max_steps = 30;
  const Maze maze = Maze::builtin("cross");
  Agent a(maze, p);
  a.set_recording(true);
  const auto records = a.run(12);
  std::vector<Pose2D> began;
  for (const AgentStep& s : a.trace())
    if (s.action == -1) began.push_back(s.true_pose);
  ASSERT_EQ(began.size(), records.size());
  int seen_nonzero = 0;
  for (std::size_t e = 0; e < records.size(); ++e) {
    const int k = records[e].start_index;
    ASSERT_GE(k, 0);
    ASSERT_LT(k, static_cast<int>(maze.starts().size()));
    EXPECT_NEAR(began[e].x, maze.starts()[static_cast<std::size_t>(k)].x, 1e-6) << e;
    EXPECT_NEAR(began[e].y, maze.starts()[static_cast<std::size_t>(k)].y, 1e-6) << e;
    seen_nonzero += k != 0;
  }
  EXPECT_GT(seen_nonzero, 0) << "12 episodes all began at start 0";
  a.set_recording(false);
  a.begin_episode(1);
  while (a.in_episode()) a.step();
  EXPECT_EQ(a.history().back().start_index, 1);
  // From outside: the world's first observation at start 2, given as a live robot gives it.
  World elsewhere(maze, p.world, 77);
  WorldStep first = elsewhere.reset_at(2);
  a.begin_episode(first);
  for (int i = 0; i < 5 && a.in_episode(); ++i) {
    const int action = a.choose_action();
    WorldStep ws = elsewhere.step(static_cast<Action>(action));
    if (i == 4 && ws.outcome == Outcome::running) ws.outcome = Outcome::timeout;
    a.observe(ws);
  }
  ASSERT_FALSE(a.in_episode());
  EXPECT_EQ(a.history().back().start_index, -1);
  std::stringstream buf;
  a.save(buf, "t");
  const Agent b = Agent::load(maze, p, buf, "t");
  ASSERT_EQ(b.history().size(), a.history().size());
  for (std::size_t e = 0; e < a.history().size(); ++e)
    EXPECT_EQ(b.history()[e].start_index, a.history()[e].start_index) << "episode " << e;
}
