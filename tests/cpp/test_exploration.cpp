// The frontier bonus (agent.hpp ExplorationParams) and the grid's window query behind it
// (GridMapper::count_cells): learning-only, from the unknown cells near the robot
// (docs/learning.md).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "gtsom_nav/agent.hpp"
#include "gtsom_nav/grid_mapper.hpp"

using namespace gtsom_nav;

namespace {

constexpr double kPi = 3.14159265358979323846;

RangeScan ring_scan(double r) {
  RangeScan s;
  s.angle_min = -kPi;
  s.angle_increment = 2.0 * kPi / 16;
  s.range_max = 4.0;
  s.ranges.assign(16, r);
  return s;
}

AgentParams frontier_params(double bonus, std::uint64_t seed = 3) {
  AgentParams p;
  p.seed = seed;
  p.mapper.mode = LocalizationMode::ground_truth;
  p.exploration.frontier_bonus = bonus;
  p.world.max_steps = 200;
  return p;
}

}  // namespace

TEST(GridMapperCountCells, UnknownUntilAScanThenUnchangedByTheSameScan) {
  GridMapperParams mp;
  mp.mode = LocalizationMode::ground_truth;
  GridMapper m(mp, 0);
  m.reset_episode({0.0, 0.0, 0.0});
  const CellCount empty = m.count_cells(0.0, 0.0, 1.0);
  // A 1 m disc at 0.05 m cells: about pi / 0.0025 = 1257 cells, every one unknown.
  EXPECT_NEAR(static_cast<double>(empty.total), kPi / 0.0025, 40.0);
  EXPECT_EQ(empty.unknown, empty.total);
  const CellCount far = m.count_cells(500.0, 500.0, 1.0);  // beyond the grid: unknown
  EXPECT_EQ(far.unknown, far.total);

  const RangeScan scan = ring_scan(0.8);  // a ring of walls 0.8 m away
  const Pose2D here{0.0, 0.0, 0.0};
  m.update(scan, Odometry{}, &here);
  const CellCount seen = m.count_cells(0.0, 0.0, 1.0);
  EXPECT_EQ(seen.total, empty.total);
  // 16 rays clear 16 lines of cells (MRPT inserts rays, not sectors): ~200 of the ~1257.
  EXPECT_LT(seen.unknown + 100, empty.unknown);
  // The window is as known as this scan can make it: the same scan again gains nothing.
  m.update(scan, Odometry{}, &here);
  EXPECT_EQ(m.count_cells(0.0, 0.0, 1.0).unknown, seen.unknown);

  EXPECT_THROW(m.count_cells(0.0, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(m.count_cells(std::nan(""), 0.0, 1.0), std::invalid_argument);
}

TEST(ExplorationParams, AreValidatedByName) {
  for (double bad : {-1.0, std::nan(""), HUGE_VAL}) {
    AgentParams p;
    p.exploration.frontier_bonus = bad;
    try {
      Agent a(Maze::builtin("cross"), p);
      FAIL() << "accepted frontier_bonus " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(
                    "AgentParams.exploration: ExplorationParams.frontier_bonus must be finite"),
                std::string::npos)
          << e.what();
    }
  }
  for (double bad : {0.0, 11.0, std::nan("")}) {
    ExplorationParams e;
    e.frontier_radius = bad;
    EXPECT_THROW(e.validate(), std::invalid_argument) << bad;
  }
  AgentParams p;
  p.q_learning.trace_decay = 2.0;
  EXPECT_THROW(Agent(Maze::builtin("cross"), p), std::invalid_argument);
}

TEST(FrontierBonus, PositiveInAnUnknownMapThenZeroAndNeverInTheRecordedReward) {
  Agent a(Maze::builtin("cross"), frontier_params(2.0));
  double first_bonus = 0.0, late_bonus = 0.0;  // per step: episode 0, episodes 25-29
  int first_steps = 0, late_steps = 0;
  for (int e = 0; e < 30; ++e) {
    a.begin_episode();
    double rewards = 0.0;
    while (a.in_episode()) {
      const AgentStep s = a.step();
      EXPECT_GE(s.exploration_bonus, 0.0);
      rewards += s.reward;
      if (e == 0) {
        first_bonus += s.exploration_bonus;
        ++first_steps;
      } else if (e >= 25) {
        late_bonus += s.exploration_bonus;
        ++late_steps;
      }
      // The learner saw reward + bonus: a held decision's pending return (SUM) right after the
      // step includes it, when the step did not end the decision's episode.
      const QLearner& q = a.learner();
      if (s.outcome == Outcome::running && q.pending_steps() == 1) {
        EXPECT_DOUBLE_EQ(q.pending_return(), s.reward + s.exploration_bonus);
      }
    }
    // episodes.csv keeps the task's reward: the bonus is not in total_reward.
    EXPECT_EQ(a.history().back().total_reward, rewards);
  }
  ASSERT_GT(first_steps, 0);
  ASSERT_GT(late_steps, 0);
  first_bonus /= first_steps;
  late_bonus /= late_steps;
  EXPECT_GT(first_bonus, 0.0);
  // Later the maze around the robot is mapped: the bonus per step has mostly gone. What is
  // left is the few cells a new viewpoint still reveals.
  EXPECT_LT(late_bonus, 0.2 * first_bonus) << first_bonus << " " << late_bonus;
}

TEST(FrontierBonus, OffByDefaultAndThenTheRunIsUnchanged) {
  AgentParams p = frontier_params(0.0);
  Agent a(Maze::builtin("cross"), p), b(Maze::builtin("cross"), p);
  a.begin_episode();
  while (a.in_episode()) EXPECT_EQ(a.step().exploration_bonus, 0.0);
  b.run(1);
  EXPECT_EQ(a.history().back().total_reward, b.history().back().total_reward);
  EXPECT_EQ(a.history().back().steps, b.history().back().steps);
  // With the bonus, the same seed learns from other rewards: the run differs, reproducibly.
  Agent c(Maze::builtin("cross"), frontier_params(5.0)),
      d(Maze::builtin("cross"), frontier_params(5.0));
  const auto rc = c.run(8), rd = d.run(8);
  for (std::size_t e = 0; e < rc.size(); ++e) {
    EXPECT_EQ(rc[e].total_reward, rd[e].total_reward);
    EXPECT_EQ(rc[e].steps, rd[e].steps);
  }
}
