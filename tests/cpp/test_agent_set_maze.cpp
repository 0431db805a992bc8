// Agent::set_maze: a trained agent in a changed world (a moved goal: the same place; another
// maze: a new place), the unit prior its new states start from, and the refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "gtsom_nav/agent.hpp"

using namespace gtsom_nav;

namespace {

AgentParams prior_params(std::uint64_t seed) {
  AgentParams p;  // the default mapper, GTSOM states
  p.seed = seed;
  p.state_space.unit_prior = true;
  return p;
}

// The cross with its goal moved from the north arm's end to the west one's, and the west
// start to the north (same walls, same name).
Maze cross_goal_west() {
  const Maze c = Maze::builtin("cross");
  const double d = c.goal().y, pi = 3.14159265358979323846;
  return Maze(c.walls(), {{d, 0.0, pi}, {0.0, d, -pi / 2}, {0.0, -d, pi / 2}},
              Goal{-d, 0.0, c.goal().radius}, "cross");
}

std::string bytes_of(const Agent& a) {
  std::ostringstream os(std::ios::binary);
  a.save(os);
  return os.str();
}

}  // namespace

TEST(AgentSetMaze, TheSamePlaceKeepsStatesQValuesAndMapAndTheCheckpointNamesTheNewMaze) {
  Agent a(Maze::builtin("cross"), prior_params(3));
  a.run(4);
  const int states = a.state_space().n_states();
  const int units = a.gtsom().n_units();
  const auto q = a.learner().q_values(a.state_space().states().front().id);
  const Maze moved = cross_goal_west();
  ASSERT_NE(moved.content_hash(), Maze::builtin("cross").content_hash());
  a.set_maze(moved);
  EXPECT_EQ(a.maze().content_hash(), moved.content_hash());
  EXPECT_DOUBLE_EQ(a.world().maze().goal().x, moved.goal().x);
  EXPECT_EQ(a.state_space().n_states(), states);
  EXPECT_EQ(a.gtsom().n_units(), units);
  EXPECT_EQ(a.learner().q_values(a.state_space().states().front().id), q);
  // The checkpoint is of the new maze: the old one (same name) is refused, the new one
  // continues bit for bit.
  const std::string data = bytes_of(a);
  std::istringstream old_in(data);
  EXPECT_THROW(Agent::load(Maze::builtin("cross"), prior_params(3), old_in), std::runtime_error);
  std::istringstream in(data);
  Agent b = Agent::load(moved, prior_params(3), in);
  const auto ra = a.run(2), rb = b.run(2);
  for (std::size_t e = 0; e < ra.size(); ++e) {
    EXPECT_EQ(ra[e].total_reward, rb[e].total_reward);
    EXPECT_EQ(ra[e].steps, rb[e].steps);
  }
  EXPECT_EQ(bytes_of(a), bytes_of(b));
}

TEST(AgentSetMaze, ANewPlaceDropsStatesAndMapKeepsTheNetworkAndSeedsNewStatesFromTheUnitPrior) {
  Agent a(Maze::builtin("cross"), prior_params(5));
  a.run(6);
  ASSERT_GT(a.state_space().n_states(), 0);
  // The mean Q-values of each unit's states, by hand.
  std::map<UnitId, std::vector<double>> mean;
  std::map<UnitId, int> count;
  for (const StateInfo& s : a.state_space().states()) {
    const auto q = a.learner().q_values(s.id);
    auto& m = mean[s.unit];
    if (m.empty()) m.assign(q.size(), 0.0);
    for (std::size_t k = 0; k < q.size(); ++k) m[k] += q[k];
    ++count[s.unit];
  }
  for (auto& [unit, m] : mean)
    for (double& v : m) v /= count[unit];
  const auto weights = a.gtsom().weights();
  const std::int64_t created = a.state_space().n_created();
  // The cross again, as a new place: the robot at start 0 sees what it saw there before, so
  // its first winner is a unit that has won (and owned states) before.
  a.set_maze(Maze::builtin("cross"), /*new_place=*/true);
  EXPECT_EQ(a.maze().name(), "cross");
  EXPECT_EQ(a.state_space().n_states(), 0);
  EXPECT_EQ(a.learner().n_states(), 0);
  EXPECT_EQ(a.gtsom().weights(), weights);
  EXPECT_EQ(a.mapper().episode_records().size(), 0u);  // a fresh mapper
  // The first state of the next episode is new; its unit had states: it starts from their mean.
  a.begin_episode(0);
  const std::vector<StateInfo> now = a.state_space().states();
  ASSERT_EQ(now.size(), 1u);
  EXPECT_GE(now[0].id, 0);
  EXPECT_EQ(now[0].id, created);  // ids go on: never reused within the agent's learner
  const auto it = mean.find(now[0].unit);
  ASSERT_NE(it, mean.end()) << "the first winner owned no state before the move";
  // Shifted so that the best action starts at the initial value.
  const auto q = a.learner().q_values(now[0].id);
  ASSERT_EQ(q.size(), it->second.size());
  const double best = *std::max_element(it->second.begin(), it->second.end());
  for (std::size_t k = 0; k < q.size(); ++k)
    EXPECT_DOUBLE_EQ(q[k], it->second[k] - best + prior_params(5).q_learning.initial_value);
  while (a.in_episode()) a.step();
  // The priors survive a checkpoint.
  const std::string data = bytes_of(a);
  std::istringstream in(data);
  Agent b = Agent::load(Maze::builtin("cross"), prior_params(5), in);
  EXPECT_EQ(bytes_of(b), data);
}

TEST(AgentSetMaze, WithoutTheUnitPriorNewStatesStartFromTheInitialValue) {
  AgentParams p;
  p.seed = 5;
  Agent a(Maze::builtin("cross"), p);
  a.run(6);
  a.set_maze(Maze::builtin("t_maze"), /*new_place=*/true);
  a.begin_episode(0);
  const auto q = a.learner().q_values(a.state_space().states().front().id);
  for (double v : q) EXPECT_EQ(v, p.q_learning.initial_value);
}

TEST(AgentSetMaze, TheUnitPriorChangesNothingBeforeAMove) {
  AgentParams with = prior_params(4), without = prior_params(4);
  without.state_space.unit_prior = false;
  Agent a(Maze::builtin("cross"), with), b(Maze::builtin("cross"), without);
  const auto ra = a.run(8), rb = b.run(8);
  for (std::size_t e = 0; e < ra.size(); ++e) {
    EXPECT_EQ(ra[e].total_reward, rb[e].total_reward);
    EXPECT_EQ(ra[e].n_states, rb[e].n_states);
  }
  // The same place (a moved goal) is not a move to a new place: still nothing changes.
  a.set_maze(Maze::builtin("cross"));
  b.set_maze(Maze::builtin("cross"));
  EXPECT_EQ(a.run(3)[2].total_reward, b.run(3)[2].total_reward);
}

TEST(AgentSetMaze, RefusalsChangeNothing) {
  AgentParams p = prior_params(2);
  p.world.robot_radius = 0.3;  // fits the cross's 1 m corridors
  Agent a(Maze::builtin("cross"), p);
  a.run(2);
  const std::string before = bytes_of(a);
  // 0.5 m corridors: a maze (the default robot fits), but not for this robot.
  const Maze narrow = Maze::from_ascii("#######\n#S...G#\n#######\n", 0.5);
  EXPECT_THROW(a.set_maze(narrow), std::invalid_argument);
  EXPECT_EQ(bytes_of(a), before);
  a.begin_episode();
  EXPECT_THROW(a.set_maze(Maze::builtin("t_maze")), std::logic_error);
}

TEST(AgentSetMaze, TheSameCallsGiveTheSameAgentBitForBit) {
  auto make = [] {
    Agent a(Maze::builtin("cross"), prior_params(9));
    a.run(3);
    a.set_maze(Maze::builtin("corridor"), true);
    a.run(3);
    a.set_maze(Maze::builtin("cross"), true);
    a.run(2);
    return bytes_of(a);
  };
  EXPECT_EQ(make(), make());
}
