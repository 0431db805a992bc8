// Dyna-Q planning of the learner (q_learner.hpp, planning_steps): the model, the planning
// update by hand, value propagation, removals and checkpoints.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "error_message.hpp"
#include "gtsom_nav/q_learner.hpp"

namespace gtsom_nav {
namespace {

QLearnerParams planning(int steps, double lr = 0.5, double discount = 0.9) {
  QLearnerParams p;
  p.learning_rate = lr;
  p.discount = discount;
  p.epsilon = 0.0;
  p.planning_steps = steps;
  return p;
}

std::string message_of(const QLearnerParams& p) {
  return testing::invalid_argument_message([&] { p.validate(); });
}

TEST(QPlanning, PlanningStepsOutOfRangeIsRefusedNamingTheField) {
  EXPECT_NO_THROW(planning(0).validate());
  EXPECT_NO_THROW(planning(QLearner::kMaxPlanningSteps).validate());
  for (int bad : {-1, QLearner::kMaxPlanningSteps + 1}) {
    const std::string m = message_of(planning(bad));
    EXPECT_NE(m.find("QLearnerParams.planning_steps must be in [0, 100000]"), std::string::npos)
        << m;
  }
  for (double bad : {-0.5, std::nan(""), 1e101}) {
    QLearnerParams p = planning(1);
    p.planning_bonus = bad;
    const std::string m = message_of(p);
    EXPECT_NE(m.find("QLearnerParams.planning_bonus must be in [0, 1e+100]"), std::string::npos)
        << m;
  }
}

TEST(QPlanning, OneTerminalDecisionIsReplayedByHand) {
  QLearner q(planning(1));
  q.add_state(0);
  q.set_q_values(0, {0.0, 0.0, 1.0});
  ASSERT_EQ(q.act(0), 2);
  q.observe_reward(10.0);
  q.end_episode(/*terminal=*/true);
  // Real update: 1 + 0.5 * (10 - 1) = 5.5; the one planning update draws the only model,
  // (0, 2) -> terminal with G = 10: 5.5 + 0.5 * (10 - 5.5) = 7.75.
  EXPECT_DOUBLE_EQ(q.q_values(0)[2], 7.75);
  EXPECT_EQ(q.n_updates(), 1);
  EXPECT_EQ(q.n_planning_updates(), 1);
  EXPECT_EQ(q.update_counts(0)[2], 1);  // planning does not count as an update
  ASSERT_EQ(q.n_modelled(), 1);
  const auto m = q.model(0, 2);
  ASSERT_TRUE(m.has_value());
  EXPECT_DOUBLE_EQ(m->return_value, 10.0);
  EXPECT_DOUBLE_EQ(m->bootstrap, 0.0);
  EXPECT_EQ(m->next_state, kNoState);
  EXPECT_FALSE(q.model(0, 0).has_value());
  EXPECT_THROW((void)q.model(0, 3), std::out_of_range);
  EXPECT_THROW((void)q.model(9, 0), std::out_of_range);
}

TEST(QPlanning, TheModelKeepsTheBootstrapAndTheLastOutcome) {
  QLearnerParams p = planning(1);
  p.reward_mode = RewardMode::semi_markov;
  QLearner q(p);
  q.add_state(0);
  q.add_state(1);
  q.set_q_values(0, {0.0, 0.0, 1.0});
  ASSERT_EQ(q.act(0), 2);
  q.observe_reward(-1.0);
  q.observe_reward(-1.0);
  q.act(1);
  auto m = q.model(0, 2);
  ASSERT_TRUE(m.has_value());
  EXPECT_DOUBLE_EQ(m->return_value, -1.0 - 0.9);  // semi-Markov: -1 + 0.9 * -1
  EXPECT_DOUBLE_EQ(m->bootstrap, 0.9 * 0.9);      // discount^k, k = 2
  EXPECT_EQ(m->next_state, 1);
  q.end_episode(true);
  // The same decision again, now ending in a goal: the model is overwritten, not added to.
  q.set_q_values(0, {0.0, 0.0, 100.0});
  ASSERT_EQ(q.act(0), 2);
  q.observe_reward(50.0);
  q.end_episode(true);
  m = q.model(0, 2);
  ASSERT_TRUE(m.has_value());
  EXPECT_DOUBLE_EQ(m->return_value, 50.0);
  EXPECT_DOUBLE_EQ(m->bootstrap, 0.0);
  EXPECT_EQ(q.n_modelled(), 1);  // (1, a) was never updated: no reward after its decision
}

// A corridor of four states; the goal's reward reaches the first state in the same episode
// with planning, and only after a visit per state without it.
TEST(QPlanning, TheGoalValueReachesTheStartWithinOneEpisode) {
  auto run = [](int steps) {
    QLearner q(planning(steps));
    for (StateId s = 0; s < 4; ++s) {
      q.add_state(s);
      q.set_q_values(s, {-5.0, -5.0, 0.0});  // forward is greedy everywhere
    }
    for (StateId s = 0; s < 4; ++s) {
      EXPECT_EQ(q.act(s), 2);
      q.observe_reward(s == 3 ? 100.0 : -1.0);
    }
    q.end_episode(true);
    return q.q_values(0)[2];
  };
  // Without planning, Q(0, 2) was updated once, from Q(1, 2) = 0: 0 + 0.5 * (-1 - 0) = -0.5.
  EXPECT_DOUBLE_EQ(run(0), -0.5);
  // With planning, the models (s, 2) -> s + 1 propagate the goal back: Q(3) -> 100,
  // Q(2) -> -1 + 90, Q(1) -> -1 + 0.9 * 89, Q(0) -> -1 + 0.9 * 79.1 = 70.19.
  EXPECT_NEAR(run(2000), 70.19, 1e-9);
}

TEST(QPlanning, RemovalsTakeTheirModelsAndModelsOfRemovedNextStatesAreDropped) {
  QLearner q(planning(50));
  for (StateId s = 0; s < 3; ++s) {
    q.add_state(s);
    q.set_q_values(s, {-5.0, -5.0, 0.0});
  }
  q.act(0);
  q.observe_reward(-1.0);
  q.act(1);
  q.observe_reward(-1.0);
  q.act(2);
  q.observe_reward(-1.0);
  q.end_episode(true);
  ASSERT_EQ(q.n_modelled(), 3);  // (0,2)->1, (1,2)->2, (2,2)->terminal
  EXPECT_TRUE(q.remove_state(1));
  EXPECT_EQ(q.n_modelled(), 2);  // (1, 2) left with its state
  EXPECT_TRUE(q.model(0, 2).has_value());
  // (0, 2) predicts the removed state 1: the next planning draw of it drops it.
  q.add_state(7);
  q.act(7);
  q.observe_reward(1.0);
  q.end_episode(true);
  EXPECT_FALSE(q.model(0, 2).has_value());
  EXPECT_EQ(q.n_modelled(), 2);  // (2, 2) and (7, a)
  EXPECT_TRUE(q.model(2, 2).has_value());
  // The row moved by the removal (state 2 took row 1) kept its model.
  EXPECT_DOUBLE_EQ(q.model(2, 2)->return_value, -1.0);
}

// Dyna-Q+: a pair drawn tau real updates after its last one gets kappa * sqrt(tau) on top.
TEST(QPlanning, ThePlanningBonusGrowsWithTheTimeSinceThePairWasTried) {
  QLearnerParams p = planning(1);
  p.planning_bonus = 2.0;
  int bonus_seen = 0;
  for (std::uint64_t seed = 0; seed < 16; ++seed) {
    QLearner q(p, seed);
    for (StateId s = 0; s < 2; ++s) {
      q.add_state(s);
      q.set_q_values(s, {0.0, 0.0, 1.0});
    }
    q.act(0);  // (0, 2) -> terminal, G = 10, at update 1: planning draws it with tau = 0
    q.observe_reward(10.0);
    q.end_episode(true);
    ASSERT_DOUBLE_EQ(q.q_values(0)[2], 7.75);  // as without the bonus (by hand above)
    ASSERT_EQ(q.model(0, 2)->updated_at, 1);
    q.act(1);  // (1, 2) -> terminal, G = 4, at update 2; then one draw of the two
    q.observe_reward(4.0);
    q.end_episode(true);
    const double real = 1.0 + 0.5 * (4.0 - 1.0);  // 2.5
    const double q0 = q.q_values(0)[2], q1 = q.q_values(1)[2];
    if (q0 == 7.75) {  // (1, 2) drawn, tau = 0: no bonus
      EXPECT_DOUBLE_EQ(q1, real + 0.5 * (4.0 - real));
    } else {  // (0, 2) drawn, tau = 1: 7.75 + 0.5 * (10 + 2 * sqrt(1) - 7.75)
      EXPECT_DOUBLE_EQ(q0, 7.75 + 0.5 * (12.0 - 7.75));
      EXPECT_DOUBLE_EQ(q1, real);
      ++bonus_seen;
    }
  }
  EXPECT_GT(bonus_seen, 0);
  EXPECT_LT(bonus_seen, 16);
}

TEST(QPlanning, OffKeepsNoModel) {
  QLearner q(planning(0));
  q.add_state(0);
  q.act(0);
  q.observe_reward(1.0);
  q.end_episode(true);
  EXPECT_EQ(q.n_modelled(), 0);
  EXPECT_FALSE(q.model(0, 0).has_value());
  EXPECT_EQ(q.n_planning_updates(), 0);
}

// A stream of 13 states visited out of order, episodes of 17 steps, a state removed every 41
// steps (its models leave, and those that predicted it go stale, as do its queued pairs and
// predecessor lists) and an outcome learnt without a step every 7: the same seed gives the
// same actions, a saved learner continues bit for bit, and planning changes the run.
void check_seeded_and_resumed(QLearnerParams p) {
  auto drive = [](QLearner& l, int from, int to, std::vector<int>& out) {
    for (int k = from; k < to; ++k) {
      if (k % 41 == 40) l.remove_state((k * 3) % 13);
      const StateId s = (k * 5) % 13;
      if (!l.has_state(s)) l.add_state(s);
      if (k % 7 == 3) l.learn_outcome(s, k % 3, -5.0);
      out.push_back(l.act(s));
      l.observe_reward(k % 3 == 0 ? 2.0 : -1.0);
      if (k % 17 == 16) l.end_episode(true);
    }
  };
  QLearner q(p, 5), twin(p, 5);
  std::vector<int> first, first_twin;
  drive(q, 0, 100, first);
  drive(twin, 0, 100, first_twin);
  EXPECT_EQ(first, first_twin);
  ASSERT_GT(q.n_modelled(), 0);
  ASSERT_GT(q.n_planning_updates(), 0);
  std::stringstream buf;
  q.save(buf);
  QLearner copy = QLearner::load(buf);
  EXPECT_EQ(copy.n_modelled(), q.n_modelled());
  EXPECT_EQ(copy.n_planning_updates(), q.n_planning_updates());
  std::vector<int> a, b;
  drive(q, 100, 400, a);
  drive(copy, 100, 400, b);
  EXPECT_EQ(a, b);
  for (StateId s : q.states()) EXPECT_EQ(q.q_values(s), copy.q_values(s));
  EXPECT_EQ(q.n_planning_updates(), copy.n_planning_updates());
  // Planning changes the run: the learner without it acts otherwise.
  QLearnerParams off = p;
  off.planning_steps = 0;
  QLearner plain(off, 5);
  std::vector<int> c, d;
  drive(plain, 0, 400, c);
  drive(twin, 100, 400, d);
  first_twin.insert(first_twin.end(), d.begin(), d.end());
  EXPECT_NE(c, first_twin);
}

TEST(QPlanning, SameSeedSameRunAndSaveLoadContinuesBitForBit) {
  QLearnerParams p = planning(5, 0.9, 0.95);
  p.epsilon = 0.25;
  check_seeded_and_resumed(p);
}

TEST(QPlanning, PrioritizedSweepingIsSeededAndResumesBitForBit) {
  QLearnerParams p = planning(5, 0.9, 0.95);
  p.epsilon = 0.25;
  p.planning_order = PlanningOrder::prioritized;
  check_seeded_and_resumed(p);
}

TEST(QPlanning, PrioritizedSweepingCarriesTheGoalBackAlongAChainByHand) {
  // 0 -> 1 -> 2 -> goal, forward (2) greedy everywhere, lr 1, discount 0.9: the real updates
  // give Q(0,2) = -1, Q(1,2) = -1 (its predecessor swept to -1.9) and Q(2,2) = 10; the sweep
  // after the last then gives Q(1,2) = -1 + 0.9 * 10 = 8 and Q(0,2) = -1 + 0.9 * 8 = 6.2.
  QLearnerParams p = planning(10, 1.0, 0.9);
  p.planning_order = PlanningOrder::prioritized;
  QLearner q(p);
  for (StateId s : {0, 1, 2}) {
    q.add_state(s);
    q.set_q_values(s, {-1.0, -1.0, 0.0});
  }
  for (StateId s : {0, 1, 2}) {
    ASSERT_EQ(q.act(s), 2);
    q.observe_reward(s == 2 ? 10.0 : -1.0);
  }
  q.end_episode(/*terminal=*/true);
  EXPECT_DOUBLE_EQ(q.q_values(2)[2], 10.0);
  EXPECT_DOUBLE_EQ(q.q_values(1)[2], 8.0);
  EXPECT_NEAR(q.q_values(0)[2], 6.2, 1e-12);
  EXPECT_EQ(q.n_planning_updates(), 3);
  // A removed state's queued pairs and predecessor lists are skipped, not read.
  q.remove_state(1);
  ASSERT_EQ(q.act(0), 2);
  q.observe_reward(-1.0);
  q.end_episode(/*terminal=*/true);
  EXPECT_DOUBLE_EQ(q.q_values(0)[2], -1.0);
}

}  // namespace
}  // namespace gtsom_nav
